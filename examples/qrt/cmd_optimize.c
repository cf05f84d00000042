/* SPDX-License-Identifier: MIT */
/* qrt optimize: a discrepancy-optimized N-point pattern (Nelder-Mead). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "qrt/optimize.h"
#include "cli.h"
#include "points_in.h"

static const char usage[] =
	"usage: qrt optimize -n N [--metric edge|star] [--seconds T] [--evals E]\n"
	"                    [--seed S] [--start FILE] [--out FILE]\n"
	"Minimizes the edge (default) or star discrepancy of an N-point pattern\n"
	"with the downhill simplex method and restarts, for T seconds (default\n"
	"10) or E evaluations, and writes the best pattern, one point per line.\n"
	"A progress line goes to stderr when it is a terminal.\n";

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
	double seconds = -1;
	double *pts;
	void *scratch;
	size_t ss;
	int i, rc, tty;
	memset(&p, 0, sizeof p);
	p.metric = QRT_OPT_EDGE;
	for (i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(argv[i], "-n")) {
			if (!(v = cli_optarg(argc, argv, &i, "-n")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &n) || n == 0 || n > QRT_OPT_MAX_N)
				return cli_usage_error("-n wants 1 .. %d, got '%s'", QRT_OPT_MAX_N, v);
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
		if (fprintf(f, "# qrt optimize -n %zu --metric %s --seed %llu: %s discrepancy %.17g"
			       " after %llu evaluations, %u restarts, %.1f s\n",
			    p.n, p.metric == QRT_OPT_EDGE ? "edge" : "star",
			    (unsigned long long)seed, p.metric == QRT_OPT_EDGE ? "edge" : "star",
			    st.best, (unsigned long long)st.evals, st.restarts, st.seconds) < 0 ||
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
