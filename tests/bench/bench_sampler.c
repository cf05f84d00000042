/* SPDX-License-Identifier: MIT */
/* Renderer sampler benchmark (qrt/sampler.h): ns per start, get2d and get1d
 * for every technique, the fast hash-based Owen-scrambled Sobol' 2D sample
 * against the exact per-digit scramble of qrt_sobol() in the same run, plain
 * Sobol' per dimension, and randomized Halton per 2D effect against
 * qrt_halton()'s digit permutations. `make bench` prints the tables;
 * docs/sampler.md quotes them. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "bench/bench.h"

#define REPS 7

/* Timed by CPU_BEST_NS (bench/bench.h): the best of REPS runs by the
 * thread's CPU clock (the machine is shared). */

#define PLAN "pixel time lens light0 bsdf0 rr0"
#define W 64
#define H 64

static uint64_t acc;

/* A double's bits, to keep results alive at the cost of a move. */
static inline uint64_t bits(double d)
{
	uint64_t u;
	memcpy(&u, &d, sizeof u);
	return u;
}

/* Every sample of a W x H image: start only (gets = 0), or start and
 * every 2D effect (gets = 2), or start and every 1D effect (gets = 1). */
static void sweep(const qrt_sampler *s, uint32_t spp, int gets, const int *e2, const int *e1)
{
	uint32_t x, y, i;
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++)
			for (i = 0; i < spp; i++) {
				qrt_sample st;
				double u[2];
				qrt_sampler_start(s, &st, x, y, i);
				if (gets == 2) {
					int k;
					for (k = 0; k < 4; k++) {
						qrt_sampler_get2d(&st, e2[k], u);
						acc += bits(u[0]) ^ bits(u[1]);
					}
				} else if (gets == 1) {
					acc += bits(qrt_sampler_get1d(&st, e1[0]));
					acc += bits(qrt_sampler_get1d(&st, e1[1]));
				} else {
					acc += st.pkey;
				}
			}
}

int main(void)
{
	static const uint32_t spps[QRT_TECH_COUNT] = { 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16 };
	double sobol2d = 0, halton2d = 0;
	qrt_plan plan;
	int t;
	qrt_plan_parse(&plan, PLAN, NULL);
	printf("qrt sampler: plan \"%s\", %dx%d pixels x 16 samples; best of %d runs, thread CPU time\n\n",
	       PLAN, W, H, REPS);
	printf("| %-12s | %9s | %9s | %9s | %9s |\n", "technique", "start ns", "get2d ns", "get1d ns",
	       "init us");
	printf("|%s|%s|%s|%s|%s|\n", "--------------", "-----------", "-----------", "-----------",
	       "-----------");
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		qrt_sampler s;
		qrt_sampler_params p;
		size_t bytes = 0;
		void *scratch = NULL;
		double n = (double)W * H * spps[t], ns0, ns2, ns1, init;
		int e2[4], e1[2];
		memset(&p, 0, sizeof p);
		p.technique = t;
		p.spp = spps[t];
		p.seed = 1;
		qrt_sampler_scratch_size(&plan, &p, &bytes);
		if (bytes)
			scratch = malloc(bytes);
		CPU_BEST_NS(3, if (qrt_sampler_init(&s, &plan, &p, scratch, bytes) != 0) {
			printf("init failed\n");
			return 1;
		}, init);
		e2[0] = qrt_plan_find(&plan, "pixel");
		e2[1] = qrt_plan_find(&plan, "lens");
		e2[2] = qrt_plan_find(&plan, "light0");
		e2[3] = qrt_plan_find(&plan, "bsdf0");
		e1[0] = qrt_plan_find(&plan, "time");
		e1[1] = qrt_plan_find(&plan, "rr0");
		CPU_BEST_NS(REPS, sweep(&s, spps[t], 0, e2, e1), ns0);
		CPU_BEST_NS(REPS, sweep(&s, spps[t], 2, e2, e1), ns2);
		CPU_BEST_NS(REPS, sweep(&s, spps[t], 1, e2, e1), ns1);
		printf("| %-12s | %9.1f | %9.1f | %9.1f | %9.1f |\n", qrt_technique_name(t), ns0 / n,
		       (ns2 - ns0) / n / 4, (ns1 - ns0) / n / 2, init / 1e3);
		if (t == QRT_TECH_SOBOL)
			sobol2d = (ns2 - ns0) / n / 4;
		if (t == QRT_TECH_HALTON)
			halton2d = (ns2 - ns0) / n / 4;
		free(scratch);
	}
	printf("\nget2d, get1d: time per call beyond start (the sweep with the calls minus\n"
	       "the sweep with start alone); init: qrt_sampler_init with its tables.\n\n");

	/* ---- the Owen-scrambled Sobol' 2D sample, fast against exact ---- */
	{
		enum { N = 1 << 16 };
		static uint32_t fill[(1 << 16) * 8];
		double exact, plain_u32, plain_d, plain_fill, fast2d;
		uint32_t i;
		unsigned d;
		CPU_BEST_NS(3, for (i = 0; i < N / 16; i++) {
			acc += (uint64_t)((qrt_sobol(i, 0, QRT_SCRAMBLE_OWEN, 3) +
					   qrt_sobol(i, 1, QRT_SCRAMBLE_OWEN, 3)) * 1e9);
		}, exact);
		exact /= N / 16;
		CPU_BEST_NS(REPS, for (i = 0; i < N; i++) {
			uint32_t o[2];
			qrt_sobol_owen2d_u32(i, 3, o);
			acc += o[0] ^ o[1];
		}, fast2d);
		fast2d /= N;
		CPU_BEST_NS(REPS, for (i = 0; i < N; i++) {
			uint32_t s = 0;
			uint32_t v;
			for (d = 0; d < 8; d++) {
				qrt_sobol_u32(i, d, &v);
				s += v;
			}
			acc += s;
		}, plain_u32);
		plain_u32 /= (double)N * 8;
		CPU_BEST_NS(REPS, for (i = 0; i < N; i++) {
			double s = 0;
			for (d = 0; d < 8; d++)
				s += qrt_sobol(i, d, QRT_SCRAMBLE_NONE, 0);
			acc += (uint64_t)(s * 1e9);
		}, plain_d);
		plain_d /= (double)N * 8;
		CPU_BEST_NS(REPS, qrt_sobol_fill_u32(0, N, 0, 8, fill), plain_fill);
		acc += fill[N * 8 - 1];
		plain_fill /= (double)N * 8;
		printf("| %-52s | %9s | %9s |\n", "Sobol'", "ns", "goal");
		printf("|%s|%s|%s|\n", "------------------------------------------------------",
		       "-----------", "-----------");
		printf("| %-52s | %9.1f | %9s |\n", "2D Owen-scrambled, exact per digit (qrt_sobol x 2)", exact, "");
		printf("| %-52s | %9.1f | %9s |\n", "2D Owen-scrambled, fast hash (qrt_sobol_owen2d_u32)", fast2d,
		       "<= 15");
		printf("| %-52s | %8.0fx | %9s |\n", "speed-up of the fast scramble", exact / fast2d, ">= 20x");
		printf("| %-52s | %9.1f | %9s |\n", "2D, fast hash + padding (sampler sobol get2d)", sobol2d,
		       "<= 15");
		printf("| %-52s | %8.0fx | %9s |\n", "speed-up, sampler get2d", exact / sobol2d, "");
		printf("| %-52s | %9.2f | %9s |\n", "plain, per dimension (qrt_sobol_fill_u32, 8 dims)", plain_fill, "<= 3");
		printf("| %-52s | %9.2f | %9s |\n", "plain, per dimension (qrt_sobol_u32, 8 dims)", plain_u32, "");
		printf("| %-52s | %9.2f | %9s |\n", "plain, per dimension (qrt_sobol double, 8 dims)", plain_d, "");
	}

	/* ---- randomized Halton per 2D effect against qrt_halton's permutations ---- */
	{
		enum { N = 1 << 12 };
		double perm, owen;
		double p[8];
		uint32_t i;
		CPU_BEST_NS(3, for (i = 0; i < N; i++) {
			qrt_halton(i, 8, QRT_SCRAMBLE_PERMUTE, 1, p);
			acc += (uint64_t)(p[7] * 1e9);
		}, perm);
		CPU_BEST_NS(3, for (i = 0; i < N; i++) {
			qrt_halton(i, 8, QRT_SCRAMBLE_OWEN, 1, p);
			acc += (uint64_t)(p[7] * 1e9);
		}, owen);
		printf("| %-52s | %9.1f | %9s |\n", "Halton 2D, digit permutations (qrt_halton, per 2D)", perm / N / 4, "");
		printf("| %-52s | %9.1f | %9s |\n", "Halton 2D, Owen (qrt_halton, per 2D)", owen / N / 4, "");
		printf("| %-52s | %9.1f | %9s |\n", "Halton 2D, per-seed tables (sampler halton get2d)", halton2d, "<= 30");
	}
	printf("\nqrt_halton rows: an 8D point divided by 4 (the same digit count per 2D pair).\n");
	bench_keep(acc);
	return 0;
}
