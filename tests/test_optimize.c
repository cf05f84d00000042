/* SPDX-License-Identifier: MIT */
/* Tests for the Nelder-Mead pattern optimizer (lib/discrepancy/optimize.c). */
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
#include "qrt/optimize.h"

/* The edge discrepancy as the optimizer measures it (the topological
 * sweep), checked against the angular sweep: the two agree to rounding (on
 * x87 builds they can differ in the last bits, so "reports truthfully" is
 * exact equality with the optimizer's own measure). */
static double edge_of(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(n);
	size_t sa = qrt_discrepancy_edge_scratch_size(n);
	void *s = malloc(ss > sa ? ss : sa);
	double v = -1, va = -1;
	assert_int_equal(qrt_discrepancy_edge_topo(p, n, s, ss, &v), 0);
	assert_int_equal(qrt_discrepancy_edge(p, n, s, sa, &va), 0);
	assert_true(fabs(v - va) <= 1e-12);
	free(s);
	return v;
}

static int run(struct qrt_opt_params *p, double *pts, struct qrt_opt_status *st)
{
	size_t ss = qrt_optimize_scratch_size(p->n, p->metric);
	void *s = malloc(ss);
	int rc;
	assert_non_null(s);
	rc = qrt_optimize(p, pts, s, ss, st);
	free(s);
	return rc;
}

/* The result is reproducible, better than the start, and its reported
 * value is the discrepancy of the returned pattern. */
static void improves_and_reports_truthfully(void **state)
{
	struct qrt_opt_params p;
	struct qrt_opt_status st, st2;
	double start[16], pts[16], pts2[16];
	qrt_mwc g;
	size_t i;
	(void)state;
	qrt_mwc_seed64(&g, 5);
	for (i = 0; i < 16; i++)
		start[i] = qrt_mwc_double(&g);
	memset(&p, 0, sizeof p);
	p.n = 8;
	p.metric = QRT_OPT_EDGE;
	p.max_evals = 3000;
	p.seed = 42;
	p.start = start;
	assert_int_equal(run(&p, pts, &st), 0);
	assert_true(st.evals == 3000);
	assert_true(st.best < edge_of(start, 8));
	assert_true(st.best == edge_of(pts, 8));
	for (i = 0; i < 16; i++)
		assert_true(pts[i] >= 0 && pts[i] <= 1);
	assert_int_equal(run(&p, pts2, &st2), 0);
	assert_memory_equal(pts, pts2, sizeof pts);
	/* star metric too */
	p.metric = QRT_OPT_STAR;
	assert_int_equal(run(&p, pts, &st), 0);
	{
		size_t ss = qrt_discrepancy_star2d_scratch_size(8);
		void *s = malloc(ss);
		double v0, v1;
		assert_int_equal(qrt_discrepancy_star2d(start, 8, s, ss, &v0), 0);
		assert_int_equal(qrt_discrepancy_star2d(pts, 8, s, ss, &v1), 0);
		free(s);
		assert_true(v1 == st.best && v1 < v0);
	}
}

/* A fake clock: each reading advances by 1 ms, so a 0.5 s budget stops
 * after about 500 readings. The core reads no clock of its own. */
static double fake_clock(void *ctx)
{
	double *t = ctx;
	*t += 0.001;
	return *t;
}

struct seen {
	uint64_t calls, last_evals;
	double last_best;
	int monotone;
};

static void watch(void *ctx, const struct qrt_opt_status *st)
{
	struct seen *s = ctx;
	if (s->calls && (st->best > s->last_best || st->evals < s->last_evals))
		s->monotone = 0;
	s->calls++;
	s->last_best = st->best;
	s->last_evals = st->evals;
}

static void time_budget_uses_the_callback(void **state)
{
	struct qrt_opt_params p;
	struct qrt_opt_status st;
	struct seen seen = { 0, 0, 0, 1 };
	double pts[8], t = 0;
	(void)state;
	memset(&p, 0, sizeof p);
	p.n = 4;
	p.max_seconds = 0.5;
	p.clock = fake_clock;
	p.clock_ctx = &t;
	p.progress = watch;
	p.progress_ctx = &seen;
	assert_int_equal(run(&p, pts, &st), 0);
	assert_true(st.seconds >= 0.5 && st.seconds < 0.6);
	assert_true(st.evals > 100 && st.evals < 1000);
	assert_true(seen.calls > 0 && seen.monotone);
	assert_true(seen.last_best == st.best);
}

static void bad_parameters(void **state)
{
	struct qrt_opt_params p;
	double pts[8], bad[8] = { 0.1, 0.2, 0.3, 0.4, 0.5, 1.5, 0.1, 0.1 };
	unsigned char small[16];
	(void)state;
	memset(&p, 0, sizeof p);
	p.n = 4;
	assert_int_equal(run(&p, pts, NULL), QRT_EINVAL); /* no budget */
	p.max_seconds = 1;
	assert_int_equal(run(&p, pts, NULL), QRT_EINVAL); /* no clock */
	p.max_seconds = 0;
	p.max_evals = 10;
	p.start = bad;
	assert_int_equal(run(&p, pts, NULL), QRT_EINVAL);
	p.start = NULL;
	assert_int_equal(qrt_optimize(&p, pts, small, sizeof small, NULL), QRT_ENOSPC);
	p.n = 0;
	assert_true(qrt_optimize_scratch_size(0, QRT_OPT_EDGE) == SIZE_MAX);
	assert_int_equal(qrt_optimize(&p, pts, small, sizeof small, NULL), QRT_EINVAL);
	assert_true(qrt_optimize_scratch_size(4, (enum qrt_opt_metric)9) == SIZE_MAX);
	p.n = 1;
	assert_int_equal(run(&p, pts, NULL), 0); /* N = 1 works */
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(improves_and_reports_truthfully),
		cmocka_unit_test(time_budget_uses_the_callback),
		cmocka_unit_test(bad_parameters),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
