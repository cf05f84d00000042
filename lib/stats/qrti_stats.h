/* SPDX-License-Identifier: MIT */
/* Private helpers shared by lib/stats_*.c (not installed). */
#ifndef QRTI_STATS_H
#define QRTI_STATS_H

#include <float.h>
#include <stdint.h>

static inline int qrti_popcount64(uint64_t x)
{
#if defined(__GNUC__)
	return __builtin_popcountll(x);
#else
	x = x - ((x >> 1) & UINT64_C(0x5555555555555555));
	x = (x & UINT64_C(0x3333333333333333)) + ((x >> 2) & UINT64_C(0x3333333333333333));
	x = (x + (x >> 4)) & UINT64_C(0x0F0F0F0F0F0F0F0F);
	return (int)((x * UINT64_C(0x0101010101010101)) >> 56);
#endif
}

static inline uint32_t qrti_load_be32(const uint8_t *p)
{
	return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) |
	       ((uint32_t)p[2] << 8) | (uint32_t)p[3];
}

static inline uint64_t qrti_load_be64(const uint8_t *p)
{
	return ((uint64_t)qrti_load_be32(p) << 32) | qrti_load_be32(p + 4);
}

/* Forces a value to double precision where the compiler evaluates in wider
 * registers (x87, FLT_EVAL_METHOD 2): ent's results are reproduced bit for
 * bit only when every intermediate is rounded to double as on x86-64. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
static inline double qrti_dbl(double x)
{
	volatile double v = x;
	return v;
}
#else
#define qrti_dbl(x) (x)
#endif

/* qrt_sp90b_estimate() for an alphabet of kalph values (2 <= kalph <=
 * 2^bits): the predictors' bound P >= 1/kalph uses it, as NIST's tool uses
 * the number of distinct values it found (alph_size). qrt_sp90b_estimate()
 * is this with kalph = 2^bits. */
int qrti_sp90b_estimate(int est, const uint8_t *s, size_t n, unsigned bits,
			unsigned kalph, void *scratch, size_t scratch_size, double *h);

/* t-tuple and LRS from one suffix-array analysis of s (valid samples below
 * 2^bits; scratch of qrt_sp90b_scratch_size(QRT_SP90B_TTUPLE, n, bits)
 * bytes): each result as qrt_sp90b_estimate() gives it. */
int qrti_sp90b_tuples(const uint8_t *s, size_t n, unsigned bits, void *scratch,
		      double *h_tuple, int *rc_tuple, double *h_lrs, int *rc_lrs);

#endif
