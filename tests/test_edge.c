/* SPDX-License-Identifier: MIT */
/* Tests for the edge (halfplane) discrepancy (lib/discrepancy/edge.c): the
 * sweep against the O(N^3) method, both against a search over random lines
 * (written here from the definition, with its own area formula), and the
 * counterexample to "the worst edge passes through two points or corners". */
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

static double edge_fast(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_scratch_size(n);
	void *s = malloc(ss);
	double v = -1;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_edge(p, n, s, ss, &v), 0);
	free(s);
	return v;
}

static double edge_brute(const double *p, size_t n)
{
	double v = -1;
	assert_int_equal(qrt_discrepancy_edge_brute(p, n, &v), 0);
	return v;
}

/* Integral over x in [0,1] of clamp(a + b x, 0, 1): the area of the square
 * below the line y = a + b x, from the breakpoints of the clamp. */
static double area_below(double a, double b)
{
	double xs[4], total = 0;
	int m = 0, i;
	xs[m++] = 0;
	if (b != 0) {
		double x0 = -a / b, x1 = (1 - a) / b;
		if (x0 > 0 && x0 < 1)
			xs[m++] = x0;
		if (x1 > 0 && x1 < 1)
			xs[m++] = x1;
	}
	xs[m++] = 1;
	if (m == 4 && xs[1] > xs[2]) {
		double t = xs[1];
		xs[1] = xs[2];
		xs[2] = t;
	}
	for (i = 0; i + 1 < m; i++) {
		double mid = 0.5 * (xs[i] + xs[i + 1]);
		double y = a + b * mid;
		y = y < 0 ? 0 : (y > 1 ? 1 : y);
		total += y * (xs[i + 1] - xs[i]); /* clamp is linear on each piece */
	}
	return total;
}

/* Dense search over lines: for each of K directions theta, the exact sup
 * over the offsets c of the halfplanes {x cos + y sin < c}. Between two
 * consecutive projections of points the count is constant and the area
 * grows with c, so the sup is at a projection, with the points there
 * counted out (for area - fraction) or in (for fraction - area). Only the
 * direction is discretised: the error is at most about pi/K. */
static double dense_search(const double *p, size_t n, int K)
{
	double best = 0, s[16];
	int k;
	for (k = 0; k < K; k++) {
		double th = 3.14159265358979323846 * ((double)k + 0.5) / (double)K;
		double co = cos(th), si = sin(th);
		size_t i, j;
		for (i = 0; i < n; i++)
			s[i] = p[2 * i] * co + p[2 * i + 1] * si;
		for (i = 0; i < n; i++) {
			size_t strict = 0, closed = 0;
			double A = area_below(s[i] / si, -co / si), v1, v2;
			for (j = 0; j < n; j++) {
				strict += s[j] < s[i];
				closed += s[j] <= s[i];
			}
			v1 = A - (double)strict / (double)n;
			v2 = (double)closed / (double)n - A;
			if (v1 > best)
				best = v1;
			if (v2 > best)
				best = v2;
		}
	}
	return best;
}

/* The same candidates minus the corner-bisecting lines: what slide 27's
 * "worst edge through a pair of points or corners" computes. */
static double pairs_only(const double *p, size_t n)
{
	static const double corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
	double best = 0;
	size_t i, j, k, ns = n + 4;
	for (i = 0; i < ns; i++)
		for (j = i + 1; j < ns; j++) {
			const double *a = i < n ? p + 2 * i : corner[i - n];
			const double *b = j < n ? p + 2 * j : corner[j - n];
			double dx = b[0] - a[0], dy = b[1] - a[1], A, s, v;
			size_t left = 0, on = 0;
			if (dx == 0 && dy == 0)
				continue;
			for (k = 0; k < n; k++) {
				int o = qrt_orient2d(a, b, p + 2 * k);
				left += o > 0;
				on += o == 0;
			}
			/* area left of a->b by the test's own formula */
			if (dx != 0) {
				A = area_below(a[1] - dy / dx * a[0], dy / dx);
				if (dx > 0)
					A = 1 - A;
			} else {
				A = dy > 0 ? a[0] : 1 - a[0];
			}
			s = (double)n;
			v = A - (double)left / s;
			if ((double)(left + on) / s - A > v)
				v = (double)(left + on) / s - A;
			if (v > best)
				best = v;
		}
	return best;
}

static void counterexample_to_pair_claim(void **state)
{
	/* One point at (0.1, 0.1). The triangle cut off the corner by the line
	 * through (0.2, 0) and (0, 0.2) has area 0.02 and holds the point on
	 * its edge: 1 - 0.02 = 0.98. Lines through the point and a corner
	 * reach only 1 - 0.1/0.9/2 = 0.944. */
	double p[2] = { 0.1, 0.1 };
	double fast = edge_fast(p, 1), brute = edge_brute(p, 1), pairs = pairs_only(p, 1);
	double dense;
	(void)state;
	dense = dense_search(p, 1, 20000);
	assert_true(fabs(fast - 0.98) < 1e-15);
	assert_true(fabs(brute - 0.98) < 1e-15);
	assert_true(pairs < 0.945);
	assert_true(dense > pairs + 0.03); /* the search beats the slide's claim */
	assert_true(dense <= fast + TOL);
}

static void fill(qrt_mwc *g, double *p, size_t n, int kind)
{
	size_t i;
	for (i = 0; i < 2 * n; i++) {
		switch (kind % 4) {
		case 0:
			p[i] = qrt_mwc_double(g);
			break;
		case 1: /* a 5x5 grid: many exactly collinear triples, duplicates */
			p[i] = (double)rnd_below(g, 5) / 4.0;
			break;
		case 2: { /* boundary and corners */
			uint32_t r = rnd_below(g, 6);
			p[i] = r == 0 ? 0.0 : (r == 1 ? 1.0 : qrt_mwc_double(g));
			break;
		}
		default: /* dyadic with 6 bits: collinear and symmetric exactly */
			p[i] = (double)rnd_below(g, 65) / 64.0;
			break;
		}
	}
}

/* Dense search never exceeds the exact value and gets close to it. */
static void exact_vs_dense_search(void **state)
{
	qrt_mwc g;
	double p[12];
	int set, worst_set = -1;
	double worst_gap = 0;
	int claim_fails = 0;
	(void)state;
	qrt_mwc_seed64(&g, 12);
	for (set = 0; set < 240; set++) {
		size_t n = 1 + (size_t)(set % 6);
		double fast, brute, dense;
		fill(&g, p, n, set % 4);
		fast = edge_fast(p, n);
		brute = edge_brute(p, n);
		dense = dense_search(p, n, 20000);
		if (fabs(fast - brute) > TOL)
			fail_msg("set %d: fast %.17g brute %.17g", set, fast, brute);
		if (dense > fast + 1e-9)
			fail_msg("set %d: a line beats the exact value: %.17g > %.17g", set,
				 dense, fast);
		if (pairs_only(p, n) < fast - 1e-9)
			claim_fails++;
		if (fast - dense > worst_gap) {
			worst_gap = fast - dense;
			worst_set = set;
		}
	}
	if (worst_gap > 5e-4 && getenv("EDGE_DEBUG")) {
		qrt_mwc_seed64(&g, 12);
		for (set = 0; set <= worst_set; set++) {
			size_t n = 1 + (size_t)(set % 6), i;
			fill(&g, p, n, set % 4);
			if (set == worst_set)
				for (i = 0; i < n; i++)
					print_message("%.17g %.17g\n", p[2 * i], p[2 * i + 1]);
		}
	}
	if (worst_gap > 5e-4)
		fail_msg("set %d: exact %.3g above the best line found", worst_set, worst_gap);
	print_message("largest gap exact - search: %.3g (set %d); pair lines alone "
		      "fall short on %d of 240 sets\n", worst_gap, worst_set, claim_fails);
}

static void sweep_matches_brute(void **state)
{
	qrt_mwc g;
	static double p[2 * 300];
	size_t sizes[] = { 2, 3, 7, 16, 40, 90, 150, 300 };
	size_t s;
	int kind;
	(void)state;
	qrt_mwc_seed64(&g, 13);
	for (kind = 0; kind < 4; kind++)
		for (s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
			double fast, brute;
			fill(&g, p, sizes[s], kind);
			fast = edge_fast(p, sizes[s]);
			brute = edge_brute(p, sizes[s]);
			if (fabs(fast - brute) > TOL)
				fail_msg("n=%zu kind=%d fast %.17g brute %.17g", sizes[s], kind,
					 fast, brute);
		}
}

/* The square's symmetries map lines to lines: on dyadic points (exact under
 * x -> 1 - x) every image has the same value. */
static void symmetric_images_agree(void **state)
{
	qrt_mwc g;
	double p[2 * 60], q[2 * 60];
	int rep;
	(void)state;
	qrt_mwc_seed64(&g, 14);
	for (rep = 0; rep < 20; rep++) {
		size_t n = 1 + (size_t)rep * 3, i;
		double v;
		int sym;
		fill(&g, p, n, 3);
		v = edge_fast(p, n);
		for (sym = 1; sym < 8; sym++) {
			for (i = 0; i < n; i++) {
				double x = p[2 * i], y = p[2 * i + 1], t;
				if (sym & 1)
					x = 1 - x;
				if (sym & 2)
					y = 1 - y;
				if (sym & 4) {
					t = x;
					x = y;
					y = t;
				}
				q[2 * i] = x;
				q[2 * i + 1] = y;
			}
			assert_true(fabs(edge_fast(q, n) - v) < TOL);
		}
	}
}

static void degenerate_sets(void **state)
{
	double p[2 * 32], v;
	size_t i;
	(void)state;
	/* every point at one corner: the halfplane through that corner alone
	 * holds all of them and no area */
	for (i = 0; i < 32; i++)
		p[i] = 1.0;
	assert_true(fabs(edge_fast(p, 16) - 1.0) < 1e-15);
	assert_true(fabs(edge_brute(p, 16) - 1.0) < 1e-15);
	/* all on the diagonal, exactly collinear: the diagonal's side holds
	 * half the area and, with the diagonal's points, all of them */
	for (i = 0; i < 16; i++)
		p[2 * i] = p[2 * i + 1] = (double)i / 15.0;
	v = edge_fast(p, 16);
	assert_true(fabs(v - edge_brute(p, 16)) < TOL);
	assert_true(v >= 0.5 - 1e-15);
	/* one point at the centre: a line through it leaves area 1/2 with the
	 * point on either side; the best is a corner cut just missing it */
	p[0] = p[1] = 0.5;
	v = edge_fast(p, 1);
	assert_true(fabs(v - edge_brute(p, 1)) < TOL);
	assert_true(fabs(v - 0.5) < 1e-15);
	/* N = 0 and bad coordinates are errors */
	assert_int_equal(qrt_discrepancy_edge_brute(p, 0, &v), QRT_EINVAL);
	p[1] = NAN;
	assert_int_equal(qrt_discrepancy_edge_brute(p, 1, &v), QRT_ENUMERIC);
	p[1] = 2;
	assert_int_equal(qrt_discrepancy_edge_brute(p, 1, &v), QRT_EINVAL);
	{
		unsigned char s[8];
		p[1] = 0.5;
		assert_int_equal(qrt_discrepancy_edge(p, 1, s, sizeof s, &v), QRT_ENOSPC);
	}
}

/* Subnormal and tie-heavy sets (issue 13: the O(N^3) method gave 1 for
 * (0.3,0.3), (0.3,0), (0.3,5e-324), true 0.82) against exact rational
 * values from tests/vectors/discrepancy_vectors.py. */
static void exact_rational_kat(void **state)
{
	size_t i;
	(void)state;
	for (i = 0; i < sizeof edge_kat / sizeof edge_kat[0]; i++) {
		const struct disc_kat *k = &edge_kat[i];
		double f = edge_fast(k->pts, k->n), b = edge_brute(k->pts, k->n);
		if (fabs(f - k->value) > 1e-15 || fabs(b - k->value) > 1e-15)
			fail_msg("%s: sweep %.17g, brute %.17g, exact %.17g", k->name, f, b,
				 k->value);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(counterexample_to_pair_claim),
		cmocka_unit_test(exact_vs_dense_search),
		cmocka_unit_test(sweep_matches_brute),
		cmocka_unit_test(symmetric_images_agree),
		cmocka_unit_test(degenerate_sets),
		cmocka_unit_test(exact_rational_kat),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
