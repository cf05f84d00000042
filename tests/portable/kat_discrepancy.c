/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the discrepancies (lib/discrepancy/): the exact
 * rational edge and star values of tests/vectors/discrepancy_kat.h (tie-
 * heavy and subnormal sets; issue 13's (0.3,0.3), (0.3,0), (0.3,5e-324)),
 * the L2 family at large d against 40-digit decimals (or QRT_ERANGE), and
 * the exact orientation predicate on subnormal points. The cmocka twins are
 * tests/test_discrepancy.c and tests/test_edge.c. Registered in runner.c as
 * X(discrepancy).
 */
#include <math.h>

#include "qrt/discrepancy.h"
#include "vectors/discrepancy_kat.h"
#include "prt.h"

static uint64_t scratch[4096];

static int close_to(double got, double want, double abs_tol)
{
	return fabs(got - want) <= abs_tol;
}

static void exact_sets(void)
{
	size_t i;
	prt_group("edge");
	for (i = 0; i < PRT_N_OF(edge_kat); i++) {
		const struct disc_kat *k = &edge_kat[i];
		double v = -1;
		prt_where("set", i);
		PRT_EQ(qrt_discrepancy_edge(k->pts, k->n, scratch, sizeof scratch, &v), 0);
		PRT_CHECK(close_to(v, k->value, 1e-15));
		v = -1;
		PRT_EQ(qrt_discrepancy_edge_brute(k->pts, k->n, &v), 0);
		PRT_CHECK(close_to(v, k->value, 1e-15));
	}
	prt_group("star");
	for (i = 0; i < PRT_N_OF(star_kat); i++) {
		const struct disc_kat *k = &star_kat[i];
		double v = -1;
		prt_where("set", i);
		PRT_EQ(qrt_discrepancy_star_brute(k->pts, k->n, k->d, &v), 0);
		PRT_CHECK(close_to(v, k->value, 1e-15));
		if (k->d == 2) {
			PRT_EQ(qrt_discrepancy_star2d(k->pts, k->n, scratch, sizeof scratch, &v), 0);
			PRT_CHECK(close_to(v, k->value, 1e-15));
		}
	}
}

/* tests/vectors/discrepancy_vectors.py's l2_point() */
static double l2_point(size_t i, unsigned k, unsigned d)
{
	uint32_t h = (uint32_t)(i * d + k) * 2654435761u + 0x9E3779B9u;
	if (h % 61 == 0)
		return 0;
	if (h % 67 == 0)
		return 1;
	return h * 0x1p-32;
}

static void l2_large_d(void)
{
	static double p[20000];
	size_t i, j;
	prt_group("l2");
	for (i = 0; i < PRT_N_OF(l2_kat); i++) {
		const struct l2_kat *k = &l2_kat[i];
		double v = -1, sq = -1, tol = 1e-11 * (1 + k->d / 1000.0);
		unsigned c;
		prt_where("case", i);
		if (!PRT_CHECK(k->n * k->d <= PRT_N_OF(p)))
			continue;
		for (j = 0; j < k->n; j++)
			for (c = 0; c < k->d; c++)
				p[j * k->d + c] = l2_point(j, c, k->d);
		PRT_EQ(qrt_discrepancy_l2((enum qrt_l2_kind)k->kind, p, k->n, k->d, NULL, &sq),
		       k->sq_in_range ? 0 : QRT_ERANGE);
		if (k->sq_in_range)
			PRT_CHECK(fabs(sq - k->sq) <= tol * k->sq);
		PRT_EQ(qrt_discrepancy_l2((enum qrt_l2_kind)k->kind, p, k->n, k->d, &v, NULL),
		       k->disc_in_range ? 0 : QRT_ERANGE);
		if (k->disc_in_range)
			PRT_CHECK(fabs(v - k->disc) <= tol * k->disc);
	}
}

static void orient(void)
{
	double a[2] = { 0, 0 }, p[2] = { 3 * 0x1p-1074, 5 * 0x1p-1074 };
	double q[2] = { 6 * 0x1p-1074, 10 * 0x1p-1074 };
	double r[2] = { 6 * 0x1p-1074, 11 * 0x1p-1074 };
	double s[2] = { 1, 0x1p-1074 };
	prt_group("orient2d");
	PRT_EQ(qrt_orient2d(a, p, q), 0);
	PRT_EQ(qrt_orient2d(a, p, r), 1);
	PRT_EQ(qrt_orient2d(a, r, p), (uint64_t)-1);
	PRT_EQ(qrt_orient2d(a, s, p), 1);
}

void prt_kat_discrepancy(void)
{
	exact_sets();
	l2_large_d();
	orient();
}
