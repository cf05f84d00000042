/* SPDX-License-Identifier: MIT */
/*
 * qrt/discrepancy.h - how uniform is a point set (slides 8-10, 26-27).
 *
 * Points are N rows of d doubles, row-major: point i is pts[i*d .. i*d+d-1].
 * Every coordinate must lie in [0, 1] (QRT_EINVAL otherwise, QRT_ENUMERIC
 * for NaN or infinity) and N must be at least 1 (the fraction n/N of the
 * empty set is undefined: QRT_EINVAL). A function that fails leaves *out
 * untouched; there is never a partial or approximate answer.
 *
 * Star discrepancy (sup-norm): D* = sup over anchored boxes B = [0,x1) x ...
 * x [0,xd), 0 <= xk <= 1, of |vol(B) - #(P in B)/N|. The sup is attained
 * in the limit by closed boxes [0,x1] x ... (points on the far faces count)
 * and exactly by open ones, so both are examined. A coordinate equal to 1 is
 * inside no box.
 *
 * Edge (halfplane) discrepancy: sup over every line L of
 * |area(H n [0,1]^2) - #(P in H)/N| for the halfplanes H bounded by L,
 * where points on L may count on either side (the limits of nearby lines).
 * The sup is NOT always attained by a line through two points or corners
 * (slide 27's claim): a line through a single point that bisects a chord
 * cutting a corner of the square is a local extremum of the area and can be
 * the worst edge. Both algorithms here examine those lines as well; see
 * docs/discrepancy.md for the proof that the candidate set is complete.
 *
 * The L2 family (Warnock's L2-star, centered, wrap-around, mixture) returns
 * the discrepancy itself and, optionally, its square. SciPy's
 * scipy.stats.qmc.discrepancy returns the SQUARE for "CD", "WD", "MD" and the
 * root for "L2-star".
 *
 * Scratch: functions that sort take caller memory of at least the size the
 * matching *_scratch_size() reports (QRT_ENOSPC when smaller); any
 * alignment is accepted. The size queries return SIZE_MAX when n is too
 * large to address.
 */
#ifndef QRT_DISCREPANCY_H
#define QRT_DISCREPANCY_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest dimension qrt_discrepancy_star_brute() accepts. */
#define QRT_DISCREPANCY_BRUTE_MAX_DIM 16

/** Largest N the star and edge algorithms accept (2^31 - 1 - 8). */
#define QRT_DISCREPANCY_MAX_N ((size_t)0x7ffffff7u)

/**
 * Checks that n >= 1 and every one of the n*d coordinates is in [0, 1].
 * Returns 0, QRT_EINVAL (n == 0, d == 0, pts NULL, a coordinate outside
 * [0, 1]) or QRT_ENUMERIC (a NaN or infinity, reported before range). When
 * bad_index is not NULL it receives the index (into pts) of the first bad
 * coordinate.
 */
QRT_API int qrt_discrepancy_check(const double *pts, size_t n, unsigned d,
				  size_t *bad_index);

/** Scratch bytes qrt_discrepancy_star1d() needs for n points. */
QRT_API size_t qrt_discrepancy_star1d_scratch_size(size_t n);

/**
 * 1D star discrepancy of x[0..n-1], exact: max over t of
 * max(t - #{x < t}/n, #{x <= t}/n - t). O(n log n) (a merge sort in scratch).
 */
QRT_API int qrt_discrepancy_star1d(const double *x, size_t n, void *scratch,
				   size_t scratch_size, double *out);

/**
 * The same for x already sorted non-decreasing: O(n), no scratch. Returns
 * QRT_EINVAL if x is not sorted.
 */
QRT_API int qrt_discrepancy_star1d_sorted(const double *x, size_t n, double *out);

/** Scratch bytes qrt_discrepancy_star2d() needs for n points. */
QRT_API size_t qrt_discrepancy_star2d_scratch_size(size_t n);

/**
 * 2D star discrepancy of n points (x, y) interleaved, exact, in
 * O(n log^2 n) amortized time: a sweep over x with a kinetic segment tree
 * over y that keeps max_y (n*x*y - count) and max_y (count - n*x*y) as x
 * grows (see lib/discrepancy/star.c).
 */
QRT_API int qrt_discrepancy_star2d(const double *pts, size_t n, void *scratch,
				   size_t scratch_size, double *out);

/**
 * Star discrepancy in any dimension 1 <= d <= QRT_DISCREPANCY_BRUTE_MAX_DIM
 * by examining every corner of the grid the coordinates span:
 * O(n^(d+1) d) time, no scratch. The reference for the fast algorithms and
 * for future work in d > 2; meant for small n.
 */
QRT_API int qrt_discrepancy_star_brute(const double *pts, size_t n, unsigned d,
				       double *out);

/** Scratch bytes qrt_discrepancy_star3d() needs for n points (about 100 n). */
QRT_API size_t qrt_discrepancy_star3d_scratch_size(size_t n);

/**
 * 3D star discrepancy of n points (x, y, z interleaved), exact, with the
 * box conventions above: a sweep in z in which each slab (the points below
 * a z value) is the 2D problem with the area scaled by z, solved by the
 * kinetic sweep of qrt_discrepancy_star2d(), and slabs whose value is
 * bounded by their swept neighbours below the best so far are skipped.
 * O(n^2 log^2 n) at worst, far less in practice (docs/discrepancy.md).
 */
QRT_API int qrt_discrepancy_star3d(const double *pts, size_t n, void *scratch,
				   size_t scratch_size, double *out);

/** Largest dimension qrt_discrepancy_star_ta() accepts. */
#define QRT_DISCREPANCY_TA_MAX_DIM 64

/** Effort of qrt_discrepancy_star_ta(). */
struct qrt_star_ta_params {
	uint64_t iterations; /**< steps of each search (>= 1); 10^4 to 10^5 is usual */
	unsigned trials;     /**< independent restarts (>= 1) */
	uint64_t seed;       /**< seeds the qrt_mwc of the walk */
};

/** Scratch bytes qrt_discrepancy_star_ta() needs (about 8 n d + 13 n);
 * SIZE_MAX for n = 0, d = 0 or d too large. */
QRT_API size_t qrt_discrepancy_star_ta_scratch_size(size_t n, unsigned d);

/**
 * A lower bound on the star discrepancy in any dimension 1 <= d <=
 * QRT_DISCREPANCY_TA_MAX_DIM by threshold accepting (after Gnewuch,
 * Wahlstrom and Winzen 2012): a random walk over the corners of the grid
 * of point coordinates, valued at snapped boxes, for vol - count and for
 * count - vol. Every value is that of a real box, counted exactly, so the
 * result never exceeds qrt_discrepancy_star_brute(); it often equals it
 * (docs/discrepancy.md). Deterministic for a seed; O(iterations trials n d).
 */
QRT_API int qrt_discrepancy_star_ta(const double *pts, size_t n, unsigned d,
				    const struct qrt_star_ta_params *p, void *scratch,
				    size_t scratch_size, double *out);

/** Which L2 discrepancy qrt_discrepancy_l2() computes. */
enum qrt_l2_kind {
	QRT_L2_STAR = 0,       /**< Warnock's L2-star (anchored boxes) */
	QRT_L2_CENTERED = 1,   /**< Hickernell's centered L2 (SciPy "CD") */
	QRT_L2_WRAPAROUND = 2, /**< wrap-around L2 (SciPy "WD") */
	QRT_L2_MIXTURE = 3     /**< Zhou-Fang-Ning mixture (SciPy "MD") */
};

/**
 * An L2 discrepancy of n points in d >= 1 dimensions by its closed form
 * (O(n^2 d), compensated sums, no scratch). disc receives the discrepancy,
 * disc_squared its square; either may be NULL. A square that rounding made
 * negative (only possible at the 1e-16 level) is reported as 0.
 *
 * Every d is computed: the products are carried with an exponent of their
 * own, so (19/12)^d overflowing (d > ~1500) or 3^-d underflowing (d > ~640)
 * changes nothing. A result that is not a normal double (for random points
 * the centered square passes DBL_MAX before d = 9000 and L2-star's square
 * drops below DBL_MIN before d = 700) is QRT_ERANGE for the output that
 * asked for it, and then neither output is written: ask only for the one
 * you need.
 */
QRT_API int qrt_discrepancy_l2(enum qrt_l2_kind kind, const double *pts,
			       size_t n, unsigned d, double *disc,
			       double *disc_squared);

/** Scratch bytes qrt_discrepancy_edge() needs for n points. */
QRT_API size_t qrt_discrepancy_edge_scratch_size(size_t n);

/**
 * Edge (halfplane) discrepancy of n 2D points, exact up to the rounding of
 * one area: the angular sweep of slide 27 (for every point and corner, sort
 * the others by angle with exact orientation predicates), plus the
 * corner-bisecting lines. O(n^2 log n).
 */
QRT_API int qrt_discrepancy_edge(const double *pts, size_t n, void *scratch,
				 size_t scratch_size, double *out);

/**
 * The same value by the O(n^3) method: every line through two of the
 * points and corners, plus the corner-bisecting lines. No scratch.
 */
QRT_API int qrt_discrepancy_edge_brute(const double *pts, size_t n, double *out);

/** Scratch bytes qrt_discrepancy_edge_topo() needs for n points (about 48 n). */
QRT_API size_t qrt_discrepancy_edge_topo_scratch_size(size_t n);

/**
 * The same value as qrt_discrepancy_edge() in O(n^2) time and O(n) memory:
 * a topological sweep (Edelsbrunner and Guibas) of the arrangement of the
 * dual lines of the points and corners, which meets every line through two
 * of them once with the counts on each side known, plus the vertical and
 * corner-bisecting lines. Collinear points and duplicates are handled
 * exactly (simulation of simplicity); see lib/discrepancy/edge_topo.c.
 */
QRT_API int qrt_discrepancy_edge_topo(const double *pts, size_t n, void *scratch,
				      size_t scratch_size, double *out);

/**
 * The sign of the orientation of (a, b, c) (each two doubles): +1 when c is
 * left of the directed line a->b, -1 right, 0 exactly collinear. Exact for
 * every finite coordinate in [-1, 1] (a floating filter, then integer
 * arithmetic on the mantissas), also on x87 extended precision. Returns a
 * sign, not a status: a, b and c must not be NULL (qrt/common.h).
 */
QRT_API int qrt_orient2d(const double *a, const double *b, const double *c);

#ifdef __cplusplus
}
#endif

#endif /* QRT_DISCREPANCY_H */
