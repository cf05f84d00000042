/* SPDX-License-Identifier: MIT */
/* qrt discrepancy: the discrepancy of a point set read from a file. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "cli.h"
#include "points_in.h"

static const char usage[] =
	"usage: qrt discrepancy MEASURE [--algorithm ALG] [--squared] [--force] [FILE]\n"
	"MEASURE: star, edge, l2star, centered, wraparound, mixture.\n"
	"ALG for edge: fast (= topo, the O(n^2) topological sweep), sweep (the\n"
	"O(n^2 log n) angular sweep) or brute (O(n^3)). For star: fast (exact, d <= 3;\n"
	"the default there), brute (any d; the default for d > 3) or ta, a lower bound\n"
	"by threshold accepting in any d (--iterations N, default 20000, --trials N,\n"
	"default 3, --seed N, default 1).\n"
	"Reads one point per line (whitespace-separated coordinates in [0,1];\n"
	"blank lines and lines starting with # are skipped) from FILE or stdin\n"
	"and prints the discrepancy with %.17g. --squared prints the square of an\n"
	"L2 discrepancy (what SciPy returns for CD, WD and MD).\n"
	"The brute-force algorithms (star in d > 3, or --algorithm brute) refuse a\n"
	"point set whose estimated cost is above 1e10 steps (see qrt(1)); --force\n"
	"runs them anyway.\n";

/* The brute-force guard. A step is one point-coordinate comparison of the
 * star brute force ((n+1)^d corners x n points x d coordinates, an upper
 * bound: the comparison loop stops at the first coordinate outside) or one
 * (pair, point) test of the edge brute force (n^3). Measured with gcc -O2 on
 * the 2-core x86-64 CI machine: star about 2.4 ns a step (200 points in 3-D,
 * 4.9e9 steps, 11.9 s), edge about 6.5 ns (400 points, 6.4e7 steps, 0.42 s);
 * so the limit is roughly half a minute of star and a minute of edge work. */
#define BRUTE_MAX_STEPS 1e10

static double brute_steps(int edge, size_t n, unsigned d)
{
	double dn = (double)n;
	return edge ? dn * dn * dn : pow(dn + 1.0, (double)d) * dn * (double)d;
}

/* 0 to go ahead, else CLI_USAGE after saying why and what would force it. */
static int brute_guard(int edge, size_t n, unsigned d, int force)
{
	double steps = brute_steps(edge, n, d);
	if (force || steps <= BRUTE_MAX_STEPS)
		return 0;
	return cli_usage_error("%s: the brute force on %llu points in %u-D takes about %.2g steps "
			       "(%s), above the limit of %.0g; --force runs it anyway",
			       edge ? "edge" : "star", (unsigned long long)n, d, steps,
			       edge ? "n^3" : "(n+1)^d n d", BRUTE_MAX_STEPS);
}

enum measure { M_STAR, M_EDGE, M_L2STAR, M_CENTERED, M_WRAP, M_MIXTURE };

static const struct {
	const char *name;
	enum measure m;
} measures[] = {
	{ "star", M_STAR },         { "edge", M_EDGE },          { "l2star", M_L2STAR },
	{ "centered", M_CENTERED }, { "wraparound", M_WRAP }, { "mixture", M_MIXTURE },
};

int cmd_discrepancy(int argc, char **argv)
{
	const char *file = NULL, *alg = NULL, *mname = NULL;
	int squared = 0, force = 0, i, rc = 0, brute;
	struct qrt_star_ta_params ta = { 20000, 3, 1 };
	static const char *const algs[] = { "fast", "topo", "sweep", "brute", "ta" };
	size_t a;
	size_t k;
	enum measure m = M_STAR;
	struct points pts;
	double v = 0;
	for (i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(argv[i], "--algorithm")) {
			if (!(alg = cli_optarg(argc, argv, &i, "--algorithm")))
				return CLI_USAGE;
			for (a = 0; a < sizeof algs / sizeof algs[0] && strcmp(alg, algs[a]); a++)
				;
			if (a == sizeof algs / sizeof algs[0])
				return cli_usage_error("--algorithm wants fast, topo, sweep, brute or "
						       "ta, got '%s'", alg);
		} else if (cli_is_opt(argv[i], "--iterations")) {
			const char *v = cli_optarg(argc, argv, &i, "--iterations");
			if (!v)
				return CLI_USAGE;
			if (cli_parse_u64(v, &ta.iterations) || ta.iterations == 0)
				return cli_usage_error("--iterations wants a count >= 1, got '%s'", v);
		} else if (cli_is_opt(argv[i], "--trials")) {
			const char *v = cli_optarg(argc, argv, &i, "--trials");
			uint32_t u;
			if (!v)
				return CLI_USAGE;
			if (cli_parse_u32(v, &u) || u == 0)
				return cli_usage_error("--trials wants a count >= 1, got '%s'", v);
			ta.trials = u;
		} else if (cli_is_opt(argv[i], "--seed")) {
			const char *v = cli_optarg(argc, argv, &i, "--seed");
			if (!v)
				return CLI_USAGE;
			if (cli_parse_seed64(v, &ta.seed))
				return cli_usage_error("--seed wants a number, got '%s'", v);
		} else if (!strcmp(argv[i], "--squared")) {
			squared = 1;
		} else if (!strcmp(argv[i], "--force")) {
			force = 1;
		} else if (argv[i][0] == '-' && argv[i][1] != '\0') {
			return cli_usage_error("discrepancy: unknown option '%s'", argv[i]);
		} else if (!mname) {
			mname = argv[i];
		} else if (!file) {
			file = argv[i];
		} else {
			return cli_usage_error("discrepancy: one FILE at most");
		}
	}
	if (!mname) {
		fputs(usage, stderr);
		return CLI_USAGE;
	}
	for (k = 0; k < sizeof measures / sizeof measures[0]; k++)
		if (!strcmp(mname, measures[k].name))
			break;
	if (k == sizeof measures / sizeof measures[0])
		return cli_usage_error("unknown measure '%s' (star, edge, l2star, centered, "
				       "wraparound, mixture)", mname);
	m = measures[k].m;
	if (squared && (m == M_STAR || m == M_EDGE))
		return cli_usage_error("--squared applies to the L2 measures only");
	if (points_read(file, &pts))
		return CLI_USAGE; /* points_read named the line */
	brute = alg && !strcmp(alg, "brute");
	switch (m) {
	case M_STAR:
		if (alg && (!strcmp(alg, "topo") || !strcmp(alg, "sweep"))) {
			points_free(&pts);
			return cli_usage_error("star: --algorithm %s is an edge algorithm", alg);
		}
		if (alg && !strcmp(alg, "ta")) {
			size_t ss = qrt_discrepancy_star_ta_scratch_size(pts.n, pts.d);
			void *s = ss == SIZE_MAX ? NULL : malloc(ss);
			if (!s) {
				points_free(&pts);
				if (ss == SIZE_MAX)
					return cli_usage_error("star: ta takes d <= %d, not %u",
							       QRT_DISCREPANCY_TA_MAX_DIM, pts.d);
				fprintf(stderr, "qrt: out of memory\n");
				return CLI_FAIL;
			}
			rc = qrt_discrepancy_star_ta(pts.v, pts.n, pts.d, &ta, s, ss, &v);
			free(s);
			break;
		}
		if (pts.d > 3 && alg && !brute) {
			points_free(&pts);
			return cli_usage_error("star: no exact fast algorithm for d = %u > 3; "
					       "use --algorithm brute, or ta for a lower bound", pts.d);
		}
		if (brute || pts.d > 3) {
			if ((rc = brute_guard(0, pts.n, pts.d, force)) != 0) {
				points_free(&pts);
				return rc;
			}
			rc = qrt_discrepancy_star_brute(pts.v, pts.n, pts.d, &v);
		} else {
			size_t ss = pts.d == 1 ? qrt_discrepancy_star1d_scratch_size(pts.n)
				    : pts.d == 2 ? qrt_discrepancy_star2d_scratch_size(pts.n)
						 : qrt_discrepancy_star3d_scratch_size(pts.n);
			void *s = malloc(ss);
			if (!s) {
				points_free(&pts);
				fprintf(stderr, "qrt: out of memory\n");
				return CLI_FAIL;
			}
			rc = pts.d == 1 ? qrt_discrepancy_star1d(pts.v, pts.n, s, ss, &v)
			     : pts.d == 2 ? qrt_discrepancy_star2d(pts.v, pts.n, s, ss, &v)
					  : qrt_discrepancy_star3d(pts.v, pts.n, s, ss, &v);
			free(s);
		}
		break;
	case M_EDGE:
		if (pts.d != 2) {
			points_free(&pts);
			return cli_usage_error("edge: points must have 2 coordinates, not %u", pts.d);
		}
		if (alg && !strcmp(alg, "ta")) {
			points_free(&pts);
			return cli_usage_error("edge: --algorithm ta is a star algorithm");
		}
		if (brute) {
			if ((rc = brute_guard(1, pts.n, 2, force)) != 0) {
				points_free(&pts);
				return rc;
			}
			rc = qrt_discrepancy_edge_brute(pts.v, pts.n, &v);
		} else {
			int angular = alg && !strcmp(alg, "sweep");
			size_t ss = angular ? qrt_discrepancy_edge_scratch_size(pts.n)
					    : qrt_discrepancy_edge_topo_scratch_size(pts.n);
			void *s = malloc(ss);
			if (!s) {
				points_free(&pts);
				fprintf(stderr, "qrt: out of memory\n");
				return CLI_FAIL;
			}
			rc = angular ? qrt_discrepancy_edge(pts.v, pts.n, s, ss, &v)
				     : qrt_discrepancy_edge_topo(pts.v, pts.n, s, ss, &v);
			free(s);
		}
		break;
	default: {
		static const enum qrt_l2_kind kinds[] = { QRT_L2_STAR, QRT_L2_CENTERED,
							  QRT_L2_WRAPAROUND, QRT_L2_MIXTURE };
		/* only the one printed: the other may be out of range (QRT_ERANGE) */
		rc = qrt_discrepancy_l2(kinds[m - M_L2STAR], pts.v, pts.n, pts.d,
					squared ? NULL : &v, squared ? &v : NULL);
		break;
	}
	}
	points_free(&pts);
	if (rc) {
		fprintf(stderr, "qrt: discrepancy %s: %s\n", mname, qrt_strerror(rc));
		return rc == QRT_EINVAL || rc == QRT_ENUMERIC || rc == QRT_ERANGE ? CLI_USAGE
										     : CLI_FAIL;
	}
	if (printf("%.17g\n", v) < 0)
		return tool_stdout_failed();
	return CLI_OK;
}
