/* SPDX-License-Identifier: MIT */
/* qrt optimize: a discrepancy-optimized N-point pattern (Nelder-Mead, or
 * moves of one point at a time). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "qrt/optimize.h"
#include "qrt/patterns.h"
#include "cli.h"
#include "points_in.h"

static const char usage[] =
	"usage: qrt optimize -n N [--method simplex|local] [--metric edge|star]\n"
	"                    [--seconds T] [--evals E] [--step H] [--seed S]\n"
	"                    [--start FILE] [--out FILE]\n"
	"Minimizes the edge (default) or star discrepancy of an N-point pattern\n"
	"with the downhill simplex method and restarts, or (--method local, edge\n"
	"only, for large N) by moves of one point at a time of about H/sqrt(N)\n"
	"(default 0.5) from a correlated multi-jittered start, for T seconds\n"
	"(default 10) or E evaluations (moves), and writes the best pattern, one\n"
	"point per line. A progress line goes to stderr when it is a terminal.\n";

static double mono_seconds(void *ctx)
{
	struct timespec ts;
	(void)ctx;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

struct prog {
	double last;
};

static void progress_local(void *ctx, const struct qrt_opt_local_status *st)
{
	struct prog *pr = ctx;
	if (st->seconds - pr->last < 0.2)
		return;
	pr->last = st->seconds;
	fprintf(stderr, "\r%8.1f s  %10llu moves  %8llu kept  %6llu sweeps  best %.9f ",
		st->seconds, (unsigned long long)st->moves, (unsigned long long)st->accepted,
		(unsigned long long)st->sweeps, st->best);
	fflush(stderr);
}

/* The local optimizer from a CMJ start (or the given one): 0 or a QRT_E
 * code; the comment's figures in *best, *evals. */
static int run_local(size_t n, const double *start, double seconds, uint64_t evals,
		     double step, uint64_t seed, int tty, double *pts, double *best,
		     uint64_t *moves, uint64_t *kept, double *secs)
{
	struct qrt_opt_local_params p;
	struct qrt_opt_local_status st;
	struct prog pr = { -1 };
	size_t ss = qrt_optimize_local_scratch_size(n, 0);
	void *scratch = ss == SIZE_MAX ? NULL : malloc(ss);
	double *cmj = NULL;
	int rc;
	if (!scratch)
		return ss == SIZE_MAX ? QRT_EINVAL : QRT_ENOSPC;
	if (!start) {
		uint32_t nx = 1, i;
		for (i = 1; (size_t)i * i <= n; i++)
			if (n % i == 0)
				nx = i;
		cmj = malloc(2 * n * sizeof *cmj);
		if (!cmj || (rc = qrt_pattern_cmj(cmj, nx, (uint32_t)(n / nx), seed))) {
			free(cmj);
			free(scratch);
			return cmj ? rc : QRT_ENOSPC;
		}
		start = cmj;
	}
	memset(&p, 0, sizeof p);
	p.n = n;
	p.start = start;
	p.max_moves = evals;
	p.max_seconds = seconds > 0 ? seconds : 0;
	p.clock = mono_seconds;
	p.seed = seed;
	p.step = step;
	if (tty) {
		p.progress = progress_local;
		p.progress_ctx = &pr;
	}
	rc = qrt_optimize_local(&p, pts, scratch, ss, &st);
	free(scratch);
	free(cmj);
	*best = st.best;
	*moves = st.moves;
	*kept = st.accepted;
	*secs = st.seconds;
	return rc;
}

static void progress(void *ctx, const struct qrt_opt_status *st)
{
	struct prog *pr = ctx;
	if (st->seconds - pr->last < 0.2 && st->evals > 1)
		return;
	pr->last = st->seconds;
	fprintf(stderr, "\r%8.1f s  %10llu evals  %5u restarts  best %.9f ", st->seconds,
		(unsigned long long)st->evals, st->restarts, st->best);
	fflush(stderr);
}

int cmd_optimize(int argc, char **argv)
{
	struct qrt_opt_params p;
	struct qrt_opt_status st;
	struct prog pr = { -1 };
	struct points start = { NULL, 0, 0 };
	const char *out = NULL, *v, *start_file = NULL;
	uint64_t n = 0, evals = 0, seed = 1;
	double seconds = -1, step = 0.5;
	double *pts;
	void *scratch;
	size_t ss;
	int i, rc, tty, local = 0;
	memset(&p, 0, sizeof p);
	p.metric = QRT_OPT_EDGE;
	for (i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(argv[i], "-n")) {
			if (!(v = cli_optarg(argc, argv, &i, "-n")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &n) || n == 0 || n > QRT_OPT_LOCAL_MAX_N)
				return cli_usage_error("-n wants 1 .. %d, got '%s'", QRT_OPT_LOCAL_MAX_N,
						       v);
		} else if (cli_is_opt(argv[i], "--method")) {
			if (!(v = cli_optarg(argc, argv, &i, "--method")))
				return CLI_USAGE;
			if (!strcmp(v, "local"))
				local = 1;
			else if (strcmp(v, "simplex"))
				return cli_usage_error("--method wants simplex or local, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--step")) {
			if (!(v = cli_optarg(argc, argv, &i, "--step")))
				return CLI_USAGE;
			if (cli_parse_double(v, &step) || !(step > 0 && step <= 4))
				return cli_usage_error("--step wants a number in (0, 4], got '%s'", v);
		} else if (cli_is_opt(argv[i], "--metric")) {
			if (!(v = cli_optarg(argc, argv, &i, "--metric")))
				return CLI_USAGE;
			if (!strcmp(v, "edge"))
				p.metric = QRT_OPT_EDGE;
			else if (!strcmp(v, "star"))
				p.metric = QRT_OPT_STAR;
			else
				return cli_usage_error("--metric wants edge or star, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--seconds")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seconds")))
				return CLI_USAGE;
			if (cli_parse_double(v, &seconds) || !(seconds > 0))
				return cli_usage_error("--seconds wants a positive number, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--evals")) {
			if (!(v = cli_optarg(argc, argv, &i, "--evals")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &evals) || evals == 0)
				return cli_usage_error("--evals wants a positive count, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--seed")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed")))
				return CLI_USAGE;
			if (cli_parse_seed64(v, &seed))
				return cli_usage_error("--seed wants a 64-bit number, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--out")) {
			if (!(out = cli_optarg(argc, argv, &i, "--out")))
				return CLI_USAGE;
		} else if (cli_is_opt(argv[i], "--start")) {
			if (!(start_file = cli_optarg(argc, argv, &i, "--start")))
				return CLI_USAGE;
		} else {
			return cli_usage_error("optimize: unknown argument '%s'", argv[i]);
		}
	}
	if (n == 0)
		return cli_usage_error("optimize: -n N is required");
	if (local && p.metric != QRT_OPT_EDGE)
		return cli_usage_error("optimize: --method local minimizes the edge discrepancy only");
	if (local && (n < 2 || n > QRT_OPT_LOCAL_MAX_N))
		return cli_usage_error("optimize: --method local wants 2 .. %d points",
				       QRT_OPT_LOCAL_MAX_N);
	if (!local && n > QRT_OPT_MAX_N)
		return cli_usage_error("-n wants 1 .. %d for the simplex method", QRT_OPT_MAX_N);
	if (seconds < 0 && evals == 0)
		seconds = 10;
	if (start_file) {
		if (points_read(start_file, &start))
			return CLI_USAGE;
		if (start.d != 2 || start.n != n) {
			points_free(&start);
			return cli_usage_error("--start: want %llu points of 2 coordinates",
					       (unsigned long long)n);
		}
		p.start = start.v;
	}
	p.n = (size_t)n;
	p.max_evals = evals;
	p.max_seconds = seconds > 0 ? seconds : 0;
	p.clock = mono_seconds;
	p.seed = seed;
	tty = isatty(2);
	if (tty) {
		p.progress = progress;
		p.progress_ctx = &pr;
	}
	if (local) {
		uint64_t kept = 0;
		pts = malloc(2 * p.n * sizeof *pts);
		if (!pts) {
			points_free(&start);
			fprintf(stderr, "qrt: out of memory\n");
			return CLI_FAIL;
		}
		rc = run_local(p.n, p.start, seconds, evals, step, seed, tty, pts, &st.best, &st.evals,
			       &kept, &st.seconds);
		st.restarts = (unsigned)(kept > 0xffffffffu ? 0xffffffffu : kept);
	} else {
		ss = qrt_optimize_scratch_size(p.n, p.metric);
		scratch = malloc(ss);
		pts = malloc(2 * p.n * sizeof *pts);
		if (!scratch || !pts) {
			free(scratch);
			free(pts);
			points_free(&start);
			fprintf(stderr, "qrt: out of memory\n");
			return CLI_FAIL;
		}
		rc = qrt_optimize(&p, pts, scratch, ss, &st);
		free(scratch);
	}
	points_free(&start);
	if (tty)
		fputc('\n', stderr);
	if (rc) {
		free(pts);
		fprintf(stderr, "qrt: optimize: %s\n", qrt_strerror(rc));
		return CLI_FAIL;
	}
	{
		FILE *f = out ? fopen(out, "w") : stdout;
		int werr = 0;
		if (!f) {
			fprintf(stderr, "qrt: optimize: %s: %s\n", out, strerror(errno));
			free(pts);
			return CLI_FAIL;
		}
		if (fprintf(f, "# qrt optimize -n %zu --method %s --metric %s --seed %llu: %s "
			       "discrepancy %.17g after %llu %s, %u %s, %.1f s\n",
			    p.n, local ? "local" : "simplex", p.metric == QRT_OPT_EDGE ? "edge" : "star",
			    (unsigned long long)seed, p.metric == QRT_OPT_EDGE ? "edge" : "star",
			    st.best, (unsigned long long)st.evals, local ? "moves" : "evaluations",
			    st.restarts, local ? "kept" : "restarts", st.seconds) < 0 ||
		    points_write(f, pts, p.n, 2))
			werr = errno;
		if (out)
			rc = tool_fclose(f, out, werr);
		else
			rc = werr ? tool_stdout_failed() : 0;
	}
	free(pts);
	return rc ? CLI_FAIL : CLI_OK;
}
