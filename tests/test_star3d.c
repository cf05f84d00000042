/* SPDX-License-Identifier: MIT */
/* Tests for the exact 3D star discrepancy (lib/discrepancy/star3d.c) and
 * the threshold-accepting lower bound in any dimension (star_ta.c): the
 * slab sweep equals the O(N^4) brute force (itself checked against the
 * definition in test_discrepancy.c) on uniform, tie-heavy, 0/1-boundary,
 * duplicate and lattice sets and on the exact rational vectors; the lower
 * bound never exceeds the exact value and reaches it on most small sets. */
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
#include "discrepancy/qrti_discrepancy.h"
#include "vectors/discrepancy_kat.h"

#define TOL 1e-12

static uint32_t rnd_below(qrt_mwc *g, uint32_t n)
{
	uint32_t v = 0;
	assert_int_equal(qrt_mwc_bounded(g, n, &v), 0);
	return v;
}

#define NKINDS 6

static void fill(qrt_mwc *g, double *p, size_t n, unsigned d, int kind)
{
	size_t i;
	for (i = 0; i < n * d; i++) {
		switch (kind) {
		case 0: /* uniform */
			p[i] = qrt_mwc_double(g);
			break;
		case 1: /* 5-level grid: ties in every coordinate */
			p[i] = (double)rnd_below(g, 5) / 4;
			break;
		case 2: /* 0 and 1 coordinates */
			switch (rnd_below(g, 6)) {
			case 0:
				p[i] = 0;
				break;
			case 1:
				p[i] = 1;
				break;
			default:
				p[i] = qrt_mwc_double(g);
			}
			break;
		case 3: /* duplicates of earlier points */
			if (i >= d && i % d == 0 && rnd_below(g, 2)) {
				size_t from = rnd_below(g, (uint32_t)(i / d));
				memcpy(p + i, p + from * d, d * sizeof *p);
				i += d - 1;
			} else {
				p[i] = qrt_mwc_double(g);
			}
			break;
		case 4: /* 3-level grid with 1: many points on the far faces */
			p[i] = (double)rnd_below(g, 3) / 2;
			break;
		default: /* one coordinate shared by all (a single z slab) */
			p[i] = i % d == d - 1 ? 0.625 : qrt_mwc_double(g);
			break;
		}
	}
}

static double star3d(const double *p, size_t n, uint64_t *swept)
{
	size_t ss = qrt_discrepancy_star3d_scratch_size(n);
	void *s = malloc(ss);
	double v = -1, w = -2;
	uint64_t sw = 0;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_star3d(p, n, s, ss, &v), 0);
	assert_int_equal(qrti_star3d(p, n, s, &w, &sw), 0);
	assert_true(v == w);
	assert_true(sw >= 1 && sw <= 2 * n + 1);
	if (swept)
		*swept = sw;
	free(s);
	return v;
}

static double brute(const double *p, size_t n, unsigned d)
{
	double v = -1;
	assert_int_equal(qrt_discrepancy_star_brute(p, n, d, &v), 0);
	return v;
}

static void matches_brute(void **state)
{
	static double p[3 * 48];
	qrt_mwc g;
	int kind, rep, pruned = 0;
	(void)state;
	qrt_mwc_seed64(&g, 51);
	for (kind = 0; kind < NKINDS; kind++)
		for (rep = 0; rep < 30; rep++) {
			size_t n = rep < 24 ? 1 + (size_t)rep : 24 + 4 * (size_t)(rep - 24);
			uint64_t sw;
			double a, b;
			fill(&g, p, n, 3, kind);
			a = star3d(p, n, &sw);
			b = brute(p, n, 3);
			if (fabs(a - b) > TOL)
				fail_msg("kind %d n=%zu: slab sweep %.17g brute %.17g", kind, n, a, b);
			pruned += sw < 2 * n;
		}
	/* the bounds skip slabs on most sets, so that path is exercised */
	assert_true(pruned > NKINDS * 30 / 2);
}

static void known_values(void **state)
{
	double one[3] = { 1, 1, 1 }, zero[3] = { 0, 0, 0 }, mid[3] = { 0.5, 0.5, 0.5 };
	double lat[3 * 4];
	size_t i;
	(void)state;
	/* a point at (1,1,1) is in no box: [0,1)^3 is empty */
	assert_true(star3d(one, 1, NULL) == 1.0);
	/* at the origin: in every closed box, the smallest has volume 0 */
	assert_true(star3d(zero, 1, NULL) == 1.0);
	/* at the centre: the closed box [0,1/2]^3 holds it, volume 1/8 */
	assert_true(fabs(star3d(mid, 1, NULL) - 0.875) < 1e-15);
	/* 4 points on the diagonal at (2i+1)/8 */
	for (i = 0; i < 4; i++)
		lat[3 * i] = lat[3 * i + 1] = lat[3 * i + 2] = (2.0 * (double)i + 1) / 8;
	assert_true(fabs(star3d(lat, 4, NULL) - brute(lat, 4, 3)) < TOL);
	for (i = 0; i < sizeof star_kat / sizeof star_kat[0]; i++) {
		const struct disc_kat *k = &star_kat[i];
		double v;
		if (k->d != 3)
			continue;
		v = star3d(k->pts, k->n, NULL);
		if (fabs(v - k->value) > 1e-15)
			fail_msg("%s: slab sweep %.17g, exact %.17g", k->name, v, k->value);
	}
}

/* Permuting the coordinates permutes the boxes: the value is the same with
 * any axis as the sweep axis. */
static void axis_symmetry(void **state)
{
	double p[3 * 40], q[3 * 40];
	static const int perm[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 },
					{ 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
	qrt_mwc g;
	int rep, k;
	(void)state;
	qrt_mwc_seed64(&g, 52);
	for (rep = 0; rep < 8; rep++) {
		size_t n = 10 + 4 * (size_t)rep, i;
		double v;
		fill(&g, p, n, 3, rep % NKINDS);
		v = star3d(p, n, NULL);
		for (k = 1; k < 6; k++) {
			for (i = 0; i < n; i++) {
				q[3 * i] = p[3 * i + perm[k][0]];
				q[3 * i + 1] = p[3 * i + perm[k][1]];
				q[3 * i + 2] = p[3 * i + perm[k][2]];
			}
			if (fabs(star3d(q, n, NULL) - v) > TOL)
				fail_msg("rep %d permutation %d: %.17g vs %.17g", rep, k,
					 star3d(q, n, NULL), v);
		}
	}
}

static double ta(const double *p, size_t n, unsigned d, uint64_t iters, uint64_t seed)
{
	struct qrt_star_ta_params pa;
	size_t ss = qrt_discrepancy_star_ta_scratch_size(n, d);
	void *s = malloc(ss);
	double v = -1;
	assert_non_null(s);
	pa.iterations = iters;
	pa.trials = 2;
	pa.seed = seed;
	assert_int_equal(qrt_discrepancy_star_ta(p, n, d, &pa, s, ss, &v), 0);
	free(s);
	return v;
}

/* The lower bound on small sets in d = 1..6 against the brute force: never
 * above it, equal on most (the count is printed; docs/discrepancy.md). */
static void ta_lower_bound(void **state)
{
	static double p[16 * 6];
	qrt_mwc g;
	unsigned d;
	int total = 0, reached = 0;
	(void)state;
	qrt_mwc_seed64(&g, 53);
	for (d = 1; d <= 6; d++) {
		int sets = d <= 3 ? 20 : (d == 4 ? 40 : (d == 5 ? 20 : 12)), set, here = 0;
		for (set = 0; set < sets; set++) {
			/* the brute force is O(n^(d+1) d) */
			size_t n = 4 + (size_t)set % (d <= 4 ? 12 : (d == 5 ? 7 : 5));
			double lb, ex;
			fill(&g, p, n, d, set % 4);
			lb = ta(p, n, d, 2000, (uint64_t)set);
			ex = brute(p, n, d);
			if (lb > ex + 1e-15)
				fail_msg("d=%u set %d: lower bound %.17g above exact %.17g", d, set, lb,
					 ex);
			here += lb >= ex - TOL;
		}
		print_message("d=%u: the lower bound reaches the exact value on %d of %d sets\n",
			      d, here, sets);
		total += sets;
		reached += here;
	}
	assert_true(reached >= total * 9 / 10);
	/* a larger 3D set against the slab sweep */
	{
		static double q[3 * 300];
		double ex, lb;
		fill(&g, q, 300, 3, 0);
		ex = star3d(q, 300, NULL);
		lb = ta(q, 300, 3, 5000, 1);
		assert_true(lb <= ex + 1e-15);
		assert_true(lb >= 0.95 * ex);
	}
}

static void ta_errors(void **state)
{
	double p[8] = { 0.5, 0.5, 0.5, 0.5, 0.25, 0.25, 0.25, 0.25 }, v = 7, w;
	struct qrt_star_ta_params pa = { 100, 1, 9 };
	size_t ss = qrt_discrepancy_star_ta_scratch_size(2, 4);
	void *s = malloc(ss);
	(void)state;
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, NULL, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_ta(p, 0, 4, &pa, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 0, &pa, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_ta(p, 1, QRT_DISCREPANCY_TA_MAX_DIM + 1, &pa, s, ss,
						 &v),
			 QRT_ERANGE);
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss - 1, &v), QRT_ENOSPC);
	pa.iterations = 0;
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss, &v), QRT_EINVAL);
	pa.iterations = 100;
	pa.trials = 0;
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss, &v), QRT_EINVAL);
	pa.trials = 1;
	p[7] = NAN;
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss, &v), QRT_ENUMERIC);
	assert_true(v == 7);
	p[7] = 0.25;
	/* deterministic for a seed */
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss, &v), 0);
	assert_int_equal(qrt_discrepancy_star_ta(p, 2, 4, &pa, s, ss, &w), 0);
	assert_true(v == w);
	assert_int_equal(qrt_discrepancy_star_ta_scratch_size(0, 4), SIZE_MAX);
	assert_int_equal(qrt_discrepancy_star_ta_scratch_size(4, QRT_DISCREPANCY_TA_MAX_DIM + 1),
			 SIZE_MAX);
	free(s);
}

static void errors(void **state)
{
	double p[6] = { 0.5, 0.5, 0.5, 0.25, 0.25, 0.25 }, v = 7;
	unsigned char small[64];
	size_t ss = qrt_discrepancy_star3d_scratch_size(2);
	void *s = malloc(ss);
	(void)state;
	assert_int_equal(qrt_discrepancy_star3d(p, 0, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star3d(NULL, 2, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star3d(p, 2, s, ss, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star3d(p, 2, small, sizeof small, &v), QRT_ENOSPC);
	assert_int_equal(qrt_discrepancy_star3d(p, 2, NULL, ss, &v), QRT_ENOSPC);
	p[5] = NAN;
	assert_int_equal(qrt_discrepancy_star3d(p, 2, s, ss, &v), QRT_ENUMERIC);
	p[5] = 1.5;
	assert_int_equal(qrt_discrepancy_star3d(p, 2, s, ss, &v), QRT_EINVAL);
	assert_true(v == 7);
	assert_int_equal(qrt_discrepancy_star3d_scratch_size(QRT_DISCREPANCY_MAX_N + 1), SIZE_MAX);
	free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(matches_brute),
		cmocka_unit_test(known_values),
		cmocka_unit_test(axis_symmetry),
		cmocka_unit_test(errors),
		cmocka_unit_test(ta_lower_bound),
		cmocka_unit_test(ta_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
