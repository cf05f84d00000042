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
 *
 * Then, for the algorithms of issue 14 and the one they replace, the
 * largest N that runs in 10 s is measured, not extrapolated: N grows by
 * 2^(1/4) from a point well below until one run takes over 10 s
 * (QRT_BENCH_10S=0 skips this part; QRT_BENCH_10S=T uses T seconds).
 * The 3D star sweep is timed on uniform random points and on
 * Owen-scrambled Sobol' points, where fewer slabs can be skipped.
 *
 * Last, the shipped optimized patterns (qrt/optimized.h): each table's edge
 * discrepancy measured again by the topological sweep, with the time that
 * takes and the optimizer time recorded in the table, beside a correlated
 * multi-jittered set of the same N (the best start at large N); and what
 * the local-move optimizer reaches from that CMJ set in 1, 4 and 16 CPU
 * seconds at N = 256 and 1024 (QRT_BENCH_OPT=0 skips this part).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <time.h>

#include "qrt/qrt.h"
#include "qrt/discrepancy.h"
#include "qrt/optimize.h"
#include "qrt/optimized.h"
#include "qrt/patterns.h"
#include "discrepancy/qrti_discrepancy.h"

static double cpu_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static double cpu_s(void *ctx)
{
	(void)ctx;
	return cpu_ns() * 1e-9;
}

/* A CMJ set of n points on the squarest nx x ny grid (nx the largest
 * divisor of n at most sqrt(n)), seed 1000. */
static int cmj(double *out, size_t n)
{
	size_t i, nx = 1;
	for (i = 1; i * i <= n; i++)
		if (n % i == 0)
			nx = i;
	return qrt_pattern_cmj(out, (uint32_t)nx, (uint32_t)(n / nx), 1000);
}

static void optimized_patterns(void)
{
	size_t sizes[16], count = qrt_optimized_sizes(sizes, 16), k;
	static const size_t on[2] = { 256, 1024 };
	static const double budget[3] = { 1, 4, 16 };
	printf("\n| optimized pattern N | edge (table) | edge (measured) | measure time (s) | "
	       "optimizer CPU time (s, table) | CMJ edge | below CMJ |\n"
	       "|---|---|---|---|---|---|---|\n");
	for (k = 0; k < count; k++) {
		const double *p;
		struct qrt_optimized_info info;
		size_t n = sizes[k], es = qrt_discrepancy_edge_topo_scratch_size(n);
		double *c = malloc(2 * n * sizeof *c), v = 0, vc = 0, t0, t;
		void *s = malloc(es);
		if (!c || !s || qrt_optimized_pattern(n, &p, &info) || cmj(c, n))
			exit(1);
		t0 = cpu_ns();
		if (qrt_discrepancy_edge_topo(p, n, s, es, &v))
			exit(1);
		t = (cpu_ns() - t0) * 1e-9;
		if (qrt_discrepancy_edge_topo(c, n, s, es, &vc))
			exit(1);
		printf("| %zu | %.6f | %.6f | %.6f | %.0f | %.6f | %.1f%% |\n", n, info.edge, v, t,
		       info.seconds, vc, 100 * (1 - v / vc));
		fflush(stdout);
		free(c);
		free(s);
	}
	printf("\n| local optimizer from CMJ, N | CPU budget (s) | moves | kept | sweeps | "
	       "edge reached | start |\n|---|---|---|---|---|---|---|\n");
	for (k = 0; k < 2; k++) {
		size_t n = on[k], ss = qrt_optimize_local_scratch_size(n, 0);
		size_t es = qrt_discrepancy_edge_topo_scratch_size(n);
		double *c = malloc(2 * n * sizeof *c), *out = malloc(2 * n * sizeof *out), v0 = 0;
		void *s = malloc(ss > es ? ss : es);
		int b;
		if (!c || !out || !s || cmj(c, n) || qrt_discrepancy_edge_topo(c, n, s, es, &v0))
			exit(1);
		for (b = 0; b < 3; b++) {
			struct qrt_opt_local_params p;
			struct qrt_opt_local_status st;
			memset(&p, 0, sizeof p);
			p.n = n;
			p.start = c;
			p.max_seconds = budget[b];
			p.clock = cpu_s;
			p.seed = 1;
			p.step = 0.5;
			if (qrt_optimize_local(&p, out, s, ss, &st))
				exit(1);
			printf("| %zu | %.0f | %llu | %llu | %llu | %.6f | %.6f |\n", n, budget[b],
			       (unsigned long long)st.moves, (unsigned long long)st.accepted,
			       (unsigned long long)st.sweeps, st.best, v0);
			fflush(stdout);
		}
		free(c);
		free(out);
		free(s);
	}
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
	STAR1D, STAR2D_FAST, STAR2D_QUAD, STAR2D_BRUTE, STAR3D, STAR3D_SOBOL, STAR3D_BRUTE,
	STAR_TA3, STAR_TA5, EDGE_TOPO, EDGE_SWEEP, EDGE_BRUTE, L2STAR, CENTERED, WRAP, MIXTURE,
	NALG
};
static const char *names[NALG] = {
	"star 1D (merge sort)", "star 2D fast (kinetic sweep)", "star 2D quadratic sweep (baseline)",
	"star 2D brute (grid)", "star 3D slab sweep", "star 3D slab sweep, Sobol' points",
	"star 3D brute (grid)", "star 3D threshold accepting (lower bound)",
	"star 5D threshold accepting (lower bound)", "edge topological sweep",
	"edge angular sweep", "edge brute (pairs)", "L2-star", "centered L2", "wrap-around L2",
	"mixture L2"
};
static const char *order[NALG] = {
	"N log N", "N log^2 N", "N^2", "N^3", "N^2 log^2 N (at worst)", "N^2 log^2 N (at worst)",
	"N^4", "N (2 x 3 x 20000 steps)", "N (2 x 3 x 20000 steps)", "N^2", "N^2 log N", "N^3",
	"N^2", "N^2", "N^2", "N^2"
};

static double *sob;     /* Owen-scrambled Sobol' points in 3D */
static uint64_t swept;  /* slabs the last 3D sweep swept */

/* The value column: the discrepancy, and for the 3D sweep how many of its
 * at most 2N + 1 slabs it swept. */
static const char *shown(enum alg a, size_t n, double v)
{
	static char buf[96];
	if (a == STAR3D || a == STAR3D_SOBOL)
		snprintf(buf, sizeof buf, "%.6g (%llu of %zu slabs swept)", v,
			 (unsigned long long)swept, 2 * n + 1);
	else
		snprintf(buf, sizeof buf, "%.6g", v);
	return buf;
}

static double star_ta(const double *p, size_t n, unsigned d)
{
	struct qrt_star_ta_params pa = { 20000, 3, 1 };
	double v = 0;
	qrt_discrepancy_star_ta(p, n, d, &pa, scratch, qrt_discrepancy_star_ta_scratch_size(n, d),
				&v);
	return v;
}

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
	case STAR3D:
	case STAR3D_SOBOL:
		qrti_star3d(a == STAR3D ? pts : sob, n, scratch, &v, &swept);
		break;
	case STAR3D_BRUTE:
		qrt_discrepancy_star_brute(pts, n, 3, &v);
		break;
	case STAR_TA3:
		v = star_ta(pts, n, 3);
		break;
	case STAR_TA5:
		v = star_ta(pts, n, 5);
		break;
	case EDGE_TOPO:
		qrt_discrepancy_edge_topo(pts, n, scratch, qrt_discrepancy_edge_topo_scratch_size(n),
					  &v);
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

static double time_run(enum alg a, size_t n, double *v)
{
	double t0 = cpu_ns();
	*v = run(a, n);
	return (cpu_ns() - t0) * 1e-9;
}

/* The largest N measured to run within `limit` seconds: N grows by
 * 2^(1/4) from `from` until a run takes longer (or N would pass `top`,
 * the points there are). */
static void ten_seconds(enum alg a, size_t from, size_t top, double limit)
{
	size_t n = from, ok_n = 0;
	double ok_t = 0, t = 0, v = 0;
	for (;;) {
		if (n > top) {
			printf("| %s | largest N in %.0f s (measured) | over %zu | | %zu took %.3f s |\n",
			       names[a], limit, ok_n, ok_n, ok_t);
			return;
		}
		t = time_run(a, n, &v);
		printf("| %s | 10 s search | %zu | %.3f | %s |\n", names[a], n, t, shown(a, n, v));
		fflush(stdout);
		if (t > limit)
			break;
		ok_n = n;
		ok_t = t;
		n = (size_t)((double)n * 1.189207115 + 0.5);
	}
	printf("| %s | largest N in %.0f s (measured) | %zu | %.3f | next %zu took %.3f s |\n",
	       names[a], limit, ok_n, ok_t, n, t);
}

int main(void)
{
	const size_t NMAX = (size_t)1 << 20;
	const char *capenv = getenv("QRT_BENCH_CAP"), *tenenv = getenv("QRT_BENCH_10S");
	const char *optenv = getenv("QRT_BENCH_OPT");
	double cap = capenv ? atof(capenv) : 2.0, ten = tenenv ? atof(tenenv) : 10.0;
	qrt_mwc g;
	size_t i, ss;
	int a;
	pts = malloc(2 * NMAX * sizeof *pts);
	sob = malloc(3 * (NMAX / 4) * sizeof *sob);
	ss = qrt_discrepancy_star2d_scratch_size(NMAX);
	if (qrt_discrepancy_edge_topo_scratch_size(NMAX / 4) > ss)
		ss = qrt_discrepancy_edge_topo_scratch_size(NMAX / 4);
	if (qrt_discrepancy_star3d_scratch_size(NMAX / 4) > ss)
		ss = qrt_discrepancy_star3d_scratch_size(NMAX / 4);
	scratch = malloc(ss);
	ix = malloc(NMAX * sizeof *ix);
	yr = malloc(NMAX * sizeof *yr);
	cnt = malloc((2 * NMAX + 2) * sizeof *cnt);
	if (!pts || !scratch || !ix || !yr || !cnt || !sob)
		return 1;
	qrt_mwc_seed64(&g, 2026);
	for (i = 0; i < 2 * NMAX; i++)
		pts[i] = qrt_mwc_double(&g);
	for (i = 0; i < 3 * (NMAX / 4); i++)
		sob[i] = qrt_sobol(i / 3, (unsigned)(i % 3), QRT_SCRAMBLE_OWEN, 2026);
	printf("# discrepancy CPU time (s) vs N, uniform random points, best of 3 below 0.125 s\n");
	printf("# cap per run %.1f s (QRT_BENCH_CAP)\n\n", cap);
	printf("| algorithm | order | N | time (s) | value |\n|---|---|---|---|---|\n");
	for (a = 0; a < NALG; a++) {
		double lx[32], ly[32], t = 0, tprev = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
		double slope = 0;
		size_t n, last_n = 0;
		int k = 0, m = 0;
		/* the 3D and edge algorithms have points up to NMAX / 4 */
		size_t top = a >= STAR3D && a <= EDGE_BRUTE ? NMAX / 4 : NMAX;
		for (n = 64; n <= top; n *= 2) {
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
			printf("| %s | %s | %zu | %.6f | %s |\n", names[a], order[a], n, t, shown(a, n, v));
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
	if (ten > 0) {
		printf("\n| algorithm | search | N | time (s) | value |\n|---|---|---|---|---|\n");
		/* starts chosen so that the goals of issue 14 are among the
		 * sizes run: 20000 for the edge sweep, 10000 for 3D */
		ten_seconds(EDGE_TOPO, 5000, NMAX / 4, ten);
		ten_seconds(EDGE_SWEEP, 2500, NMAX / 4, ten);
		ten_seconds(STAR3D, 5000, NMAX / 4, ten);
		ten_seconds(STAR3D_SOBOL, 2500, NMAX / 4, ten);
		ten_seconds(STAR2D_FAST, 1 << 19, NMAX, ten);
	}
	/* the 3D goals of issue 14: 1000 points within 1 s, 10000 within a
	 * minute, on uniform and on Sobol' points */
	printf("\n| algorithm | goal | N | time (s) | value |\n|---|---|---|---|---|\n");
	for (a = STAR3D; a <= STAR3D_SOBOL; a++) {
		size_t goal[2] = { 1000, 10000 };
		int k;
		for (k = 0; k < 2; k++) {
			double v, t = time_run((enum alg)a, goal[k], &v);
			printf("| %s | %s | %zu | %.3f | %s |\n", names[a], k ? "1 minute" : "1 s",
			       goal[k], t, shown((enum alg)a, goal[k], v));
			fflush(stdout);
		}
	}
	if (!optenv || atoi(optenv) != 0)
		optimized_patterns();
	free(pts);
	free(sob);
	free(scratch);
	free(ix);
	free(yr);
	free(cnt);
	return 0;
}
