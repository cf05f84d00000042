/* SPDX-License-Identifier: MIT */
/*
 * discrepancy-compare: star, edge and L2-star discrepancy of every 2D
 * sampler at N = 16, 64, 256, 1024, 4096 (mean and standard deviation over
 * seeds for the random ones), as markdown tables; then the margin of the
 * optimized patterns over the best of 100 seeds of each of the others
 * (issue 14). `make compare` writes docs/discrepancy-compare.md with it.
 *
 *   discrepancy-compare [MAXN]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common/tool.h"
#include "qrt/qrt.h"
#include "qrt/discrepancy.h"
#include "qrt/optimized.h"
#include "qrt/patterns.h"
#include "qrt/sequences.h"

enum { P_RANDOM, P_JITTER, P_NROOKS, P_POISSON, P_BEST, P_HAMMERSLEY, P_HALTON, P_SOBOL,
       P_PMJ02, P_CMJ, P_OPTIMIZED, NPAT };
static const char *pname[NPAT] = { "random", "jittered", "N-rooks", "Poisson-disk (dart)",
				   "best-candidate (k=10)", "Hammersley", "Halton (2,3)",
				   "Sobol' (Owen)", "PMJ02", "CMJ (correlated multi-jittered)",
				   "optimized (edge)" };
static const int randomized[NPAT] = { 1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 0 };

static const size_t sizes[] = { 16, 64, 256, 1024, 4096 };
#define NSIZES (sizeof sizes / sizeof sizes[0])

static unsigned seeds_for(size_t n)
{
	return n <= 256 ? 10 : (n <= 1024 ? 5 : 3);
}

static void grid_of(size_t n, uint32_t *nx, uint32_t *ny)
{
	uint32_t a = (uint32_t)sqrt((double)n);
	while (a > 1 && n % a)
		a--;
	*nx = a;
	*ny = (uint32_t)(n / a);
}

static void die(const char *what, int rc)
{
	fprintf(stderr, "discrepancy-compare: %s: %s\n", what, qrt_strerror(rc));
	exit(1);
}

/* Fills p with pattern k of n points; returns 0 when there is none. */
static int make(int k, double *p, size_t n, uint64_t seed)
{
	uint32_t nx, ny;
	size_t i, got = 0, bytes = 0;
	int rc = 0;
	switch (k) {
	case P_RANDOM:
		rc = qrt_pattern_random(p, n, seed);
		break;
	case P_JITTER:
		grid_of(n, &nx, &ny);
		rc = qrt_pattern_jitter(p, nx, ny, seed);
		break;
	case P_NROOKS:
		rc = qrt_pattern_nrooks(p, n, seed);
		break;
	case P_POISSON: {
		/* dart throwing to n points, the radius 0.75/sqrt(n) (below the
		 * jamming density) lowered by 5% until n are reached */
		qrt_poisson_params pp;
		double r = 0.75 / sqrt((double)n);
		void *s;
		memset(&pp, 0, sizeof pp);
		pp.method = QRT_POISSON_DART;
		pp.attempts = 10000;
		pp.seed = seed;
		for (;;) {
			pp.radius = r;
			if ((rc = qrt_poisson_scratch_size(&pp, n, &bytes)))
				die("poisson scratch", rc);
			s = malloc(bytes);
			rc = qrt_poisson(&pp, p, n, 0, &got, s, bytes);
			free(s);
			if (rc)
				die("poisson", rc);
			if (got == n)
				break;
			r *= 0.95;
		}
		break;
	}
	case P_BEST: {
		void *s;
		bytes = qrt_bestcandidate_scratch_size(n);
		s = malloc(bytes);
		rc = qrt_bestcandidate(p, n, 10, 0, seed, s, bytes);
		free(s);
		break;
	}
	case P_HAMMERSLEY:
		for (i = 0; i < n && !rc; i++)
			rc = qrt_hammersley(i, n, 2, QRT_SCRAMBLE_NONE, 0, p + 2 * i);
		break;
	case P_HALTON:
		for (i = 0; i < n && !rc; i++)
			rc = qrt_halton(i, 2, QRT_SCRAMBLE_NONE, 0, p + 2 * i);
		break;
	case P_SOBOL:
		for (i = 0; i < 2 * n; i++)
			p[i] = qrt_sobol(i / 2, (unsigned)(i % 2), QRT_SCRAMBLE_OWEN, seed);
		break;
	case P_PMJ02: {
		void *s;
		bytes = qrt_pmj02_scratch_size(n);
		s = malloc(bytes);
		rc = qrt_pmj02(p, n, seed, s, bytes);
		free(s);
		break;
	}
	case P_CMJ:
		grid_of(n, &nx, &ny);
		rc = qrt_pattern_cmj(p, nx, ny, seed);
		break;
	case P_OPTIMIZED: {
		const double *t;
		if (qrt_optimized_pattern(n, &t, NULL))
			return 0;
		memcpy(p, t, 2 * n * sizeof *p);
		break;
	}
	}
	if (rc)
		die(pname[k], rc);
	return 1;
}

/* The edge discrepancy of the optimized pattern of each large N against the
 * best of 100 seeds of each randomized pattern that is competitive there
 * (and Hammersley), all measured by qrt_discrepancy_edge_topo. */
static void margins(double *p, void *s, size_t ss, uint64_t maxn)
{
	static const size_t mn[] = { 256, 1024, 4096 };
	static const int others[] = { P_SOBOL, P_PMJ02, P_CMJ, P_JITTER, P_HAMMERSLEY };
	unsigned a, b;
	printf("\n### Margins of the optimized patterns (edge discrepancy)\n\n"
	       "Best of 100 seeds (1000 .. 1099) of each randomized pattern, all measured "
	       "by the same exact code (qrt_discrepancy_edge_topo); the margin is "
	       "1 - optimized / best other.\n\n| N |");
	for (b = 0; b < sizeof others / sizeof others[0]; b++)
		printf(" %s |", pname[others[b]]);
	printf(" optimized | margin |\n|---|");
	for (b = 0; b <= sizeof others / sizeof others[0]; b++)
		printf("---|");
	printf("---|\n");
	for (a = 0; a < sizeof mn / sizeof mn[0] && mn[a] <= maxn; a++) {
		size_t n = mn[a];
		double best = HUGE_VAL, opt;
		int rc;
		printf("| %zu |", n);
		for (b = 0; b < sizeof others / sizeof others[0]; b++) {
			unsigned seed, ns = randomized[others[b]] ? 100 : 1;
			double lo = HUGE_VAL, v;
			for (seed = 0; seed < ns; seed++) {
				make(others[b], p, n, 1000 + seed);
				if ((rc = qrt_discrepancy_edge_topo(p, n, s, ss, &v)))
					die("edge", rc);
				if (v < lo)
					lo = v;
			}
			if (lo < best)
				best = lo;
			printf(" %.6f |", lo);
			fflush(stdout);
		}
		if (!make(P_OPTIMIZED, p, n, 0)) {
			printf(" - | - |\n");
			continue;
		}
		if ((rc = qrt_discrepancy_edge_topo(p, n, s, ss, &opt)))
			die("edge", rc);
		printf(" %.6f | %.1f%% |\n", opt, 100 * (1 - opt / best));
	}
}

struct stat3 {
	double sum[3], sq[3];
	unsigned cnt;
};

int main(int argc, char **argv)
{
	uint64_t maxn = 4096;
	static struct stat3 st[NPAT][NSIZES];
	double *p;
	size_t ss = qrt_discrepancy_star2d_scratch_size(4096) >
			    qrt_discrepancy_edge_topo_scratch_size(4096)
		    ? qrt_discrepancy_star2d_scratch_size(4096)
		    : qrt_discrepancy_edge_topo_scratch_size(4096);
	void *s;
	unsigned si, k, m;
	const char *mname[3] = { "star", "edge", "L2-star" };
	time_t t0 = time(NULL);
	tool_begin("discrepancy-compare");
	if (argc > 1 && tool_parse_u64(argv[1], TOOL_DEC, &maxn)) {
		fprintf(stderr, "usage: discrepancy-compare [MAX_N] (decimal)\n");
		return 2;
	}
	p = malloc(2 * 4096 * sizeof *p);
	s = malloc(ss);
	if (!p || !s)
		return 1;
	for (si = 0; si < NSIZES && sizes[si] <= maxn; si++) {
		size_t n = sizes[si];
		for (k = 0; k < NPAT; k++) {
			unsigned seed, ns = randomized[k] ? seeds_for(n) : 1;
			for (seed = 0; seed < ns; seed++) {
				double v[3];
				int rc;
				if (!make((int)k, p, n, 1000 + seed))
					break;
				if ((rc = qrt_discrepancy_star2d(p, n, s, ss, &v[0])))
					die("star", rc);
				if ((rc = qrt_discrepancy_edge_topo(p, n, s, ss, &v[1])))
					die("edge", rc);
				if ((rc = qrt_discrepancy_l2(QRT_L2_STAR, p, n, 2, &v[2], NULL)))
					die("l2star", rc);
				for (m = 0; m < 3; m++) {
					st[k][si].sum[m] += v[m];
					st[k][si].sq[m] += v[m] * v[m];
				}
				st[k][si].cnt++;
			}
		}
		fprintf(stderr, "N = %zu done (%ld s)\n", n, (long)(time(NULL) - t0));
	}
	printf("Made by `make compare` (examples/discrepancy-compare). Random patterns: "
	       "mean ± standard deviation over 10 seeds (N <= 256), 5 (N = 1024), "
	       "3 (N = 4096); the others are deterministic. Optimized tables exist "
	       "for N = 4, 8, 16, 64, 256, 1024, 4096 (`make optimized-tables`).\n");
	for (m = 0; m < 3; m++) {
		printf("\n### %s discrepancy\n\n| pattern |", mname[m]);
		for (si = 0; si < NSIZES && sizes[si] <= maxn; si++)
			printf(" N = %zu |", sizes[si]);
		printf("\n|---|");
		for (si = 0; si < NSIZES && sizes[si] <= maxn; si++)
			printf("---|");
		printf("\n");
		for (k = 0; k < NPAT; k++) {
			printf("| %s |", pname[k]);
			for (si = 0; si < NSIZES && sizes[si] <= maxn; si++) {
				const struct stat3 *a = &st[k][si];
				double mean, var;
				if (a->cnt == 0) {
					printf(" - |");
					continue;
				}
				mean = a->sum[m] / a->cnt;
				if (a->cnt > 1) {
					var = (a->sq[m] - a->cnt * mean * mean) / (a->cnt - 1);
					printf(" %.5f ± %.5f |", mean, var > 0 ? sqrt(var) : 0.0);
				} else {
					printf(" %.5f |", mean);
				}
			}
			printf("\n");
		}
	}
	margins(p, s, ss, maxn);
	free(p);
	free(s);
	return 0;
}
