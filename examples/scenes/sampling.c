/* SPDX-License-Identifier: MIT */
/* Per-pixel sample sets for the experiments; see scenes/sampling.h. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "scenes/sampling.h"

uint64_t pixel_seed(uint64_t seed, uint32_t px, uint32_t py)
{
	uint64_t z = seed ^ (((uint64_t)py << 32) | px);
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* Scratch bytes pixel_sampler_init() needs for this technique. */
size_t pixel_sampler_scratch_size(const pixel_tech *t, uint32_t spp)
{
	size_t b = 0;
	if (t->kind == TECH_POISSON || t->kind == TECH_POISSON_TORUS) {
		qrt_poisson_params p;
		memset(&p, 0, sizeof p);
		p.radius = PIXEL_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		p.method = QRT_POISSON_DART;
		if (qrt_poisson_scratch_size(&p, spp, &b) != 0)
			return 0;
	} else if (t->kind == TECH_BESTCAND) {
		b = qrt_bestcandidate_scratch_size(spp);
	}
	return b;
}

/*
 * Prepares a sampler for `dims` dimensions and spp samples per pixel.
 * QRT_EINVAL for dims outside 2..PIXEL_MAX_DIMS, spp = 0 or above PIXEL_MAX_SPP,
 * a non-square spp for the grid techniques, a missing table; QRT_ENOSPC for
 * too little scratch.
 */
int pixel_sampler_init(pixel_sampler *S, const pixel_tech *t, unsigned dims,
		       uint32_t spp, uint64_t seed, const double *table,
		       void *scratch, size_t scratch_bytes)
{
	uint32_t g = 0, i;
	int r;
	if (!S || !t || dims < 2 || dims > PIXEL_MAX_DIMS || spp == 0 || spp > PIXEL_MAX_SPP)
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
	if ((t->kind == TECH_JITTER || t->kind == TECH_CMJ) && g * g != spp)
		return QRT_EINVAL;
	if (pixel_sampler_scratch_size(t, spp) > scratch_bytes)
		return QRT_ENOSPC;
	switch (t->kind) {
	case TECH_POISSON:
	case TECH_POISSON_TORUS:
		S->pp.radius = PIXEL_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		S->pp.method = QRT_POISSON_DART;
		S->pp.toroidal = t->kind == TECH_POISSON_TORUS;
		S->pp.attempts = 0;
		break;
	case TECH_HAMMERSLEY:
	case TECH_HAMMERSLEY_C:
		for (i = 0; i < spp; i++) {
			r = qrt_hammersley(i, spp, dims, QRT_SCRAMBLE_NONE, 0, S->hamm + i * dims);
			if (r != 0)
				return r;
			if (t->kind == TECH_HAMMERSLEY_C) {
				S->hamm[i * dims] += 0.5 / spp;
				if ((spp & (spp - 1)) == 0)
					S->hamm[i * dims + 1] += 0.5 / spp;
			}
		}
		break;
	case TECH_TABLE:
		if (!table)
			return QRT_EINVAL;
		for (i = 0; i < 2 * spp; i++)
			if (!(table[i] >= 0.0 && table[i] < 1.0))
				return QRT_EINVAL; /* the pixel is [0,1)^2 */
		S->table = table;
		break;
	case TECH_QS:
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
static void fill_random(const pixel_sampler *S, uint64_t seed, unsigned from,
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
static void spread_xy(const pixel_sampler *S, const double *xy, double *out)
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

/*
 * The samples of pixel (px, py): out[s*dims + d], s < spp, d < dims (the
 * caller provides spp * dims doubles and nothing beyond is written).
 */
int pixel_sampler_fill(pixel_sampler *S, uint32_t px, uint32_t py, double *out)
{
	uint64_t ps = pixel_seed(S->seed, px, py);
	int r = 0;
	uint32_t s;
	/* 2D patterns are generated packed into out[] (room: spp*dims >= 2*spp)
	 * and spread from the back so nothing is overwritten early */
	switch (S->tech->kind) {
	case TECH_RANDOM: {
		qrt_mwc g;
		qrt_mwc_seed64(&g, ps);
		for (s = 0; s < S->spp * S->dims; s++)
			out[s] = qrt_mwc_double(&g);
		return 0;
	}
	case TECH_JITTER:
		r = qrt_pattern_jitter(out, S->grid, S->grid, ps);
		break;
	case TECH_CMJ:
		r = qrt_pattern_cmj(out, S->grid, S->grid, ps);
		break;
	case TECH_BESTCAND:
		r = qrt_bestcandidate(out, S->spp, 0, 0, ps, S->scratch, S->scratch_bytes);
		break;
	case TECH_POISSON:
	case TECH_POISSON_TORUS: {
		size_t n = 0;
		int tries;
		for (tries = 0; tries < PIXEL_POISSON_TRIES; tries++) {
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
	case TECH_HAMMERSLEY:
	case TECH_HAMMERSLEY_C:
		memcpy(out, S->hamm, sizeof(double) * S->spp * S->dims);
		return 0;
	case TECH_TABLE:
		memcpy(out, S->table, sizeof(double) * 2 * S->spp);
		break;
	case TECH_QS:
		for (s = 0; s < S->spp && r == 0; s++)
			r = qrt_qs_point(&S->qs, px, py, s, out + s * S->dims);
		return r;
	default:
		return QRT_EINVAL;
	}
	if (r != 0)
		return r;
	spread_xy(S, out, out);
	fill_random(S, ps, 2, out);
	return 0;
}

