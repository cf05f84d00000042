/* SPDX-License-Identifier: MIT */
/*
 * scenes/sampling.h - per-pixel sample sets for the experiments, built only
 * from libqrt's public samplers (patterns.h, sequences.h, qs.h, radical.h).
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
 *   poisson-torus  the same with distances on the torus [random]
 *   bestcand    Mitchell's best-candidate [random]          (not in the talk)
 *   cmj         correlated multi-jittered [random]          (not in the talk)
 *   hammersley  (i/N, phi_2(i) [, phi_3(i), ...]) randomized per pixel by
 *               the technique's `rand` (below)
 *   optimized   a fixed 2D table (qrt_optimized_pattern), `rand` as below
 *               [random]
 *   qs          quasi-spectral: jittered cell map(s) of the sqrt(spp) grid,
 *               further dimensions phi_2(s), phi_3(s), ... randomized by
 *               `rand`. The maps of qrt/spatial.h go through qrt_qs_point();
 *               two controls that are not spatial maps are made here:
 *               MAP_ROWMAJOR (s -> (s mod g, s div g)) and MAP_SHUFFLED (a
 *               fresh random permutation of the cells in every pixel).
 *
 * Randomization of the deterministic sets (`rand`):
 *   RAND_FIXED   the same set in every pixel (the unrandomized variant)
 *   RAND_CENTRED hammersley only: fixed, shifted by half a stratum
 *   RAND_SHIFT   a random toroidal (Cranley-Patterson) shift per pixel of
 *                every randomized coordinate: v -> (v + u_d) mod 1
 *   RAND_OWEN    an Owen (nested uniform) scramble per pixel: hammersley
 *                (N a power of 2, where i/N = phi_2(bitrev(i)) is a
 *                radical inverse too) and the qs time coordinates
 *   RAND_SYMMETRY  optimized only: one of the 8 symmetries of the square
 *                (x <-> y, x -> 1 - x, y -> 1 - y), drawn per pixel. Lines
 *                map to lines and areas are kept, so the edge discrepancy
 *                the table was optimized for is the same in every pixel,
 *                which a toroidal shift does not keep (it cuts the pattern
 *                and rejoins it at the far side). 1 - 0 is kept below 1.
 * For hammersley every coordinate is randomized; for qs and optimized only
 * the coordinates the technique fixes (qs: dimensions >= 2; optimized: the
 * table). Random streams are seeded per pixel from (seed, px, py), so a
 * pixel's samples do not depend on the order pixels are visited.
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
	TECH_TABLE,
	TECH_QS
};

enum pixel_rand {
	RAND_FIXED = 0,
	RAND_CENTRED,
	RAND_SHIFT,
	RAND_OWEN,
	RAND_SYMMETRY
};

/* Index orders of the qs technique beyond enum qrt_map (the controls). */
#define MAP_ROWMAJOR 100
#define MAP_SHUFFLED 101

#define PIXEL_MAX_DIMS 8u
#define PIXEL_MAX_SPP 1024u
/* Dart-throwing radius as a fraction of the hexagonal packing distance
 * sqrt(2 / (sqrt(3) N)): 0.75 reaches 16 points in 2000 of 2000 trial runs
 * (0.80 fell short in 1%, 0.85 in 24%); a short run is retried with a new
 * seed and counted (pixel_sampler.poisson_retries), never silently accepted. */
#define PIXEL_POISSON_FRACTION 0.75
/* Fresh seeds tried when dart throwing stops short of spp points (on the
 * torus at 0.75 about 40% of first runs do at N = 16: the retries make it
 * rejection sampling of whole 16-point sets, counted and reported). When
 * every try stops short the pixel fails with QRT_ETIMEDOUT: the technique
 * cannot reach that count at that radius. */
#define PIXEL_POISSON_TRIES 64

typedef struct pixel_tech {
	const char *name;
	int kind;       /* enum pixel_kind */
	int map;        /* TECH_QS: enum qrt_map, MAP_ROWMAJOR or MAP_SHUFFLED */
	int rand;       /* enum pixel_rand (hammersley, optimized, qs) */
} pixel_tech;

typedef struct pixel_sampler {
	const pixel_tech *tech;
	unsigned dims;
	uint32_t spp, grid;  /* grid = sqrt(spp) for jittered kinds */
	unsigned log2spp;    /* spp = 2^log2spp (hammersley with RAND_OWEN) */
	uint64_t seed;
	const double *table; /* TECH_TABLE: spp points, x0 y0 x1 y1 ... */
	qrt_qs qs;
	qrt_poisson_params pp;
	void *scratch;
	size_t scratch_bytes;
	uint64_t poisson_retries; /* dart runs that fell short and were rerun */
	double fixed[PIXEL_MAX_SPP * PIXEL_MAX_DIMS]; /* hammersley, unrandomized */
} pixel_sampler;

/** The 64-bit seed of pixel (px, py)'s random streams. */
uint64_t pixel_seed(uint64_t seed, uint32_t px, uint32_t py);

/** Scratch bytes pixel_sampler_init() needs for this technique. */
size_t pixel_sampler_scratch_size(const pixel_tech *t, uint32_t spp);

/**
 * Prepares a sampler for `dims` dimensions and spp samples per pixel.
 * QRT_EINVAL for dims outside 2..PIXEL_MAX_DIMS, spp = 0 or above PIXEL_MAX_SPP,
 * a non-square spp for the grid techniques (a power of 4 for qs), RAND_OWEN
 * on anything but hammersley or qs, RAND_SYMMETRY on anything but a table,
 * hammersley with spp not a power of 2, RAND_CENTRED on anything but
 * hammersley, an unknown map, a missing table; QRT_ENOSPC for too little
 * scratch.
 */
int pixel_sampler_init(pixel_sampler *S, const pixel_tech *t, unsigned dims, uint32_t spp,
		       uint64_t seed, const double *table, void *scratch, size_t scratch_bytes);

/**
 * The samples of pixel (px, py): out[s*dims + d], s < spp, d < dims (the
 * caller provides spp * dims doubles and nothing beyond is written).
 * QRT_ETIMEDOUT when Poisson-disk dart throwing cannot reach spp points.
 */
int pixel_sampler_fill(pixel_sampler *S, uint32_t px, uint32_t py, double *out);

#endif /* SCENES_SAMPLING_H */
