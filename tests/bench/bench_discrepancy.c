/* SPDX-License-Identifier: MIT */
/*
 * Run time of every discrepancy algorithm against N (uniform random points
 * from qrt_mwc, powers of two from 64), brute force beside the fast
 * algorithms, with the growth exponent fitted to log t = a + b log N over
 * the points above 1 ms, and the N that takes 10 s extrapolated from the
 * largest measured point with that exponent.
 *
 * "star2d quadratic" is a baseline written here: the same x sweep with a
 * plain array over y (O(N) per point, O(N^2) in all), the complexity class
 * of the Dobkin-Eppstein-Mitchell code.
 *
 * Each algorithm grows N until one run takes BENCH_CAP seconds (default 2;
 * env QRT_BENCH_CAP) or the next would take over 4 caps.
 *
 * Times are the process's CPU time (CLOCK_PROCESS_CPUTIME_ID), best of 3
 * for runs under 0.125 s: on a 2-core machine shared with other jobs the
 * wall clock measured the load (4x swings), CPU time much less so.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <time.h>

#include "qrt/qrt.h"
#include "qrt/discrepancy.h"

static double cpu_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double *pts;
static void *scratch;
static uint32_t *ix, *yr;
static double *cnt;

static const double *gpx;
static int cmp_x(const void *a, const void *b)
{
	double x = gpx[2 * *(const uint32_t *)a], y = gpx[2 * *(const uint32_t *)b];
	return x < y ? -1 : x > y;
}
static int cmp_y(const void *a, const void *b)
{
	double x = gpx[2 * *(const uint32_t *)a + 1], y = gpx[2 * *(const uint32_t *)b + 1];
	return x < y ? -1 : x > y;
}

/* O(N^2) exact star discrepancy: x sweep, counts in a plain array. */
static double star2d_quadratic(const double *p, size_t n)
{
	size_t i, j, g, m = 0;
	double best = 0, dn = (double)n;
	double *ys = cnt + n + 1;
	gpx = p;
	for (i = 0; i < n; i++)
		ix[i] = (uint32_t)i;
	qsort(ix, n, sizeof *ix, cmp_y);
	for (i = 0; i < n; i++) {
		double y = p[2 * ix[i] + 1];
		if (m == 0 || y != ys[m - 1])
			ys[m++] = y;
		yr[ix[i]] = (uint32_t)(m - 1);
	}
	ys[m] = 1.0; /* one more leaf, y = 1, for the open boxes */
	qsort(ix, n, sizeof *ix, cmp_x);
	/* open boxes [0,x) x [0,y): query before inserting each x group */
	for (j = 0; j <= m; j++)
		cnt[j] = 0;
	for (i = 0;; i = g) {
		double x = i < n && p[2 * ix[i]] < 1.0 ? p[2 * ix[i]] : 1.0;
		for (j = 0; j <= m; j++)
			if (x * ys[j] - cnt[j] / dn > best)
				best = x * ys[j] - cnt[j] / dn;
		if (x >= 1.0)
			break;
		for (g = i; g < n && p[2 * ix[g]] == x; g++)
			for (j = yr[ix[g]] + 1; j <= m; j++)
				cnt[j] += 1;
	}
	/* closed boxes [0,x] x [0,y], x, y < 1: query after inserting */
	for (j = 0; j <= m; j++)
		cnt[j] = 0;
	for (i = 0; i < n && p[2 * ix[i]] < 1.0; i = g) {
		double x = p[2 * ix[i]];
		for (g = i; g < n && p[2 * ix[g]] == x; g++)
			if (p[2 * ix[g] + 1] < 1.0)
				for (j = yr[ix[g]]; j < m; j++)
					cnt[j] += 1;
		for (j = 0; j < m && ys[j] < 1.0; j++)
			if (cnt[j] / dn - x * ys[j] > best)
				best = cnt[j] / dn - x * ys[j];
	}
	return best;
}

enum alg {
	STAR1D, STAR2D_FAST, STAR2D_QUAD, STAR2D_BRUTE, EDGE_SWEEP, EDGE_BRUTE,
	L2STAR, CENTERED, WRAP, MIXTURE, NALG
};
static const char *names[NALG] = {
	"star 1D (merge sort)", "star 2D fast (kinetic sweep)", "star 2D quadratic sweep (baseline)",
	"star 2D brute (grid)", "edge sweep", "edge brute (pairs)",
	"L2-star", "centered L2", "wrap-around L2", "mixture L2"
};
static const char *order[NALG] = {
	"N log N", "N log^2 N", "N^2", "N^3", "N^2 log N", "N^3", "N^2", "N^2", "N^2", "N^2"
};

static double run(enum alg a, size_t n)
{
	double v = 0;
	switch (a) {
	case STAR1D:
		qrt_discrepancy_star1d(pts, n, scratch, qrt_discrepancy_star1d_scratch_size(n), &v);
		break;
	case STAR2D_FAST:
		qrt_discrepancy_star2d(pts, n, scratch, qrt_discrepancy_star2d_scratch_size(n), &v);
		break;
	case STAR2D_QUAD:
		v = star2d_quadratic(pts, n);
		break;
	case STAR2D_BRUTE:
		qrt_discrepancy_star_brute(pts, n, 2, &v);
		break;
	case EDGE_SWEEP:
		qrt_discrepancy_edge(pts, n, scratch, qrt_discrepancy_edge_scratch_size(n), &v);
		break;
	case EDGE_BRUTE:
		qrt_discrepancy_edge_brute(pts, n, &v);
		break;
	default:
		qrt_discrepancy_l2((enum qrt_l2_kind)(a - L2STAR), pts, n, 2, &v, NULL);
		break;
	}
	return v;
}

int main(void)
{
	const size_t NMAX = (size_t)1 << 20;
	const char *capenv = getenv("QRT_BENCH_CAP");
	double cap = capenv ? atof(capenv) : 2.0;
	qrt_mwc g;
	size_t i;
	int a;
	pts = malloc(2 * NMAX * sizeof *pts);
	scratch = malloc(qrt_discrepancy_star2d_scratch_size(NMAX));
	ix = malloc(NMAX * sizeof *ix);
	yr = malloc(NMAX * sizeof *yr);
	cnt = malloc((2 * NMAX + 2) * sizeof *cnt);
	if (!pts || !scratch || !ix || !yr || !cnt)
		return 1;
	qrt_mwc_seed64(&g, 2026);
	for (i = 0; i < 2 * NMAX; i++)
		pts[i] = qrt_mwc_double(&g);
	printf("# discrepancy CPU time (s) vs N, uniform random points, best of 3 below 0.125 s\n");
	printf("# cap per run %.1f s (QRT_BENCH_CAP)\n\n", cap);
	printf("| algorithm | order | N | time (s) | value |\n|---|---|---|---|---|\n");
	for (a = 0; a < NALG; a++) {
		double lx[32], ly[32], t = 0, tprev = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
		double slope = 0;
		size_t n, last_n = 0;
		int k = 0, m = 0;
		for (n = 64; n <= NMAX; n *= 2) {
			double v = 0;
			int reps = t < 0.125 ? 3 : 1;
			int r;
			t = 1e300;
			for (r = 0; r < reps; r++) {
				double t0 = cpu_ns(), dt;
				v = run((enum alg)a, n);
				dt = (cpu_ns() - t0) * 1e-9;
				if (dt < t)
					t = dt;
			}
			printf("| %s | %s | %zu | %.6f | %.6g |\n", names[a], order[a], n, t, v);
			fflush(stdout);
			last_n = n;
			if (t > 1e-3) {
				lx[m] = log((double)n);
				ly[m] = log(t);
				m++;
			}
			k++;
			/* stop at the cap, or when the next doubling would take
			 * over 4 caps at the growth seen in the last step */
			if (t > cap || (tprev > 0 && t * (t / tprev) > 4 * cap))
				break;
			tprev = t;
		}
		for (k = 0; k < m; k++) {
			sx += lx[k];
			sy += ly[k];
			sxx += lx[k] * lx[k];
			sxy += lx[k] * ly[k];
		}
		if (m >= 2)
			slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
		printf("| %s | fit | exponent %.2f | | N at 10 s ~ %.3g |\n", names[a], slope,
		       slope > 0 ? (double)last_n * pow(10.0 / t, 1.0 / slope) : 0.0);
	}
	free(pts);
	free(scratch);
	free(ix);
	free(yr);
	free(cnt);
	return 0;
}
