/* SPDX-License-Identifier: MIT */
/* Private helpers shared by lib/discrepancy*.c (not installed). */
#ifndef QRTI_DISCREPANCY_H
#define QRTI_DISCREPANCY_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* Rounds a scratch pointer up to 16 bytes; sizes include the slack. */
#define QRTI_SCRATCH_SLACK 16
static inline void *qrti_align16(void *p)
{
	uintptr_t u = (uintptr_t)p;
	return (void *)((u + 15u) & ~(uintptr_t)15u);
}

/* per * n + fixed bytes, or SIZE_MAX when that does not fit a size_t. */
static inline size_t qrti_bytes(size_t n, size_t per, size_t fixed)
{
	if (n > (SIZE_MAX - fixed) / per)
		return SIZE_MAX;
	return n * per + fixed;
}

/* Stable merge sort of idx[0..n) by key[idx[i]] ascending (NaN-free keys),
 * using tmp[0..n) as scratch. */
void qrti_sort_by_key(uint32_t *idx, uint32_t *tmp, size_t n, const double *key,
		      size_t stride);

/* Stable merge sort of idx[0..n) with a caller comparison (< 0: a first). */
typedef int (*qrti_cmp_fn)(uint32_t a, uint32_t b, const void *ctx);
void qrti_sort_cmp(uint32_t *idx, uint32_t *tmp, size_t n, qrti_cmp_fn cmp,
		   const void *ctx);

/* Area of the part of the unit square strictly left of the directed line
 * a -> b (a != b), in [0, 1]. The corners' sides come from the exact
 * predicate; only the crossing points are rounded. */
double qrti_left_area(const double *a, const double *b);

/* For each line candidate: the worst |area - fraction| with the points on
 * the line counted on neither side and on the left side. */
double qrti_edge_value(double area, size_t left, size_t on, size_t n);

/* The corner-bisecting candidate lines of every point, evaluated by
 * counting: O(n^2). Returns the largest value. */
double qrti_edge_bisectors(const double *pts, size_t n);

/* Same, for one line a->b: counts every point in O(n). */
double qrti_edge_line(const double *pts, size_t n, const double *a,
		      const double *b);

/* The floating filter of qrt_orient2d (see orient2d.c): the sign of the
 * orientation of a, b, c when the rounded determinant is certain, else 0
 * (then qrt_orient2d decides exactly). For hot loops that call it inline. */
static inline int qrti_orient_filter(const double *a, const double *b, const double *c)
{
	double detleft = (a[0] - c[0]) * (b[1] - c[1]);
	double detright = (a[1] - c[1]) * (b[0] - c[0]);
	double det = detleft - detright;
	double detsum = fabs(detleft) + fabs(detright);
	if (detsum >= 0x1p-960 && fabs(det) > 0x1p-51 * detsum)
		return det > 0 ? 1 : -1;
	return 0;
}

/* Area of the unit square strictly below the line through a and b, which
 * must have a[0] < b[0]: rounded arithmetic only, within a few ulps. */
double qrti_area_below(const double *a, const double *b);

/* Receives the candidate lines of the topological sweep whose value is at
 * least `threshold` (which line() may raise). a and b are input indices
 * (0..n-1 a point, n + c corner c) of two sites on the line; corner >= 0:
 * the bisector of point a at that corner (b unused); -1: the line through
 * a and b; -2: the vertical line through a and b. below/on: the points
 * strictly below (for a vertical line: left of) and on the line; area: the
 * area below (left of) it; v: qrti_edge_value of those. A line through
 * three or more sites may be reported more than once with smaller counts:
 * the largest value reported for it is its value. */
struct qrti_edge_sink {
	double threshold;
	void (*line)(struct qrti_edge_sink *sink, uint32_t a, uint32_t b, int corner,
		     double area, uint32_t below, uint32_t on, double v);
};

/* The topological sweep behind qrt_discrepancy_edge_topo (no argument
 * checks): the discrepancy in *out, every line at or above the sink's
 * threshold to the sink (may be NULL), and the number of arrangement
 * vertices swept in *vertices (may be NULL). */
int qrti_edge_topo(const double *pts, size_t n, void *scratch, size_t scratch_size,
		   struct qrti_edge_sink *sink, double *out, uint64_t *vertices);

/* One pass of the 2D star sweep (lib/discrepancy/star.c) over m points
 * given by their indices sorted by x (xo) and by y (yo), point k at
 * pts[k*stride] (x) and pts[k*stride + 1] (y). With open set, returns the
 * largest scale*dn*x*y - #{points in [0,x) x [0,y)} over x, y from the
 * points' coordinates and 1; else the largest #{points in [0,x] x [0,y]} -
 * scale*dn*x*y over x, y < 1 from the points. work: qrti_star2d_work_size(m)
 * bytes, any alignment; yrank: an array indexed by the point indices. */
size_t qrti_star2d_work_size(size_t m);
double qrti_star2d_pass(const double *pts, size_t stride, const uint32_t *xo,
			const uint32_t *yo, size_t m, double scale, double dn, int open,
			void *work, uint32_t *yrank);

/* The slab sweep behind qrt_discrepancy_star3d (no argument checks;
 * scratch of the public size): *swept (may be NULL) gets the number of
 * slabs swept with the 2-D pass, out of at most 2n + 1. */
int qrti_star3d(const double *pts, size_t n, void *scratch, double *out, uint64_t *swept);

/* Validation without the public NULL checks. */
int qrti_check(const double *pts, size_t n, unsigned d, size_t *bad);

#endif
