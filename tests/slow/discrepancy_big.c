/* SPDX-License-Identifier: MIT */
/*
 * Large-N checks of issue 14's algorithms, too slow for make check (about
 * two minutes; `make check-discrepancy-big`):
 *  - the topological sweep equals the angular sweep on random sets up to
 *    N = 4096 and on 1024-point grid, collinear and duplicate sets;
 *  - the 3D slab sweep equals the O(N^4) brute force at N = 100 .. 160;
 *  - the threshold-accepting lower bound against the exact value: never
 *    above it, and how often equal, on small sets in d = 3 .. 6 (brute
 *    force) and on 3D sets of 100 .. 1000 points (slab sweep), with the
 *    default effort of `qrt discrepancy star --algorithm ta`.
 * Prints one line per group; exits 1 on any mismatch.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "qrt/discrepancy.h"

static int failures;

static void *xmalloc(size_t n)
{
	void *p = malloc(n);
	if (!p) {
		fprintf(stderr, "out of memory\n");
		exit(2);
	}
	return p;
}

static uint32_t below(qrt_mwc *g, uint32_t n)
{
	uint32_t v = 0;
	qrt_mwc_bounded(g, n, &v);
	return v;
}

static double topo(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(n);
	void *s = xmalloc(ss);
	double v = -1;
	if (qrt_discrepancy_edge_topo(p, n, s, ss, &v))
		failures++;
	free(s);
	return v;
}

static double angular(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_scratch_size(n);
	void *s = xmalloc(ss);
	double v = -1;
	if (qrt_discrepancy_edge(p, n, s, ss, &v))
		failures++;
	free(s);
	return v;
}

static double star3d(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_star3d_scratch_size(n);
	void *s = xmalloc(ss);
	double v = -1;
	if (qrt_discrepancy_star3d(p, n, s, ss, &v))
		failures++;
	free(s);
	return v;
}

static double ta(const double *p, size_t n, unsigned d, uint64_t seed)
{
	struct qrt_star_ta_params pa = { 20000, 3, 0 };
	size_t ss = qrt_discrepancy_star_ta_scratch_size(n, d);
	void *s = xmalloc(ss);
	double v = -1;
	pa.seed = seed;
	if (qrt_discrepancy_star_ta(p, n, d, &pa, s, ss, &v))
		failures++;
	free(s);
	return v;
}

static void edge_groups(qrt_mwc *g)
{
	static const size_t sizes[] = { 256, 512, 1024, 2048, 4096 };
	double *p = xmalloc(2 * 4096 * sizeof *p), worst = 0;
	size_t s, i;
	int rep, kind, sets = 0;
	for (s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
		for (rep = 0; rep < (sizes[s] < 4096 ? 3 : 2); rep++) {
			size_t n = sizes[s];
			double a, b;
			for (i = 0; i < 2 * n; i++)
				p[i] = qrt_mwc_double(g);
			a = topo(p, n);
			b = angular(p, n);
			if (fabs(a - b) > worst)
				worst = fabs(a - b);
			if (!(fabs(a - b) <= 1e-12)) {
				printf("FAIL: random n=%zu: topological %.17g angular %.17g\n", n, a, b);
				failures++;
			}
			sets++;
		}
	for (kind = 0; kind < 3; kind++) {
		size_t n = 1024;
		double a, b;
		for (i = 0; i < n; i++) {
			double t = (double)below(g, 33) / 32;
			switch (kind) {
			case 0: /* 33 x 33 grid: many collinear points and duplicates */
				p[2 * i] = t;
				p[2 * i + 1] = (double)below(g, 33) / 32;
				break;
			case 1: /* on the two diagonals and the midlines */
				p[2 * i] = t;
				p[2 * i + 1] = i % 4 == 0 ? t : (i % 4 == 1 ? 1 - t : (i % 4 == 2 ? 0.5 : t));
				if (i % 4 == 3)
					p[2 * i] = 0.5;
				break;
			default: /* 128 random points, each 8 times */
				if (i < 128) {
					p[2 * i] = qrt_mwc_double(g);
					p[2 * i + 1] = qrt_mwc_double(g);
				} else {
					memcpy(p + 2 * i, p + 2 * (i % 128), 2 * sizeof *p);
				}
				break;
			}
		}
		a = topo(p, n);
		b = angular(p, n);
		if (fabs(a - b) > worst)
			worst = fabs(a - b);
		if (!(fabs(a - b) <= 1e-12)) {
			printf("FAIL: degenerate kind %d: topological %.17g angular %.17g\n", kind, a,
			       b);
			failures++;
		}
		sets++;
	}
	printf("edge: topological = angular sweep on %d sets up to N = 4096 (largest difference "
	       "%.3g)\n",
	       sets, worst);
	free(p);
}

static void star3d_groups(qrt_mwc *g)
{
	double *p = xmalloc(3 * 160 * sizeof *p), worst = 0;
	size_t n, i;
	int sets = 0;
	for (n = 100; n <= 160; n += 30) {
		int kind;
		for (kind = 0; kind < 2; kind++) {
			double a, b;
			for (i = 0; i < 3 * n; i++)
				p[i] = kind ? (double)below(g, 9) / 8 : qrt_mwc_double(g);
			a = star3d(p, n);
			if (qrt_discrepancy_star_brute(p, n, 3, &b))
				failures++;
			if (fabs(a - b) > worst)
				worst = fabs(a - b);
			if (!(fabs(a - b) <= 1e-12)) {
				printf("FAIL: 3D n=%zu kind %d: slab sweep %.17g brute %.17g\n", n, kind,
				       a, b);
				failures++;
			}
			sets++;
		}
	}
	printf("star 3D: slab sweep = brute force on %d sets of 100 .. 160 points (largest "
	       "difference %.3g)\n",
	       sets, worst);
	free(p);
}

static void ta_groups(qrt_mwc *g)
{
	/* d, smallest and largest n, sets: small sets, then larger ones where
	 * the brute force still takes well under a second */
	static const struct {
		unsigned d;
		size_t lo, hi;
		int sets;
	} grp[] = { { 3, 4, 14, 200 }, { 4, 4, 14, 200 }, { 5, 4, 9, 100 }, { 6, 4, 7, 100 },
		    { 4, 20, 36, 34 },  { 5, 10, 16, 28 },  { 6, 8, 10, 24 } };
	static double p[40 * 6];
	unsigned k;
	for (k = 0; k < sizeof grp / sizeof grp[0]; k++) {
		unsigned d = grp[k].d;
		int set, reached = 0;
		double worst = 0;
		for (set = 0; set < grp[k].sets; set++) {
			size_t n = grp[k].lo + (size_t)set % (grp[k].hi - grp[k].lo + 1), i;
			double lb, ex;
			for (i = 0; i < n * d; i++)
				switch (set % 3) {
				case 0:
					p[i] = qrt_mwc_double(g);
					break;
				case 1:
					p[i] = (double)below(g, 5) / 4;
					break;
				default:
					p[i] = below(g, 4) ? qrt_mwc_double(g) : (double)below(g, 2);
					break;
				}
			lb = ta(p, n, d, (uint64_t)set);
			if (qrt_discrepancy_star_brute(p, n, d, &ex))
				failures++;
			if (lb > ex + 1e-15) {
				printf("FAIL: d=%u set %d: lower bound %.17g above exact %.17g\n", d, set,
				       lb, ex);
				failures++;
			}
			if (lb >= ex - 1e-12)
				reached++;
			else if (ex - lb > worst)
				worst = ex - lb;
		}
		printf("threshold accepting, d = %u, n = %zu .. %zu: reaches the exact value on %d of "
		       "%d sets (largest shortfall %.3g)\n",
		       d, grp[k].lo, grp[k].hi, reached, grp[k].sets, worst);
		fflush(stdout);
	}
	{
		double *q = xmalloc(3 * 1000 * sizeof *q), worst = 0;
		size_t n;
		int reached = 0, sets = 0;
		for (n = 100; n <= 1000; n += 100) {
			size_t i;
			double lb, ex;
			for (i = 0; i < 3 * n; i++)
				q[i] = n % 200 ? qrt_mwc_double(g)
					       : qrt_sobol(i / 3, (unsigned)(i % 3), QRT_SCRAMBLE_OWEN, n);
			lb = ta(q, n, 3, n);
			ex = star3d(q, n);
			if (lb > ex + 1e-15) {
				printf("FAIL: 3D n=%zu: lower bound %.17g above exact %.17g\n", n, lb, ex);
				failures++;
			}
			if (lb >= ex - 1e-12)
				reached++;
			else if (1 - lb / ex > worst)
				worst = 1 - lb / ex;
			sets++;
		}
		printf("threshold accepting, d = 3, n = 100 .. 1000 (random and Sobol'): reaches the "
		       "exact value on %d of %d sets (largest shortfall %.2f%%)\n",
		       reached, sets, 100 * worst);
		free(q);
	}
}

int main(void)
{
	qrt_mwc g;
	qrt_mwc_seed64(&g, 14);
	edge_groups(&g);
	star3d_groups(&g);
	ta_groups(&g);
	if (failures)
		printf("%d failures\n", failures);
	return failures ? 1 : 0;
}
