/* SPDX-License-Identifier: MIT */
/*
 * Every discrepancy function on point sets made from the input: the fast
 * algorithms against the brute-force ones (star 1D/2D, edge), range checks
 * (every value in [0, 1], L2 values finite and >= 0 or QRT_ERANGE), and the
 * L2 family against a plain closed-form evaluation written here. The
 * coordinates come from a table of hard values (0, 1, subnormals, values
 * an ulp apart, k/8 ties) or from the raw bytes, so ties, duplicates and
 * underflow are common.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/discrepancy.h"

static const double special[16] = {
	0.0, 0x1p-1074, 3 * 0x1p-1074, 0x1p-1022, 0x1p-600, 0.25, 0.5, 0.5 - 0x1p-54,
	0.5 + 0x1p-53, 0.75, 1 - 0x1p-53, 1.0, 0.3, 0.1, 1.0 / 3, 0.125
};

static double coord(const uint8_t **p, const uint8_t *end)
{
	uint8_t b;
	if (*p >= end)
		return 0.5;
	b = *(*p)++;
	if (b < 0x80)
		return special[b & 15];
	if (b < 0xc0)
		return (double)(b & 7) / 8.0;
	if (end - *p >= 4) { /* 32 random bits */
		uint32_t u = (uint32_t)(*p)[0] | (uint32_t)(*p)[1] << 8 |
			     (uint32_t)(*p)[2] << 16 | (uint32_t)(*p)[3] << 24;
		*p += 4;
		return b & 1 ? u * 0x1p-32 : u * 0x1p-1074;
	}
	return special[b & 15];
}

static void check_unit(double v, const char *what)
{
	if (!(v >= 0 && v <= 1)) {
		fprintf(stderr, "%s = %.17g outside [0,1]\n", what, v);
		abort();
	}
}

static void agree(double a, double b, double tol, const char *what)
{
	if (!(fabs(a - b) <= tol)) {
		fprintf(stderr, "%s: %.17g vs %.17g\n", what, a, b);
		abort();
	}
}

/* SciPy's closed forms, directly (no compensation, no exponent) */
static double l2_plain(int kind, const double *x, size_t n, unsigned d)
{
	double c0 = kind == 0 ? pow(1.0 / 3, d) : kind == 1 ? pow(13.0 / 12, d)
			  : kind == 2 ? -pow(4.0 / 3, d) : pow(19.0 / 12, d);
	double s1 = 0, s2 = 0;
	size_t i, j;
	unsigned k;
	for (i = 0; i < n; i++) {
		double p = 1;
		for (k = 0; k < d; k++) {
			double v = x[i * d + k], a = fabs(v - 0.5);
			p *= kind == 0 ? (1 - v * v) / 2 : kind == 1 ? 1 + a / 2 - a * a / 2
			     : kind == 2 ? 0 : 5.0 / 3 - a / 4 - a * a / 4;
		}
		s1 += p;
		for (j = 0; j < n; j++) {
			double q = 1;
			for (k = 0; k < d; k++) {
				double u = x[i * d + k], v = x[j * d + k];
				double a = fabs(u - 0.5), b = fabs(v - 0.5), c = fabs(u - v);
				q *= kind == 0 ? 1 - (u > v ? u : v)
				     : kind == 1 ? 1 + a / 2 + b / 2 - c / 2
				     : kind == 2 ? 1.5 - c * (1 - c)
						 : 15.0 / 8 - a / 4 - b / 4 - 3 * c / 4 + c * c / 2;
			}
			s2 += q;
		}
	}
	return c0 - 2 * s1 / (double)n + s2 / ((double)n * (double)n);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static double pts[3 * 40];
	static unsigned char scratch[1 << 16];
	const uint8_t *p = data, *end = data + size;
	size_t n, i;
	unsigned d;
	double a, b;
	int kind;
	if (size < 2)
		return 0;
	d = 1 + data[1] % 3;
	n = 1 + data[0] % (d == 3 ? 10 : 24); /* the 3D brute force is O(n^4) */
	p += 2;
	for (i = 0; i < n * d; i++)
		pts[i] = coord(&p, end);
	if (qrt_discrepancy_check(pts, n, d, NULL))
		abort();
	/* star */
	if (qrt_discrepancy_star_brute(pts, n, d, &a))
		abort();
	check_unit(a, "star brute");
	if (d == 1) {
		if (qrt_discrepancy_star1d(pts, n, scratch, sizeof scratch, &b))
			abort();
		agree(a, b, 1e-15, "star1d vs brute");
	}
	if (d == 2) {
		if (qrt_discrepancy_star2d(pts, n, scratch, sizeof scratch, &b))
			abort();
		agree(a, b, 1e-15, "star2d vs brute");
		if (qrt_discrepancy_edge_brute(pts, n, &a) ||
		    qrt_discrepancy_edge(pts, n, scratch, sizeof scratch, &b))
			abort();
		check_unit(a, "edge brute");
		agree(a, b, 1e-12, "edge sweep vs brute");
	}
	/* L2 family */
	for (kind = 0; kind < 4; kind++) {
		double v = -1, sq = -1, ref = l2_plain(kind, pts, n, d);
		int rc = qrt_discrepancy_l2((enum qrt_l2_kind)kind, pts, n, d, &v, &sq);
		if (rc == QRT_ERANGE) {
			/* only when the value really is out of the normal range */
			if (!(ref < 1e-290 || ref > 1e290))
				abort();
			continue;
		}
		if (rc || !(sq >= 0) || !isfinite(sq) || !(v >= 0) || fabs(v * v - sq) > 1e-12 * sq + 1e-300)
			abort();
		agree(sq, ref < 0 ? 0 : ref, 1e-12 * (1 + fabs(ref)) + 1e-14, "l2 vs plain");
	}
	return 0;
}
