/* SPDX-License-Identifier: MIT */
/*
 * qrt/patterns.h - 2D (and d-dimensional) sampling patterns of the unit
 * square (slides 13-24 of the talk): uniform random, jittered, N-rooks /
 * Latin hypercube, correlated multi-jittered, Poisson-disk (dart throwing
 * and a grid method) and Mitchell's best-candidate.
 *
 * Conventions (stable: other modules and tools consume these arrays):
 *  - a 2D pattern of n points is written to xy[0 .. 2n-1] as
 *    x_0, y_0, x_1, y_1, ...; a d-dimensional one to pts[i*d + t];
 *  - every coordinate is in [0, 1), never 1.0;
 *  - a pattern is a pure function of its arguments and seed: the same on
 *    every platform and FPU (coordinates are made with integer arithmetic;
 *    randomness comes from qrt_mwc seeded with qrt_mwc_seed64(seed));
 *  - functions that need working memory take a caller scratch buffer and
 *    have a *_scratch_size() query; nothing allocates. Scratch may have
 *    any alignment (the sizes include the slack to align it).
 * Errors: QRT_EINVAL for n = 0, a NULL buffer or a parameter outside its
 * documented range; QRT_ENOSPC for too little scratch or output room.
 */
#ifndef QRT_PATTERNS_H
#define QRT_PATTERNS_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** n uniform random points: x, y = qrt_mwc_double() in turn. */
QRT_API int qrt_pattern_random(double *xy, size_t n, uint64_t seed);

/**
 * The point of cell (j, k) of an nx x ny grid at offsets (u, v) in the cell:
 * out = ((j + u)/nx, (k + v)/ny), where u, v are 32-bit fractions
 * (u32 / 2^32). The result always lies in its cell as exact real numbers,
 * j/nx <= x < (j+1)/nx (likewise y): it is the quotient rounded down, raised
 * to the smallest double >= j/nx if rounding fell below it. u32 = 0 gives the
 * cell border itself when j/nx is a double. QRT_EINVAL for nx or ny = 0 or
 * j >= nx or k >= ny.
 */
QRT_API int qrt_cell_point(uint32_t j, uint32_t k, uint32_t nx, uint32_t ny,
			   uint32_t u32, uint32_t v32, double out[2]);

/**
 * Jittered (stratified) pattern: one random point in each cell of an
 * nx x ny grid; point c = k*nx + j lies in cell (j, k). Writes nx*ny points.
 * QRT_EINVAL for nx or ny = 0 or nx*ny > 2^31.
 */
QRT_API int qrt_pattern_jitter(double *xy, uint32_t nx, uint32_t ny, uint64_t seed);

/**
 * N-rooks: point i is in column i and row pi(i) of an n x n grid, pi a
 * seeded pseudo-random permutation, jittered within the cell. Exactly one
 * point in every row and every column. n <= 2^31.
 */
QRT_API int qrt_pattern_nrooks(double *xy, size_t n, uint64_t seed);

/**
 * Latin hypercube in d dimensions: pts[i*d + t] is in stratum pi_t(i) of
 * [0,1) split in n, with independent permutations pi_t (pi_0 = identity), so
 * every axis has one point per stratum. d = 1..64, n <= 2^31.
 */
QRT_API int qrt_pattern_latin(double *pts, size_t n, unsigned d, uint64_t seed);

/**
 * Sample s of a correlated multi-jittered pattern (Kensler, Pixar TM 13-01,
 * 2013) of nx*ny points: jittered on the nx x ny grid and N-rooks on the
 * (nx*ny) x (nx*ny) fine grid, with the column shuffle shared by all rows and
 * the row shuffle by all columns ("correlated"). Index-addressable.
 * QRT_EINVAL for s >= nx*ny, nx or ny = 0, nx*ny > 2^31.
 */
QRT_API int qrt_cmj_sample(uint32_t s, uint32_t nx, uint32_t ny, uint64_t seed,
			   double out[2]);

/** All nx*ny samples of qrt_cmj_sample() in index order. */
QRT_API int qrt_pattern_cmj(double *xy, uint32_t nx, uint32_t ny, uint64_t seed);

/* ---- Poisson-disk (blue noise) ------------------------------------------ */

/** Poisson-disk methods. */
enum qrt_poisson_method {
	/**
	 * Dart throwing: uniform random candidates, each kept when it is at
	 * least r from every point kept so far; stops after `attempts`
	 * consecutive rejections or at cap points. Every prefix of the output
	 * is itself a uniform Poisson-disk set. (A grid finds the neighbours;
	 * the acceptance rule is the classic one.)
	 */
	QRT_POISSON_DART = 0,
	/**
	 * Bridson's grid method (SIGGRAPH sketch 2007): grow from a random
	 * seed point, trying `attempts` candidates in the annulus [r, 2r]
	 * around a random active point; O(N) total. Runs until no active point
	 * is left (a maximal set, up to cap).
	 */
	QRT_POISSON_GRID = 1,
	/**
	 * Boundary sampling (after Dunbar and Humphreys 2006, in the form of
	 * Roberts' "improved Bridson", 2019): every point, in the order made,
	 * offers `attempts` candidates (default 16, at most 1024) at equally
	 * spaced directions from a random start on the circle of radius just
	 * above r around it; each candidate r from everything is kept. O(N),
	 * denser (n r^2 about 0.89 at k = 16, Bridson's k = 30 about 0.62) and
	 * several times faster per point than QRT_POISSON_GRID, but more
	 * regular (small hexagonal patches); near-maximal, not strictly.
	 * Stopped by cap, it covers a region grown from the first point.
	 */
	QRT_POISSON_BOUNDARY = 2
};

/** Parameters of qrt_poisson(). */
typedef struct qrt_poisson_params {
	double radius;     /**< minimum distance r: 2^-24 <= r <= 0.5 */
	int method;        /**< enum qrt_poisson_method */
	int toroidal;      /**< 1: distances wrap around the unit torus */
	uint32_t attempts; /**< dart: rejections before stopping; grid: candidates
			        per active point; boundary: directions per point
			        (<= 1024); 0 picks 1000, 30 or 16 */
	uint64_t seed;
} qrt_poisson_params;

/**
 * Bytes of scratch qrt_poisson() needs for p and up to cap points, written
 * to *bytes. QRT_EINVAL for a bad radius or method.
 */
QRT_API int qrt_poisson_scratch_size(const qrt_poisson_params *p, size_t cap,
				     size_t *bytes);

/**
 * A Poisson-disk pattern in [0,1)^2 written to xy (room for cap points).
 * Coordinates are multiples of 2^-31, and the minimum distance is exact:
 * for every pair, (x1-x2)^2 + (y1-y2)^2 >= r^2 holds as real numbers for the
 * stored doubles (with toroidal, for the wrapped differences), decided with
 * integer arithmetic. The first n_init points already in xy are kept as they
 * are (they must be multiples of 2^-31 in [0,1) and r apart, else
 * QRT_EINVAL) and the pattern is grown around them. *n_out gets the total
 * count. Reaching cap is not an error (*n_out = cap).
 */
QRT_API int qrt_poisson(const qrt_poisson_params *p, double *xy, size_t cap,
			size_t n_init, size_t *n_out, void *scratch,
			size_t scratch_bytes);

/** Bytes of scratch qrt_bestcandidate() needs for n points (0 if too many). */
QRT_API size_t qrt_bestcandidate_scratch_size(size_t n);

/**
 * Mitchell's best-candidate pattern (SIGGRAPH 1991): point i is the one of
 * k uniform random candidates farthest from the points before it (distance
 * on the torus when toroidal), so every prefix is a good pattern. Mitchell
 * grew the candidate count with i; a fixed k (default 10 when k = 0) keeps
 * the cost near O(N log N) with the grid used here. Coordinates are
 * multiples of 2^-31. n <= 2^26.
 */
QRT_API int qrt_bestcandidate(double *xy, size_t n, uint32_t k, int toroidal,
			      uint64_t seed, void *scratch, size_t scratch_bytes);

#ifdef __cplusplus
}
#endif

#endif /* QRT_PATTERNS_H */
