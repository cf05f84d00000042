/* SPDX-License-Identifier: MIT */
/* Tests for the local-move optimizer (lib/discrepancy/optimize_local.c):
 * its tracked maximum equals the exact topological sweep of the current
 * pattern after every kept move, both with every line tracked and with so
 * few that it must re-measure; the result beats the start and is what it
 * claims; determinism; the start jitter; errors. */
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

static double edge(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(n);
	void *s = malloc(ss);
	double v = -1;
	assert_non_null(s);
	assert_int_equal(qrt_discrepancy_edge_topo(p, n, s, ss, &v), 0);
	free(s);
	return v;
}

struct watch {
	size_t n;
	unsigned calls;
	double worst; /* largest |tracked - exact| */
	uint64_t last_accepted;
	double best;
};

static void check_tracking(void *ctx, const struct qrt_opt_local_status *st)
{
	struct watch *w = ctx;
	double exact = edge(st->pts, w->n), d = fabs(exact - st->current);
	size_t i;
	if (d > w->worst)
		w->worst = d;
	for (i = 0; i < 2 * w->n; i++)
		assert_true(st->pts[i] >= 0x1p-30 && st->pts[i] <= 1 - 0x1p-30);
	assert_true(st->accepted == w->last_accepted + 1);
	w->last_accepted = st->accepted;
	/* the best so far is an exact measurement and never rises */
	assert_true(st->best <= w->best);
	w->best = st->best;
	w->calls++;
}

static void run(size_t n, size_t max_lines, uint64_t moves, uint64_t seed, double *out,
		struct qrt_opt_local_status *st, struct watch *w, const double *start)
{
	struct qrt_opt_local_params p;
	size_t ss = qrt_optimize_local_scratch_size(n, max_lines);
	void *s = malloc(ss);
	assert_non_null(s);
	memset(&p, 0, sizeof p);
	p.n = n;
	p.start = start;
	p.max_moves = moves;
	p.seed = seed;
	p.step = 0.5;
	p.max_lines = max_lines;
	if (w) {
		p.progress = check_tracking;
		p.progress_ctx = w;
	}
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, st), 0);
	free(s);
}

static void random_start(double *p, size_t n, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < 2 * n; i++)
		p[i] = qrt_mwc_double(&g);
}

/* Every line tracked (small n): no sweep after the first. */
static void tracks_every_line(void **state)
{
	double start[2 * 30], out[2 * 30];
	struct qrt_opt_local_status st;
	struct watch w = { 30, 0, 0, 0, HUGE_VAL };
	(void)state;
	random_start(start, 30, 5);
	run(30, 0, 3000, 7, out, &st, &w, start);
	print_message("n=30: %u kept moves checked, worst tracking error %.3g, %.4f -> %.4f\n",
		      w.calls, w.worst, edge(start, 30), st.best);
	assert_true(w.calls > 20);
	assert_true(w.worst < 1e-12);
	assert_true(st.best == edge(out, 30));
	assert_true(st.best < 0.8 * edge(start, 30));
	assert_true(st.sweeps <= 2);
}

/* Few lines tracked: the floor rises with each kept move and the exact
 * sweep refills the set; the maximum stays exact throughout. */
static void tracks_the_top_lines(void **state)
{
	double start[2 * 40], out[2 * 40];
	struct qrt_opt_local_status st;
	struct watch w = { 40, 0, 0, 0, HUGE_VAL };
	(void)state;
	random_start(start, 40, 6);
	run(40, 400, 3000, 8, out, &st, &w, start);
	print_message("n=40, 400 lines: %u kept, %llu sweeps, worst tracking error %.3g\n",
		      w.calls, (unsigned long long)st.sweeps, w.worst);
	assert_true(w.calls > 20);
	assert_true(st.sweeps > 10 && st.sweeps < w.calls); /* both paths */
	assert_true(w.worst < 1e-12);
	assert_true(st.best == edge(out, 40));
}

/* A move budget makes it deterministic; the start is jittered into the
 * open square (points at 0 and 1, duplicates and collinear triples). */
static void deterministic_and_jittered(void **state)
{
	double start[2 * 24], a[2 * 24], b[2 * 24];
	struct qrt_opt_local_status sa, sb;
	size_t i;
	(void)state;
	for (i = 0; i < 24; i++) { /* a 4 x 6 grid with its corners at 0 and 1 */
		start[2 * i] = (double)(i % 4) / 3;
		start[2 * i + 1] = (double)(i / 4) / 5;
	}
	run(24, 0, 1500, 3, a, &sa, NULL, start);
	run(24, 0, 1500, 3, b, &sb, NULL, start);
	assert_memory_equal(a, b, sizeof a);
	assert_true(sa.best == sb.best && sa.accepted == sb.accepted);
	for (i = 0; i < 48; i++)
		assert_true(a[i] >= 0x1p-30 && a[i] <= 1 - 0x1p-30);
	assert_true(sa.best < edge(start, 24));
	run(24, 0, 1500, 4, b, &sb, NULL, start);
	assert_true(memcmp(a, b, sizeof a) != 0); /* another seed, another walk */
}

static double fake_clock(void *ctx)
{
	double *t = ctx;
	*t += 0.001;
	return *t;
}

static void budgets_and_errors(void **state)
{
	double start[2 * 8], out[2 * 8], t = 0;
	struct qrt_opt_local_params p;
	struct qrt_opt_local_status st;
	size_t ss = qrt_optimize_local_scratch_size(8, 0);
	void *s = malloc(ss);
	(void)state;
	random_start(start, 8, 9);
	memset(&p, 0, sizeof p);
	p.n = 8;
	p.start = start;
	p.step = 0.5;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL); /* no budget */
	p.max_seconds = 1;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL); /* no clock */
	p.clock = fake_clock;
	p.clock_ctx = &t;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), 0);
	assert_true(st.seconds >= 1 && st.moves > 0);
	p.step = 0;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	p.step = 4.5;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	p.step = 0.5;
	p.max_lines = 3;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	p.max_lines = 0;
	p.n = 1;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	p.n = 8;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss - 1, &st), QRT_ENOSPC);
	assert_int_equal(qrt_optimize_local(&p, out, NULL, ss, &st), QRT_ENOSPC);
	start[3] = NAN;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	start[3] = 1.5;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	p.start = NULL;
	assert_int_equal(qrt_optimize_local(&p, out, s, ss, &st), QRT_EINVAL);
	assert_int_equal(qrt_optimize_local(NULL, out, s, ss, &st), QRT_EINVAL);
	assert_int_equal(qrt_optimize_local_scratch_size(1, 0), SIZE_MAX);
	assert_int_equal(qrt_optimize_local_scratch_size(QRT_OPT_LOCAL_MAX_N + 1, 0), SIZE_MAX);
	free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(tracks_every_line),
		cmocka_unit_test(tracks_the_top_lines),
		cmocka_unit_test(deterministic_and_jittered),
		cmocka_unit_test(budgets_and_errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
