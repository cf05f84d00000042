/* SPDX-License-Identifier: MIT */
/* Tests for the O(N^2) edge discrepancy (lib/discrepancy/edge_topo.c, the
 * topological sweep): equal to the O(N^3) method and to the angular sweep
 * (both checked against a dense line search in test_edge.c) on uniform,
 * grid, collinear, duplicate, boundary, near-collinear and subnormal sets;
 * the exact rational values of tests/vectors/discrepancy_kat.h; the number
 * of arrangement vertices it sweeps; the square's symmetries (which reorder
 * the sites and so the symbolic perturbation); errors. */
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

static int cmp_xy(const void *a, const void *b)
{
	const double *p = a, *q = b;
	if (p[0] != q[0])
		return p[0] < q[0] ? -1 : 1;
	return (p[1] > q[1]) - (p[1] < q[1]);
}

/* Pairs of distinct sites (points and corners) with different x: the
 * vertices of the dual arrangement, which the sweep must meet once each
 * (a line through k sites is k(k-1)/2 vertices once perturbed). */
static uint64_t expected_vertices(const double *p, size_t n)
{
	double *s = malloc(2 * (n + 4) * sizeof *s);
	static const double corner[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
	size_t i, m = 0, g;
	uint64_t pairs, same_x = 0;
	assert_non_null(s);
	memcpy(s, p, 2 * n * sizeof *s);
	memcpy(s + 2 * n, corner, sizeof corner);
	qsort(s, n + 4, 2 * sizeof *s, cmp_xy);
	for (i = 0; i < n + 4; i++)
		if (m == 0 || s[2 * i] != s[2 * (m - 1)] || s[2 * i + 1] != s[2 * (m - 1) + 1]) {
			s[2 * m] = s[2 * i];
			s[2 * m + 1] = s[2 * i + 1];
			m++;
		}
	pairs = (uint64_t)m * (m - 1) / 2;
	for (i = 0; i < m; i = g) {
		for (g = i; g < m && s[2 * g] == s[2 * i]; g++)
			;
		same_x += (uint64_t)(g - i) * (g - i - 1) / 2;
	}
	free(s);
	return pairs - same_x;
}

static double topo(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(n);
	void *s = malloc(ss);
	double v = -1, w = -2;
	uint64_t nv = 0;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_edge_topo(p, n, s, ss, &v), 0);
	assert_int_equal(qrti_edge_topo(p, n, s, ss, NULL, &w, &nv), 0);
	assert_true(v == w);
	if (nv != expected_vertices(p, n))
		fail_msg("n=%zu: swept %llu vertices, the arrangement has %llu", n,
			 (unsigned long long)nv, (unsigned long long)expected_vertices(p, n));
	free(s);
	return v;
}

static double sweep(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_scratch_size(n);
	void *s = malloc(ss);
	double v = -1;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_edge(p, n, s, ss, &v), 0);
	free(s);
	return v;
}

static double brute(const double *p, size_t n)
{
	double v = -1;
	assert_int_equal(qrt_discrepancy_edge_brute(p, n, &v), 0);
	return v;
}

#define NKINDS 10

/* Point sets that stress the sweep's degenerate cases. */
static void fill(qrt_mwc *g, double *p, size_t n, int kind)
{
	static const double tiny[] = { 0.0, 0x1p-1074, 0x1p-1073, 3 * 0x1p-1074, 0x1p-1022,
				       1e-310, 0.5, 1 - 0x1p-53, 1.0 };
	size_t i;
	for (i = 0; i < n; i++) {
		double *q = p + 2 * i, t;
		switch (kind) {
		case 0: /* uniform */
			q[0] = qrt_mwc_double(g);
			q[1] = qrt_mwc_double(g);
			break;
		case 1: /* 3x3 grid: duplicates, collinear triples, corners */
			q[0] = (double)rnd_below(g, 3) / 2;
			q[1] = (double)rnd_below(g, 3) / 2;
			break;
		case 2: /* 9x9 grid */
			q[0] = (double)rnd_below(g, 9) / 8;
			q[1] = (double)rnd_below(g, 9) / 8;
			break;
		case 3: /* on the boundary and at corners */
			q[0] = rnd_below(g, 3) ? (double)rnd_below(g, 2) : qrt_mwc_double(g);
			q[1] = rnd_below(g, 2) ? (double)rnd_below(g, 2) : qrt_mwc_double(g);
			break;
		case 4: /* on a few lines: both diagonals, y = 1/2, x = 3/8 */
			t = (double)rnd_below(g, 65) / 64;
			switch (rnd_below(g, 4)) {
			case 0:
				q[0] = q[1] = t;
				break;
			case 1:
				q[0] = t;
				q[1] = 1 - t;
				break;
			case 2:
				q[0] = t;
				q[1] = 0.5;
				break;
			default:
				q[0] = 0.375;
				q[1] = t;
				break;
			}
			break;
		case 5: /* near-collinear: y = 0.3 + 0.4 x rounded, so the
			 * orientation filter fails and the exact path decides */
			q[0] = qrt_mwc_double(g);
			q[1] = 0.3 + 0.4 * q[0];
			break;
		case 6: /* subnormal and extreme coordinates */
			q[0] = tiny[rnd_below(g, 9)];
			q[1] = tiny[rnd_below(g, 9)];
			break;
		case 7: /* duplicates of a few random points */
			if (i > 0 && rnd_below(g, 3)) {
				memcpy(q, p + 2 * rnd_below(g, (uint32_t)i), 2 * sizeof *q);
			} else {
				q[0] = qrt_mwc_double(g);
				q[1] = qrt_mwc_double(g);
			}
			break;
		case 8: /* equal x (vertical lines, parallel dual lines) */
			q[0] = (double)rnd_below(g, 4) / 3;
			q[1] = qrt_mwc_double(g);
			break;
		default: /* near a corner and on its bisectors' chords */
			q[0] = (double)rnd_below(g, 33) / 64;
			q[1] = (double)rnd_below(g, 33) / 64;
			break;
		}
	}
}

static void matches_brute(void **state)
{
	static double p[2 * 120];
	qrt_mwc g;
	int kind, rep;
	(void)state;
	qrt_mwc_seed64(&g, 41);
	for (kind = 0; kind < NKINDS; kind++)
		for (rep = 0; rep < 28; rep++) {
			/* exact ties make the O(N^3) method slow on grids */
			int ties = kind != 0 && kind != 5 && kind != 7;
			size_t n = rep < 25 ? 1 + (size_t)rep : (ties ? 32 : 64) + 8 * (size_t)(rep - 25);
			double a, b;
			fill(&g, p, n, kind);
			a = topo(p, n);
			b = brute(p, n);
			if (fabs(a - b) > TOL)
				fail_msg("kind %d n=%zu: topological %.17g brute %.17g", kind, n, a, b);
		}
}

static void matches_sweep(void **state)
{
	/* exact ties are slow in the angular sweep: degenerate kinds stay small */
	static const size_t sizes[] = { 800, 100, 120, 150, 100, 120, 100, 300, 150, 120 };
	static double p[2 * 1000];
	qrt_mwc g;
	int kind;
	(void)state;
	qrt_mwc_seed64(&g, 42);
	for (kind = 0; kind < NKINDS; kind++) {
		size_t n = sizes[kind];
		double a, b;
		fill(&g, p, n, kind);
		a = topo(p, n);
		b = sweep(p, n);
		if (fabs(a - b) > TOL)
			fail_msg("kind %d n=%zu: topological %.17g angular %.17g", kind, n, a, b);
	}
}

static void exact_values(void **state)
{
	size_t i;
	(void)state;
	for (i = 0; i < sizeof edge_kat / sizeof edge_kat[0]; i++) {
		const struct disc_kat *k = &edge_kat[i];
		double v = topo(k->pts, k->n);
		if (fabs(v - k->value) > 1e-15)
			fail_msg("%s: topological %.17g, exact %.17g", k->name, v, k->value);
	}
	{
		/* the two sets of issue 13, and the corner counterexample */
		double a[6] = { 0.3, 0.3, 0.3, 0, 0.3, 5e-324 };
		double b[6] = { 0.1, 0.1, 0.1, 0, 0.1, 4.9e-324 };
		double c[2] = { 0.1, 0.1 };
		assert_true(fabs(topo(a, 3) - 0.82) < 1e-15);
		assert_true(fabs(topo(b, 3) - 0.98) < 1e-15);
		assert_true(fabs(topo(c, 1) - 0.98) < 1e-15);
	}
}

/* The eight symmetries of the square map lines to lines; on dyadic points
 * (exact under x -> 1 - x) every image has the same value, though the
 * sites come in another order and so another perturbation. */
static void symmetric_images(void **state)
{
	double p[2 * 80], q[2 * 80];
	qrt_mwc g;
	int rep, sym;
	(void)state;
	qrt_mwc_seed64(&g, 43);
	for (rep = 0; rep < 12; rep++) {
		size_t n = 1 + (size_t)rep * 7, i;
		double v;
		fill(&g, p, n, rep % 2 ? 2 : 4);
		v = topo(p, n);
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
			if (fabs(topo(q, n) - v) > TOL)
				fail_msg("rep %d symmetry %d: %.17g vs %.17g", rep, sym, topo(q, n), v);
		}
	}
}

/* The sink sees every line at or above its threshold; the largest value
 * it is given is the discrepancy. */
struct collect {
	struct qrti_edge_sink sink;
	double top;
	size_t count;
};

static void on_line(struct qrti_edge_sink *s, uint32_t a, uint32_t b, int corner, double area,
		    uint32_t below, uint32_t on, double v)
{
	struct collect *c = (struct collect *)s;
	(void)a;
	(void)b;
	(void)corner;
	assert_true(fabs(v - qrti_edge_value(area, below, on, 50)) < 1e-15);
	c->count++;
	if (v > c->top)
		c->top = v;
}

static void sink_sees_lines(void **state)
{
	double p[100], v;
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(50);
	void *s = malloc(ss);
	struct collect c;
	qrt_mwc g;
	(void)state;
	qrt_mwc_seed64(&g, 44);
	fill(&g, p, 50, 0);
	c.sink.threshold = 0;
	c.sink.line = on_line;
	c.top = -1;
	c.count = 0;
	assert_int_equal(qrti_edge_topo(p, 50, s, ss, &c.sink, &v, NULL), 0);
	assert_true(fabs(c.top - v) < 1e-15);
	/* every pair line and at least one bisector per point */
	assert_true(c.count >= expected_vertices(p, 50) + 50);
	c.sink.threshold = v;
	c.count = 0;
	assert_int_equal(qrti_edge_topo(p, 50, s, ss, &c.sink, &v, NULL), 0);
	assert_true(c.count >= 1 && c.count <= 4);
	free(s);
}

static void errors(void **state)
{
	double p[4] = { 0.5, 0.5, 0.25, 0.25 }, v = 7;
	unsigned char small[64];
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(2);
	void *s = malloc(ss);
	(void)state;
	assert_int_equal(qrt_discrepancy_edge_topo(p, 0, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge_topo(NULL, 2, s, ss, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge_topo(p, 2, s, ss, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge_topo(p, 2, small, sizeof small, &v), QRT_ENOSPC);
	assert_int_equal(qrt_discrepancy_edge_topo(p, 2, NULL, ss, &v), QRT_ENOSPC);
	p[3] = NAN;
	assert_int_equal(qrt_discrepancy_edge_topo(p, 2, s, ss, &v), QRT_ENUMERIC);
	p[3] = -0.5;
	assert_int_equal(qrt_discrepancy_edge_topo(p, 2, s, ss, &v), QRT_EINVAL);
	assert_true(v == 7);
	assert_int_equal(qrt_discrepancy_edge_topo_scratch_size(QRT_DISCREPANCY_MAX_N + 1),
			 SIZE_MAX);
	free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(matches_brute),   cmocka_unit_test(matches_sweep),
		cmocka_unit_test(exact_values),    cmocka_unit_test(symmetric_images),
		cmocka_unit_test(sink_sees_lines), cmocka_unit_test(errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
