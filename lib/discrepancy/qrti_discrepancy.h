/* SPDX-License-Identifier: MIT */
/* Private helpers shared by lib/discrepancy*.c (not installed). */
#ifndef QRTI_DISCREPANCY_H
#define QRTI_DISCREPANCY_H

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

/* Validation without the public NULL checks. */
int qrti_check(const double *pts, size_t n, unsigned d, size_t *bad);

#endif
