/* SPDX-License-Identifier: MIT */
/* Samplers benchmark: points per second for every sampler, beside a
 * straightforward digit-loop radical inverse (the way most renderers write
 * it) measured in the same run. `make bench` prints the table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "qrt/qrt.h"
#include "bench/bench.h"

#define REPS 5

/* Timed by CPU_BEST_NS (bench/bench.h): the best of REPS runs by the
 * thread's CPU clock, not the wall clock (the build machine is shared). */

/* The baseline: one division per digit, the reversed digits and b^-n
 * accumulated in floating point, clamped below 1 at the end. */
static double digit_loop(uint32_t b, uint64_t i)
{
	double inv = 1.0 / b, invn = 1.0, v;
	uint64_t rev = 0;
	while (i) {
		uint64_t next = i / b;
		rev = rev * b + (i - next * b);
		invn *= inv;
		i = next;
	}
	v = (double)rev * invn;
	return v < QRT_ONE_MINUS_EPS ? v : QRT_ONE_MINUS_EPS;
}

static volatile uint32_t base_sink[16]; /* hides the bases from the optimizer */

static void row(const char *name, double n, double ns, double base_ns)
{
	printf("| %-40s | %9.0f | %9.1f | %8.2f |", name, n, ns / n, n / ns * 1e3);
	if (base_ns > 0)
		printf(" %5.2fx |\n", base_ns / ns);
	else
		printf("       |\n");
}

int main(void)
{
	enum { NPTS = 1 << 18 };
	static const uint32_t primes[16] = { 2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53 };
	uint32_t b[16];
	double ns, base2, base8, base3, basebig;
	uint64_t i, acc = 0;
	unsigned d;
	double p[16];
	size_t n;
	for (d = 0; d < 16; d++) {
		base_sink[d] = primes[d];
		b[d] = base_sink[d];
	}
	printf("qrt samplers: %d indices from 0 unless noted; best of %d runs, thread CPU time\n\n", NPTS, REPS);
	printf("| %-40s | %9s | %9s | %8s | %6s |\n", "sampler", "points", "ns/point", "Mpts/s",
	       "vs base");
	printf("|%s|%s|%s|%s|%s|\n", "------------------------------------------", "-----------",
	       "-----------", "----------", "--------");

	/* ---- radical inverse and Halton / Hammersley vs the digit loop ---- */
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)(digit_loop(b[1], i) * 1e9); }, base3);
	row("baseline digit loop, base 3", NPTS, base3, 0);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)(qrt_radical_inverse(1, i) * 1e9); }, ns);
	row("qrt_radical_inverse, base 3", NPTS, ns, base3);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)(qrt_radical_inverse_f(1, i) * 1e9f); }, ns);
	row("qrt_radical_inverse_f, base 3", NPTS, ns, base3);
	base_sink[15] = 8161;
	b[15] = base_sink[15];
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)(digit_loop(b[15], i) * 1e9); }, basebig);
	row("baseline digit loop, base 8161", NPTS, basebig, 0);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)(qrt_radical_inverse(1023, i) * 1e9); }, ns);
	row("qrt_radical_inverse, base 8161", NPTS, ns, basebig);
	CPU_BEST_NS(REPS, for (i = UINT64_C(1) << 40; i < (UINT64_C(1) << 40) + NPTS; i++) { acc += (uint64_t)(digit_loop(b[1], i) * 1e9); }, base3);
	row("baseline digit loop, base 3, i~2^40", NPTS, base3, 0);
	CPU_BEST_NS(REPS, for (i = UINT64_C(1) << 40; i < (UINT64_C(1) << 40) + NPTS; i++) { acc += (uint64_t)(qrt_radical_inverse(1, i) * 1e9); }, ns);
	row("qrt_radical_inverse, base 3, i~2^40", NPTS, ns, base3);

	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { acc += (uint64_t)((digit_loop(b[0], i) + digit_loop(b[1], i)) * 1e9); }, base2);
	row("baseline Halton 2D (digit loop)", NPTS, base2, 0);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { qrt_halton(i, 2, 0, 0, p); acc += (uint64_t)((p[0] + p[1]) * 1e9); }, ns);
	row("qrt_halton 2D", NPTS, ns, base2);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { double s = 0; for (d = 0; d < 8; d++) s += digit_loop(b[d], i); acc += (uint64_t)(s * 1e9); }, base8);
	row("baseline Halton 8D (digit loop)", NPTS, base8, 0);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { qrt_halton(i, 8, 0, 0, p); acc += (uint64_t)(p[7] * 1e9); }, ns);
	row("qrt_halton 8D", NPTS, ns, base8);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { double s = (double)i / NPTS; for (d = 0; d < 7; d++) s += digit_loop(b[d], i); acc += (uint64_t)(s * 1e9); }, base8);
	row("baseline Hammersley 8D (digit loop)", NPTS, base8, 0);
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { qrt_hammersley(i, NPTS, 8, 0, 0, p); acc += (uint64_t)(p[7] * 1e9); }, ns);
	row("qrt_hammersley 8D", NPTS, ns, base8);
	CPU_BEST_NS(1, for (i = 0; i < NPTS / 8; i++) { qrt_halton(i, 8, QRT_SCRAMBLE_PERMUTE, 1, p); acc += (uint64_t)(p[7] * 1e9); }, ns);
	row("qrt_halton 8D, permute", NPTS / 8, ns, 0);
	CPU_BEST_NS(1, for (i = 0; i < NPTS / 8; i++) { qrt_halton(i, 8, QRT_SCRAMBLE_OWEN, 1, p); acc += (uint64_t)(p[7] * 1e9); }, ns);
	row("qrt_halton 8D, owen", NPTS / 8, ns, 0);
	CPU_BEST_NS(1, for (i = 0; i < NPTS / 8; i++) { acc += (uint64_t)(qrt_radical_inverse_exact(1, i, 0, 0) * 1e9); }, ns);
	row("qrt_radical_inverse_exact (reference)", NPTS / 8, ns, 0);

	/* ---- Sobol', qs ---- */
	CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { double s = 0; for (d = 0; d < 8; d++) s += qrt_sobol(i, d, 0, 0); acc += (uint64_t)(s * 1e9); }, ns);
	row("qrt_sobol 8D", NPTS, ns, base8);
	CPU_BEST_NS(1, for (i = 0; i < NPTS / 8; i++) { double s = 0; for (d = 0; d < 8; d++) s += qrt_sobol(i, d, QRT_SCRAMBLE_OWEN, 3); acc += (uint64_t)(s * 1e9); }, ns);
	row("qrt_sobol 8D, owen", NPTS / 8, ns, 0);
	{
		qrt_qs q;
		qrt_qs_init(&q, QRT_MAP_HILBERT, 16, 6, QRT_SCRAMBLE_NONE, 1);
		CPU_BEST_NS(REPS, for (i = 0; i < NPTS; i++) { double s = 0; for (d = 0; d < 6; d++) s += qrt_qs_sample(&q, (uint32_t)(i >> 4), 0, (uint32_t)(i & 15), d); acc += (uint64_t)(s * 1e9); }, ns);
		row("qrt_qs_sample 6D, hilbert, 16 spp", NPTS, ns, 0);
	}

	/* ---- 2D patterns ---- */
	{
		double *xy = malloc(2 * sizeof(double) * 2000000);
		void *scratch = malloc(64u << 20);
		qrt_poisson_params pp;
		size_t ns_list[] = { 10000, 100000, 1000000 }, k;
		double grid30[3] = { 0, 0, 0 };
		CPU_BEST_NS(REPS, qrt_pattern_random(xy, NPTS, 1), ns);
		row("qrt_pattern_random", NPTS, ns, 0);
		CPU_BEST_NS(REPS, qrt_pattern_jitter(xy, 512, 512, 1), ns);
		row("qrt_pattern_jitter 512x512", 512 * 512, ns, 0);
		CPU_BEST_NS(REPS, qrt_pattern_nrooks(xy, NPTS, 1), ns);
		row("qrt_pattern_nrooks", NPTS, ns, 0);
		CPU_BEST_NS(REPS, qrt_pattern_cmj(xy, 512, 512, 1), ns);
		row("qrt_pattern_cmj 512x512", 512 * 512, ns, 0);
		for (k = 0; k < 12; k++) {
			char name[64];
			size_t bytes;
			/* radius for about N points at Bridson's density; n r^2 =
			 * density (hexagonal packing would be 2/sqrt(3) = 1.155).
			 * Rows: Bridson k=30, k=10; boundary k=16 (default), k=8. */
			static const int meth[4] = { QRT_POISSON_GRID, QRT_POISSON_GRID,
						     QRT_POISSON_BOUNDARY, QRT_POISSON_BOUNDARY };
			static const uint32_t att[4] = { 30, 10, 16, 8 };
			pp.radius = sqrt(0.68 / (double)ns_list[k % 3]);
			pp.method = meth[k / 3];
			pp.toroidal = 0;
			pp.attempts = att[k / 3];
			pp.seed = 1;
			qrt_poisson_scratch_size(&pp, 2000000, &bytes);
			n = 0;
			CPU_BEST_NS(REPS, qrt_poisson(&pp, xy, 2000000, 0, &n, scratch, bytes), ns);
			snprintf(name, sizeof name, "poisson %s k=%u r=%.5f nr2=%.3f",
				 pp.method == QRT_POISSON_GRID ? "grid" : "bound", pp.attempts,
				 pp.radius, (double)n * pp.radius * pp.radius);
			row(name, (double)n, ns, k < 3 ? 0 : grid30[k % 3] * (double)n);
			if (k < 3)
				grid30[k] = ns / (double)n;
		}
		pp.radius = sqrt(0.68 / 10000.0);
		pp.method = QRT_POISSON_DART;
		pp.attempts = 0; /* 1000 consecutive rejections */
		{
			size_t bytes;
			qrt_poisson_scratch_size(&pp, 1000000, &bytes);
			CPU_BEST_NS(1, qrt_poisson(&pp, xy, 1000000, 0, &n, scratch, bytes), ns);
			char name[64];
			snprintf(name, sizeof name, "poisson dart r=%.5f nr2=%.3f", pp.radius,
				 (double)n * pp.radius * pp.radius);
			row(name, (double)n, ns, 0);
		}
		{
			size_t bc[] = { 1000, 10000, 100000 };
			for (k = 0; k < 3; k++) {
				char name[64];
				size_t bytes = qrt_bestcandidate_scratch_size(bc[k]);
				CPU_BEST_NS(1, qrt_bestcandidate(xy, bc[k], 10, 0, 1, scratch, bytes), ns);
				snprintf(name, sizeof name, "bestcandidate k=10 N=%zu", bc[k]);
				row(name, (double)bc[k], ns, 0);
			}
		}
		{
			size_t pm[] = { 1024, 4096, 16384 };
			for (k = 0; k < 3; k++) {
				char name[64];
				size_t bytes = qrt_pmj02_scratch_size(pm[k]);
				CPU_BEST_NS(1, qrt_pmj02(xy, pm[k], 1, scratch, bytes), ns);
				snprintf(name, sizeof name, "pmj02 N=%zu", pm[k]);
				row(name, (double)pm[k], ns, 0);
			}
		}
		acc += (uint64_t)(xy[0] * 1e9);
		free(xy);
		free(scratch);
	}
	bench_keep(acc);
	printf("\n\"vs base\": the digit-loop row above it divided by this row (same run);\n"
	       "for poisson rows, the grid k=30 row of the same radius, per point.\n");
	return 0;
}
