/* SPDX-License-Identifier: MIT */
/* Private helpers shared by the sampling modules (not installed). */
#ifndef QRTI_SAMPLING_H
#define QRTI_SAMPLING_H

#include <stdint.h>

/* The SplitMix64 finalizer alone: a 64-bit bijection, 0 maps to 0 (compare
 * qrti_splitmix64 in rng/qrti_mwc.h, a whole SplitMix64 output step). */
static inline uint64_t qrti_splitmix64_mix(uint64_t z)
{
	z ^= z >> 30;
	z *= UINT64_C(0xbf58476d1ce4e5b9);
	z ^= z >> 27;
	z *= UINT64_C(0x94d049bb133111eb);
	z ^= z >> 31;
	return z;
}

/* A hash of two words (order matters). */
static inline uint64_t qrti_hash2(uint64_t a, uint64_t b)
{
	return qrti_splitmix64_mix(a ^ qrti_splitmix64_mix(b + UINT64_C(0x9e3779b97f4a7c15)));
}

/*
 * A pseudo-random permutation of [0, n) chosen by key (n >= 1): a bijective
 * hash on w-bit words, w = bits of n - 1, applied until the value falls
 * below n (cycle walking; it terminates because the hash permutes [0, 2^w)
 * and x starts below n).
 */
static inline uint32_t qrti_permute(uint32_t x, uint32_t n, uint64_t key)
{
	uint32_t mask = n - 1, k0 = (uint32_t)key, k1 = (uint32_t)(key >> 32);
	unsigned w;
	if (n <= 1)
		return 0;
	mask |= mask >> 1;
	mask |= mask >> 2;
	mask |= mask >> 4;
	mask |= mask >> 8;
	mask |= mask >> 16;
	w = 0;
	while ((mask >> w) != 0)
		w++;
	do {
		int r;
		for (r = 0; r < 3; r++) {
			x = (x + (r ? k1 : k0)) & mask;
			x = (x * (UINT32_C(0x2c1b3c6d) | 1u)) & mask;
			x ^= x >> ((w + 1) / 2);
			x = (x * (k0 | 1u)) & mask;
			x ^= x >> ((w + 2) / 3);
		}
	} while (x >= n);
	return x;
}

/* Bit length of a 64-bit value (0 for 0). */
static inline unsigned qrti_bitlen64(uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
	return x ? 64u - (unsigned)__builtin_clzll(x) : 0u;
#else
	unsigned n = 0;
	while (x) {
		x >>= 1;
		n++;
	}
	return n;
#endif
}

/* A non-negative integer m <= 2^53 times 2^-s, s <= 192: exact. */
double qrti_ldexp_neg(uint64_t m, unsigned s);

/*
 * Rounds the 128-bit fixed-point fraction (hi, lo) / 2^128 to nearest
 * (ties to even) with p significant bits (p = 53 or 24); sticky ORs in
 * further nonzero bits below lo. Returns the mantissa (<= 2^p) and sets
 * *shift so that the value is m * 2^(*shift - 128). Canonical: a mantissa
 * that rounds up to 2^p is returned as 2^(p-1) with shift + 1.
 */
uint64_t qrti_round128(uint64_t hi, uint64_t lo, int sticky, unsigned p, int *shift);

/* The double m * 2^(shift-128) of qrti_round128(), clamped below 1. */
double qrti_fix_to_double(uint64_t m, int shift);
float qrti_fix_to_float(uint64_t m, int shift);

/*
 * floor(num * 2^64 / den) for num < den, as 64 bits, and whether the
 * remainder is nonzero. den < 2^64.
 */
uint64_t qrti_divfrac64(uint64_t num, uint64_t den, int *inexact);

/* num/den for num < den rounded to nearest double, below 1. */
double qrti_ratio_double(uint64_t num, uint64_t den);

#endif
