/* SPDX-License-Identifier: MIT */
/*
 * scenes/sampling.h - per-pixel sample sets for the experiments, built only
 * from libqrt's public samplers (patterns.h, sequences.h, qs.h).
 *
 * A sampler is made for a scene's dimension count: it writes exactly
 * spp * dims numbers per pixel (out[s*dims + d]) and computes nothing else,
 * so a scene without motion blur (dims = 2) never pays for a time
 * coordinate. Dimensions 0, 1 are the position in the pixel, [0,1)^2;
 * dimension 2 (if asked for) is time in [0, 1).
 *
 * Techniques (dimensions >= 2 in brackets):
 *   random      uniform random points [uniform random]
 *   jittered    one point per cell of a sqrt(spp) grid [uniform random:
 *               the talk's "random time"]
 *   poisson     dart-throwing Poisson-disk, first spp points [random]
 *   poisson-torus  the same with distances on the torus (no edge effect:
 *               points keep r/2 from the cell border on average, as in a
 *               tiling) [random]
 *   bestcand    Mitchell's best-candidate [random]          (not in the talk)
 *   cmj         correlated multi-jittered [random]          (not in the talk)
 *   hammersley  (i/N, phi_2(i) [, phi_3(i), ...]), the same in every pixel
 *   hammersley-c  the same shifted by half a stratum, ((i + 1/2)/N,
 *               phi_2(i) + 1/(2N)) for N a power of 2 (where {phi_2(i)} is
 *               exactly {k/N}); other dimensions unchanged. The plain set's
 *               x and y average (N-1)/(2N), not 1/2: a bias of half a
 *               stratum that shows wherever f has a gradient. (Not a new
 *               sampler: a shift applied here to qrt_hammersley's points.)
 *   optimized   a fixed table (the discrepancy branch's optimized pattern)
 *   qs-MAP      quasi-spectral: jittered cell qrt_map_cell(MAP, s), further
 *               dimensions phi_2(s), phi_3(s), ... (qrt_qs_point)
 * Random streams are seeded per pixel from (seed, px, py), so a pixel's
 * samples do not depend on the order pixels are visited.
 */
#ifndef EXP_SCENE_SAMPLING_H
#define EXP_SCENE_SAMPLING_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "qrt/mwc.h"
#include "qrt/patterns.h"
#include "qrt/qs.h"
#include "qrt/sequences.h"

enum exp_kind {
	EXP_RANDOM,
	EXP_JITTER,
	EXP_POISSON,
	EXP_POISSON_TORUS,
	EXP_BESTCAND,
	EXP_CMJ,
	EXP_HAMMERSLEY,
	EXP_HAMMERSLEY_C,
	EXP_TABLE,
	EXP_QS
};

#define EXP_MAX_DIMS 8u
#define EXP_MAX_SPP 256u
/* Dart-throwing radius as a fraction of the hexagonal packing distance
 * sqrt(2 / (sqrt(3) N)): 0.75 reaches 16 points in 2000 of 2000 trial runs
 * (0.80 fell short in 1%, 0.85 in 24%); a short run is retried with a new
 * seed and counted (exp_sampler.poisson_retries), never silently accepted. */
#define EXP_POISSON_FRACTION 0.75
/* Fresh seeds tried when dart throwing stops short of spp points (on the
 * torus at 0.75 about 40% of first runs do: the retries make it rejection
 * sampling of whole 16-point sets, counted and reported). */
#define EXP_POISSON_TRIES 64

typedef struct exp_tech {
	const char *name;
	int kind;
	int map;        /* EXP_QS: enum qrt_map */
	int scramble;   /* EXP_QS: enum qrt_scramble */
} exp_tech;

typedef struct exp_sampler {
	const exp_tech *tech;
	unsigned dims;
	uint32_t spp, grid;  /* grid = sqrt(spp) for jittered kinds */
	uint64_t seed;
	const double *table; /* EXP_TABLE: spp points, x0 y0 x1 y1 ... */
	qrt_qs qs;
	qrt_poisson_params pp;
	void *scratch;
	size_t scratch_bytes;
	uint64_t poisson_retries; /* pixels whose first dart run fell short */
	double hamm[EXP_MAX_SPP * EXP_MAX_DIMS];
} exp_sampler;

static inline uint64_t exp_pixel_seed(uint64_t seed, uint32_t px, uint32_t py)
{
	uint64_t z = seed ^ (((uint64_t)py << 32) | px);
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/** Scratch bytes exp_sampler_init() needs for this technique. */
static inline size_t exp_sampler_scratch_size(const exp_tech *t, uint32_t spp)
{
	size_t b = 0;
	if (t->kind == EXP_POISSON || t->kind == EXP_POISSON_TORUS) {
		qrt_poisson_params p;
		memset(&p, 0, sizeof p);
		p.radius = EXP_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		p.method = QRT_POISSON_DART;
		if (qrt_poisson_scratch_size(&p, spp, &b) != 0)
			return 0;
	} else if (t->kind == EXP_BESTCAND) {
		b = qrt_bestcandidate_scratch_size(spp);
	}
	return b;
}

/**
 * Prepares a sampler for `dims` dimensions and spp samples per pixel.
 * QRT_EINVAL for dims outside 2..EXP_MAX_DIMS, spp = 0 or above EXP_MAX_SPP,
 * a non-square spp for the grid techniques, a missing table; QRT_ENOSPC for
 * too little scratch.
 */
static inline int exp_sampler_init(exp_sampler *S, const exp_tech *t, unsigned dims,
				   uint32_t spp, uint64_t seed, const double *table,
				   void *scratch, size_t scratch_bytes)
{
	uint32_t g = 0, i;
	int r;
	if (!S || !t || dims < 2 || dims > EXP_MAX_DIMS || spp == 0 || spp > EXP_MAX_SPP)
		return QRT_EINVAL;
	memset(S, 0, sizeof *S);
	while ((g + 1) * (g + 1) <= spp)
		g++;
	S->tech = t;
	S->dims = dims;
	S->spp = spp;
	S->grid = g;
	S->seed = seed;
	S->scratch = scratch;
	S->scratch_bytes = scratch_bytes;
	if ((t->kind == EXP_JITTER || t->kind == EXP_CMJ) && g * g != spp)
		return QRT_EINVAL;
	if (exp_sampler_scratch_size(t, spp) > scratch_bytes)
		return QRT_ENOSPC;
	switch (t->kind) {
	case EXP_POISSON:
	case EXP_POISSON_TORUS:
		S->pp.radius = EXP_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		S->pp.method = QRT_POISSON_DART;
		S->pp.toroidal = t->kind == EXP_POISSON_TORUS;
		S->pp.attempts = 0;
		break;
	case EXP_HAMMERSLEY:
	case EXP_HAMMERSLEY_C:
		for (i = 0; i < spp; i++) {
			r = qrt_hammersley(i, spp, dims, QRT_SCRAMBLE_NONE, 0, S->hamm + i * dims);
			if (r != 0)
				return r;
			if (t->kind == EXP_HAMMERSLEY_C) {
				S->hamm[i * dims] += 0.5 / spp;
				if ((spp & (spp - 1)) == 0)
					S->hamm[i * dims + 1] += 0.5 / spp;
			}
		}
		break;
	case EXP_TABLE:
		if (!table)
			return QRT_EINVAL;
		for (i = 0; i < 2 * spp; i++)
			if (!(table[i] >= 0.0 && table[i] < 1.0))
				return QRT_EINVAL; /* the pixel is [0,1)^2 */
		S->table = table;
		break;
	case EXP_QS:
		r = qrt_qs_init(&S->qs, t->map, spp, dims, t->scramble, seed);
		if (r != 0)
			return r;
		break;
	default:
		break;
	}
	return 0;
}

/* Fills dimensions from..dims-1 of every sample with uniform random numbers. */
static inline void exp_fill_random(const exp_sampler *S, uint64_t seed, unsigned from,
				   double *out)
{
	qrt_mwc g;
	uint32_t s;
	unsigned d;
	if (from >= S->dims)
		return;
	qrt_mwc_seed64(&g, seed ^ UINT64_C(0x5bd1e9955bd1e995));
	for (s = 0; s < S->spp; s++)
		for (d = from; d < S->dims; d++)
			out[s * S->dims + d] = qrt_mwc_double(&g);
}

/* Spreads n packed 2D points xy[] into out[s*dims + 0..1]. */
static inline void exp_spread_xy(const exp_sampler *S, const double *xy, double *out)
{
	uint32_t s;
	if (S->dims == 2) {
		memmove(out, xy, sizeof(double) * 2 * S->spp);
		return;
	}
	for (s = S->spp; s-- > 0;) {
		double x = xy[2 * s], y = xy[2 * s + 1];
		out[s * S->dims] = x;
		out[s * S->dims + 1] = y;
	}
}

/**
 * The samples of pixel (px, py): out[s*dims + d], s < spp, d < dims (the
 * caller provides spp * dims doubles and nothing beyond is written).
 */
static inline int exp_sampler_pixel(exp_sampler *S, uint32_t px, uint32_t py, double *out)
{
	uint64_t ps = exp_pixel_seed(S->seed, px, py);
	int r = 0;
	uint32_t s;
	/* 2D patterns are generated packed into out[] (room: spp*dims >= 2*spp)
	 * and spread from the back so nothing is overwritten early */
	switch (S->tech->kind) {
	case EXP_RANDOM: {
		qrt_mwc g;
		qrt_mwc_seed64(&g, ps);
		for (s = 0; s < S->spp * S->dims; s++)
			out[s] = qrt_mwc_double(&g);
		return 0;
	}
	case EXP_JITTER:
		r = qrt_pattern_jitter(out, S->grid, S->grid, ps);
		break;
	case EXP_CMJ:
		r = qrt_pattern_cmj(out, S->grid, S->grid, ps);
		break;
	case EXP_BESTCAND:
		r = qrt_bestcandidate(out, S->spp, 0, 0, ps, S->scratch, S->scratch_bytes);
		break;
	case EXP_POISSON:
	case EXP_POISSON_TORUS: {
		size_t n = 0;
		int tries;
		for (tries = 0; tries < EXP_POISSON_TRIES; tries++) {
			S->pp.seed = ps + (uint64_t)tries * UINT64_C(0x9e3779b97f4a7c15);
			r = qrt_poisson(&S->pp, out, S->spp, 0, &n, S->scratch, S->scratch_bytes);
			if (r != 0 || n == S->spp)
				break;
			S->poisson_retries++;
		}
		if (r == 0 && n != S->spp)
			r = QRT_ETIMEDOUT;
		break;
	}
	case EXP_HAMMERSLEY:
	case EXP_HAMMERSLEY_C:
		memcpy(out, S->hamm, sizeof(double) * S->spp * S->dims);
		return 0;
	case EXP_TABLE:
		memcpy(out, S->table, sizeof(double) * 2 * S->spp);
		break;
	case EXP_QS:
		for (s = 0; s < S->spp && r == 0; s++)
			r = qrt_qs_point(&S->qs, px, py, s, out + s * S->dims);
		return r;
	default:
		return QRT_EINVAL;
	}
	if (r != 0)
		return r;
	exp_spread_xy(S, out, out);
	exp_fill_random(S, ps, 2, out);
	return 0;
}

#endif /* EXP_SCENE_SAMPLING_H */
