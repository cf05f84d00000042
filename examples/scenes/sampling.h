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
 * The code is in sampling.c, linked by the programs and the tests.
 */
#ifndef SCENES_SAMPLING_H
#define SCENES_SAMPLING_H

#include <stddef.h>
#include <stdint.h>

#include "qrt/mwc.h"
#include "qrt/patterns.h"
#include "qrt/qs.h"
#include "qrt/sequences.h"

enum pixel_kind {
	TECH_RANDOM,
	TECH_JITTER,
	TECH_POISSON,
	TECH_POISSON_TORUS,
	TECH_BESTCAND,
	TECH_CMJ,
	TECH_HAMMERSLEY,
	TECH_HAMMERSLEY_C,
	TECH_TABLE,
	TECH_QS
};

#define PIXEL_MAX_DIMS 8u
#define PIXEL_MAX_SPP 256u
/* Dart-throwing radius as a fraction of the hexagonal packing distance
 * sqrt(2 / (sqrt(3) N)): 0.75 reaches 16 points in 2000 of 2000 trial runs
 * (0.80 fell short in 1%, 0.85 in 24%); a short run is retried with a new
 * seed and counted (pixel_sampler.poisson_retries), never silently accepted. */
#define PIXEL_POISSON_FRACTION 0.75
/* Fresh seeds tried when dart throwing stops short of spp points (on the
 * torus at 0.75 about 40% of first runs do: the retries make it rejection
 * sampling of whole 16-point sets, counted and reported). */
#define PIXEL_POISSON_TRIES 64

typedef struct pixel_tech {
	const char *name;
	int kind;
	int map;        /* TECH_QS: enum qrt_map */
	int scramble;   /* TECH_QS: enum qrt_scramble */
} pixel_tech;

typedef struct pixel_sampler {
	const pixel_tech *tech;
	unsigned dims;
	uint32_t spp, grid;  /* grid = sqrt(spp) for jittered kinds */
	uint64_t seed;
	const double *table; /* TECH_TABLE: spp points, x0 y0 x1 y1 ... */
	qrt_qs qs;
	qrt_poisson_params pp;
	void *scratch;
	size_t scratch_bytes;
	uint64_t poisson_retries; /* pixels whose first dart run fell short */
	double hamm[PIXEL_MAX_SPP * PIXEL_MAX_DIMS];
} pixel_sampler;

/** The 64-bit seed of pixel (px, py)'s random streams. */
uint64_t pixel_seed(uint64_t seed, uint32_t px, uint32_t py);

/** Scratch bytes pixel_sampler_init() needs for this technique. */
size_t pixel_sampler_scratch_size(const pixel_tech *t, uint32_t spp);

/**
 * Prepares a sampler for `dims` dimensions and spp samples per pixel.
 * QRT_EINVAL for dims outside 2..PIXEL_MAX_DIMS, spp = 0 or above PIXEL_MAX_SPP,
 * a non-square spp for the grid techniques, a missing table; QRT_ENOSPC for
 * too little scratch.
 */
int pixel_sampler_init(pixel_sampler *S, const pixel_tech *t, unsigned dims, uint32_t spp,
		       uint64_t seed, const double *table, void *scratch, size_t scratch_bytes);

/**
 * The samples of pixel (px, py): out[s*dims + d], s < spp, d < dims (the
 * caller provides spp * dims doubles and nothing beyond is written).
 */
int pixel_sampler_fill(pixel_sampler *S, uint32_t px, uint32_t py, double *out);

#endif /* SCENES_SAMPLING_H */
