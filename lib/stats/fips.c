/* SPDX-License-Identifier: MIT */
/* FIPS 140-2 block tests: see qrt/stats.h. */
#include <string.h>

#include "qrt/stats.h"
#include "qrti_stats.h"

/* The run counting is popcount-bound: on x86 a second copy compiled for the
 * POPCNT instruction is chosen at run time (CPUID bit 23 of ECX). */
#if (defined(__GNUC__) || defined(__clang__)) && \
	(defined(__i386__) || defined(__x86_64__)) && !defined(QRT_NO_SIMD)
#define HAVE_X86_POPCNT 1
#include "qrti_cpu.h"
#define KERNEL_INLINE static inline __attribute__((always_inline))
#else
#define KERNEL_INLINE static inline
#endif

#define NWORDS 313 /* 2500 bytes = 312 words of 64 bits + 32 bits */

/* Runs as bit masks: the block is a big-endian bit string in 64-bit words,
 * so the bit after position p is the next less significant one. For a colour
 * X (the block or its complement, zero beyond the end), start marks the first
 * bit of each run, and start & X<<1 & ... & X<<(k-1) the runs of length >= k. */
static inline uint64_t shl(const uint64_t *x, int j, int k)
{
	return (x[j] << k) | (x[j + 1] >> (64 - k));
}

KERNEL_INLINE void count_colour(const uint64_t *x, uint32_t ge[7], uint8_t *longrun)
{
	uint64_t prev = 0, a, b, c, d, e, any = 0;
	uint64_t nb = 0, nc = 0, nd = 0, na = 0;
	uint32_t n1 = 0, n2 = 0, n3 = 0, n4 = 0, n5 = 0, n6 = 0;
	int j;

	for (j = 0; j < NWORDS; j++) {
		uint64_t start = x[j] & ~((x[j] >> 1) | (prev << 63));
		uint64_t s1 = shl(x, j, 1);
		prev = x[j];
		n1 += (uint32_t)qrti_popcount64(start);
		start &= s1;
		n2 += (uint32_t)qrti_popcount64(start);
		start &= shl(x, j, 2);
		n3 += (uint32_t)qrti_popcount64(start);
		start &= shl(x, j, 3);
		n4 += (uint32_t)qrti_popcount64(start);
		start &= shl(x, j, 4);
		n5 += (uint32_t)qrti_popcount64(start);
		start &= shl(x, j, 5);
		n6 += (uint32_t)qrti_popcount64(start);
	}
	ge[1] = n1; ge[2] = n2; ge[3] = n3; ge[4] = n4; ge[5] = n5; ge[6] = n6;

	/* Long runs: positions starting 2, 4, 8, 16, 26 ones, by doubling. Each
	 * stage needs the next word's value of the stage before, so go backwards. */
	for (j = NWORDS - 1; j >= 0; j--) {
		uint64_t nx = x[j + 1];
		a = x[j] & ((x[j] << 1) | (nx >> 63));
		b = a & ((a << 2) | (na >> 62));
		c = b & ((b << 4) | (nb >> 60));
		d = c & ((c << 8) | (nc >> 56));
		e = d & ((d << 10) | (nd >> 54));
		any |= e;
		na = a; nb = b; nc = c; nd = d;
	}
	*longrun = any != 0;
}

KERNEL_INLINE void count_block(const uint8_t *block, qrt_fips_counts *c)
{
	uint64_t w[NWORDS + 1], z[NWORDS + 1];
	uint16_t hist[256];
	uint32_t ge[2][7], ones = 0;
	int i, j, b, len;
	unsigned last;

	for (j = 0; j < NWORDS - 1; j++) {
		w[j] = qrti_load_be64(block + 8 * j);
		z[j] = ~w[j];
		ones += (uint32_t)qrti_popcount64(w[j]);
	}
	w[NWORDS - 1] = (uint64_t)qrti_load_be32(block + 2496) << 32;
	z[NWORDS - 1] = ~w[NWORDS - 1] & UINT64_C(0xFFFFFFFF00000000);
	ones += (uint32_t)qrti_popcount64(w[NWORDS - 1]);
	w[NWORDS] = z[NWORDS] = 0;
	c->ones = ones;

	memset(hist, 0, sizeof hist);
	for (i = 0; i < QRT_FIPS_BLOCK_BYTES; i++)
		hist[block[i]]++;
	memset(c->poker, 0, sizeof c->poker);
	for (i = 0; i < 256; i++) {
		c->poker[i >> 4] += hist[i];
		c->poker[i & 15] += hist[i];
	}

	count_colour(z, ge[0], &c->longrun[0]);
	count_colour(w, ge[1], &c->longrun[1]);
	for (b = 0; b < 2; b++) {
		for (i = 1; i <= 5; i++)
			c->runs[b][i - 1] = ge[b][i] - ge[b][i + 1];
		c->runs[b][5] = ge[b][6];
	}

	c->first_bit = (uint8_t)(block[0] >> 7);
	last = block[QRT_FIPS_BLOCK_BYTES - 1];
	c->last_bit = (uint8_t)(last & 1);
	for (len = 1; len < 6 && ((last >> len) & 1) == (last & 1); len++)
		;
	c->last_run = (uint8_t)len;
}

static void count_generic(const uint8_t *block, qrt_fips_counts *c)
{
	count_block(block, c);
}

#ifdef HAVE_X86_POPCNT
__attribute__((target("popcnt")))
static void count_popcnt(const uint8_t *block, qrt_fips_counts *c)
{
	count_block(block, c);
}

static unsigned detect_kernel(void)
{
	return (qrti_cpu_features() & QRTI_CPU_POPCNT) != 0;
}
#else
static unsigned detect_kernel(void)
{
	return 0;
}
#endif

static void count_with(unsigned kernel, const uint8_t *block, qrt_fips_counts *c)
{
#ifdef HAVE_X86_POPCNT
	if (kernel) {
		count_popcnt(block, c);
		return;
	}
#endif
	(void)kernel;
	count_generic(block, c);
}

/* see qrt/stats.h */
void qrt_fips_count(const uint8_t *block, qrt_fips_counts *c)
{
	count_with(detect_kernel(), block, c);
}

static const uint16_t run_lo[6] = { 2315, 1114, 527, 240, 103, 103 };
static const uint16_t run_hi[6] = { 2685, 1386, 723, 384, 209, 209 };

static unsigned judge(const qrt_fips_counts *c, const uint32_t *poker,
		      uint32_t runs[2][6])
{
	uint32_t sq = 0;
	unsigned fail = 0;
	int b, k;

	if (c->ones <= 9725 || c->ones >= 10275)
		fail |= QRT_FIPS_MONOBIT;
	for (k = 0; k < 16; k++)
		sq += poker[k] * poker[k];
	/* X = 16/5000 * sq - 5000 in (2.16, 46.17) <=> sq in [1563176, 1576928] */
	if (sq < 1563176 || sq > 1576928)
		fail |= QRT_FIPS_POKER;
	for (b = 0; b < 2; b++)
		for (k = 0; k < 6; k++)
			if (runs[b][k] < run_lo[k] || runs[b][k] > run_hi[k])
				fail |= QRT_FIPS_RUNS;
	if (c->longrun[0] || c->longrun[1])
		fail |= QRT_FIPS_LONGRUN;
	return fail;
}

/* see qrt/stats.h */
unsigned qrt_fips_judge(const qrt_fips_counts *c)
{
	uint32_t runs[2][6];
	memcpy(runs, c->runs, sizeof runs);
	return judge(c, c->poker, runs);
}

/* see qrt/stats.h */
unsigned qrt_fips_judge_rngtest(const qrt_fips_counts *c, unsigned prev_bit)
{
	uint32_t runs[2][6], poker[16];
	int b, k;

	for (b = 0; b < 2; b++)
		for (k = 0; k < 6; k++)
			runs[1 - b][k] = c->runs[b][k];
	runs[1 - c->last_bit][c->last_run - 1]--;
	runs[c->last_bit][c->last_run - 1]++;
	memcpy(poker, c->poker, sizeof poker);
	if (c->first_bit != (prev_bit & 1)) {
		if (c->first_bit)
			runs[0][5]++;
		else
			poker[15]++;
	}
	return judge(c, poker, runs);
}

/* see qrt/stats.h */
void qrt_fips_init(qrt_fips *f, unsigned flags)
{
	memset(f, 0, sizeof *f);
	f->flags = flags & QRT_FIPS_RNGTEST;
	f->kernel = detect_kernel();
}

static void account(qrt_fips *f, unsigned fail)
{
	int i;
	f->blocks++;
	if (fail)
		f->failures++;
	else
		f->successes++;
	for (i = 0; i < QRT_FIPS_NTESTS; i++)
		if (fail & (1u << i))
			f->fail[i]++;
}

/* see qrt/stats.h */
unsigned qrt_fips_block(qrt_fips *f, const uint8_t *block)
{
	qrt_fips_counts c;
	unsigned fail = 0;
	int i;

	for (i = 0; i < QRT_FIPS_BLOCK_BYTES; i += 4) {
		uint32_t v = qrti_load_be32(block + i);
		if (f->have_last && v == f->last32)
			fail |= QRT_FIPS_CONTINUOUS;
		f->last32 = v;
		f->have_last = 1;
	}
	count_with(f->kernel, block, &c);
	if (f->flags & QRT_FIPS_RNGTEST)
		fail |= qrt_fips_judge_rngtest(&c, f->prev_bit);
	else
		fail |= qrt_fips_judge(&c);
	f->prev_bit = c.last_bit;
	account(f, fail);
	return fail;
}

/* see qrt/stats.h */
unsigned qrt_fips_update(qrt_fips *f, const void *data, size_t n)
{
	const uint8_t *p = data;
	unsigned fail = 0;

	if (n == 0) /* (NULL, 0) is an empty buffer */
		return 0;
	f->bytes += n;
	if ((f->flags & QRT_FIPS_RNGTEST) && f->boot_fill < 4) {
		while (n > 0 && f->boot_fill < 4) {
			f->boot[f->boot_fill++] = *p++;
			n--;
		}
		if (f->boot_fill == 4) {
			f->last32 = qrti_load_be32(f->boot);
			f->have_last = 1;
		}
	}
	if (f->fill > 0) {
		size_t take = QRT_FIPS_BLOCK_BYTES - f->fill;
		if (take > n)
			take = n;
		memcpy(f->buf + f->fill, p, take);
		f->fill += (uint32_t)take;
		p += take;
		n -= take;
		if (f->fill < QRT_FIPS_BLOCK_BYTES)
			return 0;
		fail |= qrt_fips_block(f, f->buf);
		f->fill = 0;
	}
	while (n >= QRT_FIPS_BLOCK_BYTES) {
		fail |= qrt_fips_block(f, p);
		p += QRT_FIPS_BLOCK_BYTES;
		n -= QRT_FIPS_BLOCK_BYTES;
	}
	memcpy(f->buf, p, n);
	f->fill = (uint32_t)n;
	return fail;
}

static const char *const fips_names[QRT_FIPS_NTESTS] = {
	"Monobit", "Poker", "Runs", "Long run", "Continuous run"
};

/* see qrt/stats.h */
const char *qrt_fips_test_name(int i)
{
	return i >= 0 && i < QRT_FIPS_NTESTS ? fips_names[i] : NULL;
}
