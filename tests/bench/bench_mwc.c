/* SPDX-License-Identifier: MIT */
/*
 * bench_mwc: nanoseconds per 32-bit output of qrt's MWC paths against two
 * baselines written here (PCG32 XSH-RR and xoshiro128**), all in one run of
 * one binary, so the ratios compare like with like. Best of N repetitions:
 * the machine is shared and noisy, and the minimum is the repeatable number.
 *
 *   bench_mwc [--quick]      (--quick: fewer repetitions, for a smoke run)
 *
 * Before timing, every baseline is checked against its published outputs and
 * every batch kernel against the portable one; a mismatch aborts the bench.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/mwc.h"
#include "qrt/mwcx.h"
#include "bench/bench.h"

/* ---- PCG32 XSH-RR, the minimal published algorithm (O'Neill, pcg-c-basic):
 * 64-bit LCG with multiplier 6364136223846793005, odd increment, output
 * rotr32(((old >> 18) ^ old) >> 27, old >> 59). */
typedef struct { uint64_t state, inc; } pcg32;

static inline uint32_t pcg32_next(pcg32 *r)
{
	uint64_t old = r->state;
	uint32_t xs = (uint32_t)(((old >> 18) ^ old) >> 27);
	uint32_t rot = (uint32_t)(old >> 59);
	r->state = old * UINT64_C(6364136223846793005) + r->inc;
	return (xs >> rot) | (xs << ((32 - rot) & 31));
}

static void pcg32_seed(pcg32 *r, uint64_t initstate, uint64_t initseq)
{
	r->state = 0;
	r->inc = (initseq << 1) | 1;
	pcg32_next(r);
	r->state += initstate;
	pcg32_next(r);
}

/* ---- xoshiro128** 1.1 (Blackman and Vigna): 128-bit xorshift state,
 * output rotl(s1 * 5, 7) * 9. */
typedef struct { uint32_t s[4]; } xoshiro128;

static inline uint32_t rotl32(uint32_t x, int k)
{
	return (x << k) | (x >> (32 - k));
}

static inline uint32_t xoshiro128_next(xoshiro128 *g)
{
	uint32_t *s = g->s;
	uint32_t out = rotl32(s[1] * 5, 7) * 9, t = s[1] << 9;
	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl32(s[3], 11);
	return out;
}

static int check_baselines(void)
{
	/* pcg32-demo, seed 42 sequence 54, "Round 1" line as published at
	 * https://www.pcg-random.org/using-pcg-c-basic.html */
	static const uint32_t pcg_ref[6] = { 0xa15c02b7, 0x7b47f409, 0xba1d3330,
					     0x83d2f293, 0xbfa4784b, 0xcbed606e };
	/* xoshiro128** from state {0, 1, 2, 3} and from
	 * {0x964d4a0c, 0xd40ab895, 0xad7fdecb, 0x3006f0f0}: vectors produced by
	 * the reference C code (prng.di.unimi.it/xoshiro128starstar.c), as
	 * published in two independent ports' test data, and reproduced by an
	 * independent Python implementation before they were copied here. */
	static const uint32_t xo_ref1[6] = { 5760, 17280, 2966400, 32451840,
					     2604340873u, 3891234569u };
	static const uint32_t xo_ref2[4] = { 0xf1391922, 0x6fe53806, 0xa5be2840,
					     0xf510ee70 };
	pcg32 p;
	xoshiro128 x = { { 0, 1, 2, 3 } }, y = { { 0x964d4a0c, 0xd40ab895,
						   0xad7fdecb, 0x3006f0f0 } };
	int i, bad = 0;
	pcg32_seed(&p, 42, 54);
	for (i = 0; i < 6; i++)
		bad |= pcg32_next(&p) != pcg_ref[i];
	if (bad)
		fprintf(stderr, "bench_mwc: PCG32 disagrees with pcg32-demo\n");
	for (i = 0; i < 6; i++)
		bad |= (xoshiro128_next(&x) != xo_ref1[i]) << 1;
	for (i = 0; i < 4; i++)
		bad |= (xoshiro128_next(&y) != xo_ref2[i]) << 1;
	if (bad & 2)
		fprintf(stderr, "bench_mwc: xoshiro128** disagrees with its reference\n");
	return bad;
}

/* ---- timing ------------------------------------------------------------ */

#define SCALAR_N (1u << 21)
#define SMALL_WORDS (64u * 1024 / 4)             /* 64 KiB: fits in L2 */
#define LARGE_WORDS ((size_t)256 * 1024 * 1024 / 4) /* 256 MiB: does not */

/* Each round times every row once (best of reps); the table keeps each row's
 * best round. Interleaving the rows this way means a burst of load from
 * other processes hurts one round of every row instead of all of one row. */
static int rounds = 5, reps_scalar = 7, reps_small = 7, reps_large = 2;
static int round_no;

struct row {
	const char *name;
	double ns; /* per 32-bit output (or per 4 bytes for memory rows) */
};

static struct row rows[32];
static int nrows;

static void add_row(const char *name, double ns)
{
	rows[nrows].name = name;
	if (round_no == 0 || ns < rows[nrows].ns)
		rows[nrows].ns = ns;
	nrows++;
}

#define SCALAR_LOOP(init, step)                                                \
	do {                                                                   \
		double best_;                                                  \
		uint32_t acc_ = 0, i_;                                         \
		init;                                                          \
		BENCH_BEST_NS(reps_scalar,                                     \
			      for (i_ = 0; i_ < SCALAR_N; i_++) acc_ += step,  \
			      best_);                                          \
		bench_keep(acc_);                                              \
		ns = best_ / SCALAR_N;                                         \
	} while (0)

static double time_fill(qrt_mwc_lanes *L, uint32_t *buf, size_t words,
			int inner, int reps)
{
	double best;
	int k;
	BENCH_BEST_NS(reps,
		      for (k = 0; k < inner; k++) qrt_mwc_lanes_fill(L, buf, words),
		      best);
	bench_keep(buf[words - 1]);
	return best / ((double)words * inner);
}

/* The batch kernels must agree with the portable one before we time them. */
static int check_kernels(uint32_t *a, uint32_t *b, size_t words)
{
	qrt_mwc seed;
	qrt_mwc_lanes L;
	int k, bad = 0;
	qrt_mwc_seed64(&seed, 12345);
	qrt_mwc_lanes_init(&L, &seed, QRT_MWC_KERNEL_PORTABLE);
	qrt_mwc_lanes_fill(&L, a, words);
	for (k = QRT_MWC_KERNEL_SSE2; k <= QRT_MWC_KERNEL_AVX512; k++) {
		if (!qrt_mwc_kernel_supported(k))
			continue;
		qrt_mwc_lanes_init(&L, &seed, k);
		qrt_mwc_lanes_fill(&L, b, words);
		if (memcmp(a, b, words * 4)) {
			fprintf(stderr, "bench_mwc: kernel %s disagrees with portable\n",
				qrt_mwc_kernel_name(k));
			bad = 1;
		}
	}
	return bad;
}

int main(int argc, char **argv)
{
	static const char *small_names[] = { NULL, "lanes portable  64 KiB",
		"lanes sse2      64 KiB", "lanes avx2      64 KiB",
		"lanes avx512    64 KiB" };
	static const char *large_names[] = { NULL, "lanes portable 256 MiB",
		"lanes sse2     256 MiB", "lanes avx2     256 MiB",
		"lanes avx512   256 MiB" };
	qrt_mwc g, seed;
	qrt_mwcx gx;
	qrt_mwc_lanes L;
	pcg32 p;
	xoshiro128 x;
	uint32_t *small, *large;
	double ns, pcg_ns = 0;
	int k, i;
	size_t half = LARGE_WORDS / 2;

	if (argc > 1 && !strcmp(argv[1], "--quick")) {
		rounds = 1;
		reps_scalar = reps_small = 3;
	}
	/* 64-byte aligned, as a caller wanting the streaming path would do */
	if (posix_memalign((void **)&small, 64, SMALL_WORDS * 4) ||
	    posix_memalign((void **)&large, 64, LARGE_WORDS * 4)) {
		fprintf(stderr, "bench_mwc: out of memory\n");
		return 1;
	}
	memset(large, 1, LARGE_WORDS * 4); /* fault the pages in before timing */
	if (check_baselines() || check_kernels(large, large + half, 1u << 20))
		return 1;

	qrt_mwc_seed64(&seed, 1);

	for (round_no = 0; round_no < rounds; round_no++) {
	nrows = 0;
	SCALAR_LOOP(pcg32_seed(&p, 42, 54), pcg32_next(&p));
	add_row("PCG32 (baseline)", ns);
	SCALAR_LOOP(x.s[0] = 1; x.s[1] = 2; x.s[2] = 3; x.s[3] = 4,
		    xoshiro128_next(&x));
	add_row("xoshiro128**", ns);
	SCALAR_LOOP(g = seed, qrt_mwc_next_portable(&g));
	add_row("MWC scalar portable", ns);
#ifdef QRT_MWC_HAVE_ASM
	SCALAR_LOOP(g = seed, qrt_mwc_next_asm(&g));
	add_row("MWC scalar asm", ns);
#endif
	SCALAR_LOOP(g = seed, qrt_mwc_u32(&g));
	add_row("MWC qrt_mwc_u32 (call)", ns);
	SCALAR_LOOP(qrt_mwcx_seed64(&gx, 1), qrt_mwcx_next_portable(&gx));
	add_row("MWCX scalar portable", ns);
#ifdef QRT_MWCX_HAVE_ASM
	SCALAR_LOOP(qrt_mwcx_seed64(&gx, 1), qrt_mwcx_next_asm(&gx));
	add_row("MWCX scalar asm", ns);
#endif

	for (k = QRT_MWC_KERNEL_PORTABLE; k <= QRT_MWC_KERNEL_AVX512; k++) {
		if (!qrt_mwc_kernel_supported(k))
			continue;
		qrt_mwc_lanes_init(&L, &seed, k);
		add_row(small_names[k], time_fill(&L, small, SMALL_WORDS, 64, reps_small));
	}
	for (k = QRT_MWC_KERNEL_PORTABLE; k <= QRT_MWC_KERNEL_AVX512; k++) {
		if (!qrt_mwc_kernel_supported(k))
			continue;
		qrt_mwc_lanes_init(&L, &seed, k);
		add_row(large_names[k], time_fill(&L, large, LARGE_WORDS, 1, reps_large));
	}

	/* qrt_mwcx through the same kernels: the best one the CPU has */
	{
		qrt_mwcx_lanes X;
		qrt_mwcx_seed64(&gx, 1);
		qrt_mwcx_lanes_init(&X, &gx, QRT_MWC_KERNEL_AUTO);
		BENCH_BEST_NS(reps_small, for (i = 0; i < 64; i++)
			      qrt_mwcx_lanes_fill(&X, small, SMALL_WORDS), ns);
		bench_keep(small[0]);
		add_row(X.kernel == QRT_MWC_KERNEL_AVX512 ? "MWCX lanes avx512 64 KiB" :
			"MWCX lanes (auto) 64 KiB", ns / (64.0 * SMALL_WORDS));
		BENCH_BEST_NS(reps_large, qrt_mwcx_lanes_fill(&X, large, LARGE_WORDS), ns);
		bench_keep(large[0]);
		add_row(X.kernel == QRT_MWC_KERNEL_AVX512 ? "MWCX lanes avx512 256 MiB" :
			"MWCX lanes (auto) 256 MiB", ns / LARGE_WORDS);
	}

	/* Memory references for the large buffer: memset is the same write-only
	 * traffic as a fill; memcpy moves half the buffer into the other half. */
	BENCH_BEST_NS(reps_large, memset(large, 0x5a, LARGE_WORDS * 4), ns);
	bench_keep(large[LARGE_WORDS - 1]);
	add_row("memset         256 MiB", ns / LARGE_WORDS);
	BENCH_BEST_NS(reps_large, memcpy(large, large + half, half * 4), ns);
	bench_keep(large[half - 1]);
	add_row("memcpy   128->128 MiB", ns / half);
	BENCH_BEST_NS(reps_small, for (i = 0; i < 64; i++) memset(small, i, SMALL_WORDS * 4), ns);
	bench_keep(small[SMALL_WORDS - 1]);
	add_row("memset          64 KiB", ns / (64.0 * SMALL_WORDS));
	}
	pcg_ns = rows[0].ns;

	printf("bench_mwc: best of %d rounds x %d (scalar, 64 KiB) / %d (256 MiB) "
	       "runs; auto kernel = %s\n", rounds, reps_scalar, reps_large,
	       qrt_mwc_lanes_init(&L, &seed, QRT_MWC_KERNEL_AUTO) ? "?" :
	       qrt_mwc_kernel_name(L.kernel));
	printf("%-26s %10s %10s %12s\n", "path", "ns/output", "GB/s",
	       "x PCG32");
	for (i = 0; i < nrows; i++)
		printf("%-26s %10.3f %10.2f %12.2f\n", rows[i].name, rows[i].ns,
		       4.0 / rows[i].ns, pcg_ns / rows[i].ns);
	printf("(x PCG32 = PCG32's ns/output divided by the row's: >1 is faster;"
	       " memory rows count 4 bytes as one output)\n");
	free(small);
	free(large);
	return 0;
}
