/* SPDX-License-Identifier: MIT */
/* Tests for the star and L2 discrepancies (lib/discrepancy/star.c,
 * lib/discrepancy/l2.c) and the exact orientation predicate
 * (lib/discrepancy/orient2d.c). References are written here from the definitions,
 * independently of the library's algorithms. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "qrt/discrepancy.h"
#include "vectors/discrepancy_kat.h"

#define TOL 1e-12

static uint32_t rnd_below(qrt_mwc *g, uint32_t n)
{
	uint32_t v = 0;
	assert_int_equal(qrt_mwc_bounded(g, n, &v), 0);
	return v;
}

/* Random point sets of several kinds: uniform, on a coarse grid (many ties
 * and exactly collinear points), with 0 and 1 coordinates, duplicates. */
static void fill(qrt_mwc *g, double *p, size_t n, unsigned d, int kind)
{
	size_t i;
	for (i = 0; i < n * d; i++) {
		switch (kind % 4) {
		case 0:
			p[i] = qrt_mwc_double(g);
			break;
		case 1:
			p[i] = (double)rnd_below(g, 5) / 4.0;
			break;
		case 2: {
			uint32_t r = rnd_below(g, 8);
			p[i] = r == 0 ? 0.0 : (r == 1 ? 1.0 : qrt_mwc_double(g));
			break;
		}
		default:
			p[i] = i >= d && rnd_below(g, 2) ? p[i - d] : qrt_mwc_double(g);
			break;
		}
	}
}

/* The definition: |vol([0,c)) - #(P in [0,c))/N| evaluated at every corner
 * whose coordinates are a point coordinate, the next double above one (the
 * limit that makes the far faces count), or 1. */
static double star_definition(const double *p, size_t n, unsigned d)
{
	double cand[16][201];
	size_t nc[16], idx[16], i;
	double best = 0;
	unsigned k;
	for (k = 0; k < d; k++) {
		nc[k] = 0;
		for (i = 0; i < n; i++) {
			cand[k][nc[k]++] = p[i * d + k];
			if (p[i * d + k] < 1.0)
				cand[k][nc[k]++] = nextafter(p[i * d + k], 2.0);
		}
		cand[k][nc[k]++] = 1.0;
		idx[k] = 0;
	}
	for (;;) {
		double vol = 1, v;
		size_t cnt = 0;
		for (k = 0; k < d; k++)
			vol *= cand[k][idx[k]];
		for (i = 0; i < n; i++) {
			for (k = 0; k < d; k++)
				if (!(p[i * d + k] < cand[k][idx[k]]))
					break;
			cnt += k == d;
		}
		v = fabs(vol - (double)cnt / (double)n);
		if (v > best)
			best = v;
		for (k = 0; k < d; k++) {
			if (++idx[k] < nc[k])
				break;
			idx[k] = 0;
		}
		if (k == d)
			break;
	}
	return best;
}

static double star2d(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_star2d_scratch_size(n);
	void *s = malloc(ss);
	double v = -1;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_star2d(p, n, s, ss, &v), 0);
	free(s);
	return v;
}

static void star1d_matches_definition(void **state)
{
	qrt_mwc g;
	double x[100], v, w, sorted[100];
	uint32_t scratch[256];
	size_t n, i, j;
	int kind;
	(void)state;
	qrt_mwc_seed64(&g, 1);
	for (kind = 0; kind < 4; kind++)
		for (n = 1; n <= 100; n += (n < 10 ? 1 : 13)) {
			fill(&g, x, n, 1, kind);
			assert_int_equal(qrt_discrepancy_star1d(x, n, scratch, sizeof scratch, &v), 0);
			assert_true(fabs(v - star_definition(x, n, 1)) < TOL);
			memcpy(sorted, x, n * sizeof *x);
			for (i = 1; i < n; i++)
				for (j = i; j > 0 && sorted[j] < sorted[j - 1]; j--) {
					double t = sorted[j];
					sorted[j] = sorted[j - 1];
					sorted[j - 1] = t;
				}
			assert_int_equal(qrt_discrepancy_star1d_sorted(sorted, n, &w), 0);
			assert_true(v == w);
		}
	/* the centred lattice (2i+1)/(2N) has D* = 1/(2N) exactly */
	for (n = 1; n <= 100; n++) {
		for (i = 0; i < n; i++)
			x[i] = (2.0 * (double)i + 1) / (2.0 * (double)n);
		assert_int_equal(qrt_discrepancy_star1d_sorted(x, n, &v), 0);
		assert_true(fabs(v - 0.5 / (double)n) < 1e-15);
	}
	/* unsorted input to the sorted variant is an error, not a number */
	x[0] = 0.7;
	x[1] = 0.2;
	assert_int_equal(qrt_discrepancy_star1d_sorted(x, 2, &v), QRT_EINVAL);
}

static void star2d_matches_definition(void **state)
{
	qrt_mwc g;
	double p[2 * 60], brute;
	size_t n;
	int kind, rep;
	(void)state;
	qrt_mwc_seed64(&g, 2);
	for (kind = 0; kind < 4; kind++)
		for (n = 1; n <= 60; n += (n < 12 ? 1 : 16))
			for (rep = 0; rep < 4; rep++) {
				double fast, def;
				fill(&g, p, n, 2, kind);
				fast = star2d(p, n);
				def = star_definition(p, n, 2);
				assert_int_equal(qrt_discrepancy_star_brute(p, n, 2, &brute), 0);
				if (fabs(fast - def) > TOL || fabs(brute - def) > TOL)
					fail_msg("n=%zu kind=%d fast %.17g brute %.17g def %.17g",
						 n, kind, fast, brute, def);
			}
}

/* The fast algorithm against the library's grid brute force on bigger sets
 * than the definition can afford. */
static void star2d_matches_brute_large(void **state)
{
	qrt_mwc g;
	static double p[2 * 400];
	size_t sizes[] = { 100, 257, 400 };
	size_t s;
	int kind;
	(void)state;
	qrt_mwc_seed64(&g, 3);
	for (kind = 0; kind < 4; kind++)
		for (s = 0; s < 3; s++) {
			double brute, fast;
			fill(&g, p, sizes[s], 2, kind);
			fast = star2d(p, sizes[s]);
			assert_int_equal(qrt_discrepancy_star_brute(p, sizes[s], 2, &brute), 0);
			if (fabs(fast - brute) > TOL)
				fail_msg("n=%zu kind=%d fast %.17g brute %.17g", sizes[s], kind,
					 fast, brute);
		}
}

static void star_known_values(void **state)
{
	double p[8], v;
	(void)state;
	/* one point at the centre: the closed box [0,1/2]^2 holds it, 1 - 1/4 */
	p[0] = p[1] = 0.5;
	v = star2d(p, 1);
	assert_true(fabs(v - 0.75) < 1e-15);
	/* one point at (1, 1) is in no box: the open box [0,1)^2 misses it */
	p[0] = p[1] = 1.0;
	assert_true(fabs(star2d(p, 1) - 1.0) < 1e-15);
	/* at the origin it is in every box with positive volume */
	p[0] = p[1] = 0.0;
	assert_true(fabs(star2d(p, 1) - 1.0) < 1e-15);
	/* two copies of one point behave like one point */
	p[0] = p[2] = 0.25;
	p[1] = p[3] = 0.75;
	v = star2d(p, 2);
	assert_true(fabs(v - star_definition(p, 2, 2)) < TOL);
	p[0] = 0.25;
	p[1] = 0.75;
	assert_true(fabs(star2d(p, 1) - v) < 1e-15);
}

static void star_brute_3d_matches_definition(void **state)
{
	qrt_mwc g;
	double p[3 * 14], v;
	size_t n;
	int kind;
	(void)state;
	qrt_mwc_seed64(&g, 4);
	for (kind = 0; kind < 4; kind++)
		for (n = 1; n <= 14; n += 3) {
			fill(&g, p, n, 3, kind);
			assert_int_equal(qrt_discrepancy_star_brute(p, n, 3, &v), 0);
			assert_true(fabs(v - star_definition(p, n, 3)) < TOL);
		}
	/* d = 1 agrees with the 1D algorithm */
	for (n = 1; n <= 30; n++) {
		double w;
		uint32_t s[100];
		fill(&g, p, n > 14 ? 14 : n, 1, (int)n);
		assert_int_equal(qrt_discrepancy_star_brute(p, n > 14 ? 14 : n, 1, &v), 0);
		assert_int_equal(qrt_discrepancy_star1d(p, n > 14 ? 14 : n, s, sizeof s, &w), 0);
		assert_true(fabs(v - w) < TOL);
	}
	assert_int_equal(qrt_discrepancy_star_brute(p, 2, QRT_DISCREPANCY_BRUTE_MAX_DIM + 1, &v),
			 QRT_ERANGE);
}

static void bad_input_is_an_error(void **state)
{
	double p[6] = { 0.5, 0.5, 0.25, 0.75, 0.1, 0.9 }, v = 42;
	unsigned char s[4096];
	size_t bad = 99;
	(void)state;
	assert_int_equal(qrt_discrepancy_star2d(p, 0, s, sizeof s, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star1d(p, 0, s, sizeof s, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_STAR, p, 0, 2, &v, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_brute(p, 0, 2, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star2d(p, 3, s, 10, &v), QRT_ENOSPC);
	assert_int_equal(qrt_discrepancy_star2d(p, 3, NULL, sizeof s, &v), QRT_ENOSPC);
	p[3] = NAN;
	assert_int_equal(qrt_discrepancy_star2d(p, 3, s, sizeof s, &v), QRT_ENUMERIC);
	assert_int_equal(qrt_discrepancy_check(p, 3, 2, &bad), QRT_ENUMERIC);
	assert_int_equal(bad, 3);
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_MIXTURE, p, 3, 2, &v, NULL), QRT_ENUMERIC);
	p[3] = INFINITY;
	assert_int_equal(qrt_discrepancy_star_brute(p, 3, 2, &v), QRT_ENUMERIC);
	p[3] = 1.0000000000000002;
	assert_int_equal(qrt_discrepancy_star2d(p, 3, s, sizeof s, &v), QRT_EINVAL);
	p[3] = -1e-300;
	assert_int_equal(qrt_discrepancy_star1d(p + 3, 1, s, sizeof s, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_CENTERED, p, 3, 2, &v, NULL), QRT_EINVAL);
	assert_true(v == 42); /* never written on failure */
	p[3] = -0.0; /* minus zero is zero */
	assert_int_equal(qrt_discrepancy_star2d(p, 3, s, sizeof s, &v), 0);
	assert_int_equal(qrt_discrepancy_l2((enum qrt_l2_kind)7, p, 3, 2, &v, NULL), QRT_EINVAL);
	assert_true(qrt_discrepancy_star2d_scratch_size(QRT_DISCREPANCY_MAX_N + 1) == SIZE_MAX);
}

/* In 1D the L2-star discrepancy of the centred lattice is 1/(12 N^2) squared
 * (Warnock); the wrap-around and centered ones of a single point have closed
 * forms too. */
static void l2_known_values(void **state)
{
	double x[64], v, sq;
	size_t n, i;
	(void)state;
	for (n = 1; n <= 64; n++) {
		for (i = 0; i < n; i++)
			x[i] = (2.0 * (double)i + 1) / (2.0 * (double)n);
		assert_int_equal(qrt_discrepancy_l2(QRT_L2_STAR, x, n, 1, &v, &sq), 0);
		assert_true(fabs(sq - 1.0 / (12.0 * (double)n * (double)n)) < 1e-15);
		assert_true(fabs(v * v - sq) < 1e-15);
	}
	/* one point x in 1D, wrap-around: -4/3 + 3/2 = 1/6 wherever it is */
	x[0] = 0.3;
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_WRAPAROUND, x, 1, 1, NULL, &sq), 0);
	assert_true(fabs(sq - 1.0 / 6.0) < 1e-15);
	/* centered, one point at 1/2 in 1D: 13/12 - 2 + 1 = 1/12 */
	x[0] = 0.5;
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_CENTERED, x, 1, 1, NULL, &sq), 0);
	assert_true(fabs(sq - 1.0 / 12.0) < 1e-15);
}

/* Near-collinear points where the rounded determinant has the wrong sign:
 * a = (2^-10 + i u, 2^-10 + j u), b = (1/2, 1/2), c = (1, 1), u = 2^-62; the
 * exact orientation is sign(j - i). */
static void orient2d_exact(void **state)
{
	double b[2] = { 0.5, 0.5 }, c[2] = { 1, 1 };
	int i, j, naive_wrong = 0;
	(void)state;
	for (i = -32; i <= 32; i++)
		for (j = -32; j <= 32; j++) {
			double a[2];
			volatile double p1, p2;
			double det;
			a[0] = 0x1p-10 + i * 0x1p-62;
			a[1] = 0x1p-10 + j * 0x1p-62;
			assert_int_equal(qrt_orient2d(a, b, c), (j > i) - (j < i));
			/* each product stored, so rounded to double also on x87 */
			p1 = (b[0] - a[0]) * (c[1] - a[1]);
			p2 = (b[1] - a[1]) * (c[0] - a[0]);
			det = p1 - p2;
			naive_wrong += ((det > 0) - (det < 0)) != (j > i) - (j < i);
		}
	assert_true(naive_wrong > 0); /* the test is one the naive formula fails */
	/* subnormal coordinates: products underflow, the sign must not */
	{
		double a[2] = { 0, 0 }, p[2] = { 3 * 0x1p-1074, 5 * 0x1p-1074 };
		double q[2] = { 6 * 0x1p-1074, 10 * 0x1p-1074 };
		double r[2] = { 6 * 0x1p-1074, 11 * 0x1p-1074 };
		double s[2] = { 1, 0x1p-1074 };
		assert_int_equal(qrt_orient2d(a, p, q), 0);
		assert_int_equal(qrt_orient2d(a, p, r), 1);
		assert_int_equal(qrt_orient2d(a, r, p), -1);
		assert_int_equal(qrt_orient2d(a, s, p), 1);
	}
	/* exactly collinear dyadic points anywhere in the square */
	{
		qrt_mwc g;
		int k;
		qrt_mwc_seed64(&g, 9);
		for (k = 0; k < 10000; k++) {
			double a[2], d[2], p1[2], p2[2];
			uint32_t m = rnd_below(&g, 3) + 1;
			a[0] = rnd_below(&g, 1u << 20) * 0x1p-22;
			a[1] = rnd_below(&g, 1u << 20) * 0x1p-22;
			d[0] = rnd_below(&g, 1u << 30) * 0x1p-32;
			d[1] = rnd_below(&g, 1u << 30) * 0x1p-32;
			p1[0] = a[0] + d[0];
			p1[1] = a[1] + d[1];
			p2[0] = a[0] + m * d[0];
			p2[1] = a[1] + m * d[1];
			assert_int_equal(qrt_orient2d(a, p1, p2), 0);
			p2[1] += 0x1p-52;
			assert_int_equal(qrt_orient2d(a, p1, p2), d[0] > 0 ? 1 : (d[0] < 0 ? -1 : 0));
		}
	}
}

/* Tie-heavy and subnormal sets against exact rational star discrepancies
 * (tests/vectors/discrepancy_vectors.py): every algorithm that takes the
 * set must give the exact value to the last bits. */
static void star_exact_kat(void **state)
{
	size_t i;
	unsigned char s[4096];
	(void)state;
	for (i = 0; i < sizeof star_kat / sizeof star_kat[0]; i++) {
		const struct disc_kat *k = &star_kat[i];
		double v = -1;
		assert_int_equal(qrt_discrepancy_star_brute(k->pts, k->n, k->d, &v), 0);
		if (fabs(v - k->value) > 1e-15)
			fail_msg("%s: brute %.17g, exact %.17g", k->name, v, k->value);
		if (k->d == 1) {
			assert_int_equal(qrt_discrepancy_star1d(k->pts, k->n, s, sizeof s, &v), 0);
			if (fabs(v - k->value) > 1e-15)
				fail_msg("%s: star1d %.17g, exact %.17g", k->name, v, k->value);
		}
		if (k->d == 2) {
			assert_int_equal(qrt_discrepancy_star2d(k->pts, k->n, s, sizeof s, &v), 0);
			if (fabs(v - k->value) > 1e-15)
				fail_msg("%s: star2d %.17g, exact %.17g", k->name, v, k->value);
		}
	}
}

/* The points of tests/vectors/discrepancy_vectors.py's l2_point(). */
static double l2_point(size_t i, unsigned k, unsigned d)
{
	uint32_t h = (uint32_t)(i * d + k) * 2654435761u + 0x9E3779B9u;
	if (h % 61 == 0)
		return 0;
	if (h % 67 == 0)
		return 1;
	return h * 0x1p-32;
}

/* L2 discrepancies where (19/12)^d overflows and 3^-d underflows, against
 * 40-digit decimals: the value to 1e-11 relative (d rounded factors per
 * product), or QRT_ERANGE exactly where the true value is not a normal
 * double; never a NaN, an infinity or an underflowed 0. */
static void l2_large_d(void **state)
{
	size_t i, j;
	(void)state;
	for (i = 0; i < sizeof l2_kat / sizeof l2_kat[0]; i++) {
		const struct l2_kat *k = &l2_kat[i];
		double *p = malloc(k->n * k->d * sizeof *p), v = -1, sq = -1, tol;
		unsigned c;
		assert_non_null(p);
		for (j = 0; j < k->n; j++)
			for (c = 0; c < k->d; c++)
				p[j * k->d + c] = l2_point(j, c, k->d);
		tol = 1e-11 * (1 + k->d / 1000.0);
		assert_int_equal(qrt_discrepancy_l2((enum qrt_l2_kind)k->kind, p, k->n, k->d,
						    NULL, &sq),
				 k->sq_in_range ? 0 : QRT_ERANGE);
		if (k->sq_in_range && !(fabs(sq - k->sq) <= tol * k->sq))
			fail_msg("kind %d n %zu d %u: square %.17g, want %.17g", k->kind,
				 k->n, k->d, sq, k->sq);
		assert_int_equal(qrt_discrepancy_l2((enum qrt_l2_kind)k->kind, p, k->n, k->d,
						    &v, NULL),
				 k->disc_in_range ? 0 : QRT_ERANGE);
		if (k->disc_in_range && !(fabs(v - k->disc) <= tol * k->disc))
			fail_msg("kind %d n %zu d %u: %.17g, want %.17g", k->kind, k->n, k->d,
				 v, k->disc);
		/* both asked: ERANGE if either is out of range, nothing written */
		v = sq = 42;
		assert_int_equal(qrt_discrepancy_l2((enum qrt_l2_kind)k->kind, p, k->n, k->d,
						    &v, &sq),
				 k->sq_in_range && k->disc_in_range ? 0 : QRT_ERANGE);
		if (!(k->sq_in_range && k->disc_in_range))
			assert_true(v == 42 && sq == 42);
		free(p);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(star1d_matches_definition),
		cmocka_unit_test(star2d_matches_definition),
		cmocka_unit_test(star2d_matches_brute_large),
		cmocka_unit_test(star_known_values),
		cmocka_unit_test(star_brute_3d_matches_definition),
		cmocka_unit_test(bad_input_is_an_error),
		cmocka_unit_test(l2_known_values),
		cmocka_unit_test(orient2d_exact),
		cmocka_unit_test(star_exact_kat),
		cmocka_unit_test(l2_large_d),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
