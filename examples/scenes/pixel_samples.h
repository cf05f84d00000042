/* SPDX-License-Identifier: MIT */
/*
 * scenes/pixel_samples.h - the samples of one pixel for the experiments.
 *
 * A sampler is made for a scene's dimension count: it writes exactly
 * spp * dims numbers per pixel (out[s*dims + d]) and computes nothing else,
 * so a scene without motion blur (dims = 2) never pays for a time
 * coordinate. Dimensions 0, 1 are the position in the pixel, [0,1)^2;
 * dimension 2 (if asked for) is time in [0, 1).
 *
 * Every technique the renderer sampler has comes from it (TECH_SAMPLER:
 * qrt/sampler.h, plan "pixel:2" or "pixel:2 time:1"), so the tables
 * measure the code a renderer calls: independent (the talk's random),
 * stratified (jittered), cmj, sobol, halton, pmj02, the quasi-spectral
 * maps (time shifted per pixel) and optimized (toroidal shift). With
 * time_apart set the time comes from a second, independent sampler: the
 * talk's "random time" is stratified pixel positions with independent time.
 *
 * The rest are the experiment's own sets, which qrt/sampler.h does not
 * offer but the talk's rows and their controls need (dimensions >= 2 in
 * brackets):
 *   poisson     dart-throwing Poisson-disk, first spp points [random]
 *   poisson-torus  the same with distances on the torus [random]
 *   bestcand    Mitchell's best-candidate [random]
 *   hammersley  (i/N, phi_2(i) [, phi_3(i), ...]) randomized per pixel by
 *               the technique's `rand` (below)
 *   optimized   a fixed 2D table (qrt_optimized_pattern), `rand` as below
 *               [random]
 *   qs          quasi-spectral: jittered cell map(s) of the sqrt(spp) grid,
 *               further dimensions phi_2(s), phi_3(s), ... randomized by
 *               `rand`: the unrandomized and Owen-scrambled variants of the
 *               sampler's qs-* through qrt_qs_point(), and two controls that
 *               are not spatial maps: MAP_ROWMAJOR (s -> (s mod g, s div g))
 *               and MAP_SHUFFLED (a fresh random permutation of the cells in
 *               every pixel).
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
 * The code is in pixel_samples.c, linked by the programs and the tests.
 */
#ifndef SCENES_PIXEL_SAMPLES_H
#define SCENES_PIXEL_SAMPLES_H

#include <stddef.h>
#include <stdint.h>

#include "qrt/mwc.h"
#include "qrt/patterns.h"
#include "qrt/qs.h"
#include "qrt/sampler.h"
#include "qrt/sequences.h"

enum pixel_kind {
	TECH_SAMPLER,  /* qrt/sampler.h */
	TECH_POISSON,
	TECH_POISSON_TORUS,
	TECH_BESTCAND,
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
	int technique;  /* TECH_SAMPLER: enum qrt_technique */
	int time_apart; /* TECH_SAMPLER: 1 = time from an independent sampler */
} pixel_tech;

/* Not to be copied once made: a qrt_sampler may point into `store`. */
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
	qrt_sampler main, time;   /* TECH_SAMPLER: plan pixel[, time]; time alone */
	int e_pixel, e_time;      /* effect handles in main (e_time -1: none) */
	int e_time_apart;         /* the time effect in `time` (-1: none) */
	/* hammersley: the unrandomized set; TECH_SAMPLER: the sampler's scratch */
	double store[PIXEL_MAX_SPP * PIXEL_MAX_DIMS];
} pixel_sampler;

/** The 64-bit seed of pixel (px, py)'s random streams. */
uint64_t pixel_seed(uint64_t seed, uint32_t px, uint32_t py);

/** Scratch bytes pixel_sampler_init() needs for this technique. */
size_t pixel_sampler_scratch_size(const pixel_tech *t, uint32_t spp);

/**
 * Prepares a sampler for `dims` dimensions and spp samples per pixel.
 * QRT_EINVAL for dims outside 2..PIXEL_MAX_DIMS (2..3 for TECH_SAMPLER),
 * spp = 0 or above PIXEL_MAX_SPP, an spp qrt_technique_check_spp() refuses
 * (QRT_ERANGE),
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

#endif /* SCENES_PIXEL_SAMPLES_H */
