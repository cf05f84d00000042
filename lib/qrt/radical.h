/* SPDX-License-Identifier: MIT */
/*
 * qrt/radical.h - radical inverse phi_b(i) in every prime base up to the
 * 1024th prime (8161), for every 64-bit index, in double and float, plain
 * and scrambled (slides 10 and 36 of the talk).
 *
 * phi_b(i) reflects the base-b digits of i about the radix point:
 * i = sum d_j b^j gives phi_b(i) = sum d_j b^-(j+1).
 *
 * Numeric contract (every function here, every index, both precisions):
 *  - the result is the exact rational value rounded to nearest (ties to
 *    even) in the target precision, so it is the same on every platform and
 *    FPU (integer arithmetic, plus one IEEE division of two exact integers
 *    where FLT_EVAL_METHOD is 0 and that division is correctly rounded);
 *  - a value that rounds to 1.0 is returned as the largest number below 1
 *    (QRT_ONE_MINUS_EPS / QRT_ONE_MINUS_EPS_F): the result is always in
 *    [0, 1), never 1.0.
 *  - bases are addressed by prime index k: base qrt_prime(k), k = 0 is base
 *    2. A k >= QRT_RADICAL_NPRIMES returns NaN (never a number in [0,1)).
 * Nothing here allocates or touches a global; all calls are re-entrant.
 */
#ifndef QRT_RADICAL_H
#define QRT_RADICAL_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Number of supported prime bases: 2, 3, 5, ..., 8161. */
#define QRT_RADICAL_NPRIMES 1024
/** The largest supported base, the 1024th prime. */
#define QRT_RADICAL_MAX_BASE 8161
/** The largest double below 1, 1 - 2^-53. */
#define QRT_ONE_MINUS_EPS 0x1.fffffffffffffp-1
/** The largest float below 1, 1 - 2^-24. */
#define QRT_ONE_MINUS_EPS_F 0x1.fffffep-1f

/** The k-th prime (k = 0 gives 2) for k < QRT_RADICAL_NPRIMES, else 0. */
QRT_API uint32_t qrt_prime(unsigned k);

/** The index k of a supported prime base, or QRT_EINVAL for any other b. */
QRT_API int qrt_prime_index(uint32_t base);

/**
 * Number of base-b digits a 64-bit index can have: the digit count of
 * 2^64 - 1 in base qrt_prime(k); 0 for k out of range. Scrambled inverses
 * scramble exactly this many digits.
 */
QRT_API unsigned qrt_radical_digits(unsigned k);

/**
 * phi_b(i) for b = qrt_prime(k), rounded to nearest double, in [0, 1).
 * Base 2 by bit reversal; other bases several digits at a time through
 * precomputed digit tables. NaN when k >= QRT_RADICAL_NPRIMES.
 */
QRT_API double qrt_radical_inverse(unsigned k, uint64_t i);

/** As qrt_radical_inverse(), rounded to nearest float (once, not via double). */
QRT_API float qrt_radical_inverse_f(unsigned k, uint64_t i);

/** Reverses the 64 bits of x (bit 0 becomes bit 63). */
static inline uint64_t qrt_bitrev64(uint64_t x)
{
	x = ((x >> 1) & UINT64_C(0x5555555555555555)) | ((x & UINT64_C(0x5555555555555555)) << 1);
	x = ((x >> 2) & UINT64_C(0x3333333333333333)) | ((x & UINT64_C(0x3333333333333333)) << 2);
	x = ((x >> 4) & UINT64_C(0x0f0f0f0f0f0f0f0f)) | ((x & UINT64_C(0x0f0f0f0f0f0f0f0f)) << 4);
	x = ((x >> 8) & UINT64_C(0x00ff00ff00ff00ff)) | ((x & UINT64_C(0x00ff00ff00ff00ff)) << 8);
	x = ((x >> 16) & UINT64_C(0x0000ffff0000ffff)) | ((x & UINT64_C(0x0000ffff0000ffff)) << 16);
	return (x >> 32) | (x << 32);
}

/**
 * phi_2(i) as a float, inline: the same value as qrt_radical_inverse_f(0, i).
 * The reversed bits r give phi = r / 2^64 exactly; it is rounded to 24 bits
 * by integer arithmetic (ties to even), then scaled by an exact power of two.
 * i = 2^32 - 1 (r = 0xffffffff00000000) rounds up to 1.0 and is clamped.
 */
static inline float qrt_radical_inverse2_f(uint64_t i)
{
	union { uint32_t u; float f; } scale;
	uint64_t r = qrt_bitrev64(i), m, rest, half;
	unsigned L = 0, sh;
	float v;
	if (r == 0)
		return 0.0f;
#if defined(__GNUC__) || defined(__clang__)
	L = 64u - (unsigned)__builtin_clzll(r);
#else
	for (m = r; m; m >>= 1)
		L++;
#endif
	if (L <= 24) {
		scale.u = (uint32_t)(127 - 64) << 23; /* 2^-64 */
		return (float)(uint32_t)r * scale.f;
	}
	sh = L - 24;
	m = r >> sh;
	rest = r & ((UINT64_C(1) << sh) - 1);
	half = UINT64_C(1) << (sh - 1);
	m += (rest > half || (rest == half && (m & 1))) ? 1u : 0u;
	scale.u = (uint32_t)(127 + sh - 64) << 23; /* 2^(sh-64) */
	v = (float)(uint32_t)m * scale.f;
	return v < 1.0f ? v : QRT_ONE_MINUS_EPS_F;
}

/** Scrambling of the digits of a radical inverse. */
enum qrt_scramble {
	QRT_SCRAMBLE_NONE = 0,    /**< plain phi_b(i) */
	/**
	 * Random digit permutations: digit position j (0 = the first digit
	 * after the radix point) gets its own pseudo-random permutation pi_j of
	 * {0..b-1}, derived from (seed, b, j). Applied to all
	 * qrt_radical_digits(k) digit positions, so the zero digits above i's
	 * top digit are permuted too.
	 */
	QRT_SCRAMBLE_PERMUTE = 1,
	/**
	 * Nested (Owen) scrambling: digit j is permuted by a permutation that
	 * depends on (seed, b, j) and on the j digits before it, d_0..d_{j-1}
	 * (a hash of them, so no tree is stored). Each node's permutation is a
	 * random affine map d -> (a d + c) mod b, a != 0; in base 2 this is
	 * exactly Owen's scrambling (each node flips or not).
	 */
	QRT_SCRAMBLE_OWEN = 2
};

/**
 * The scrambled radical inverse: sum over j < qrt_radical_digits(k) of
 * pi_j(d_j) b^-(j+1), rounded to nearest double and kept below 1 as above.
 * QRT_SCRAMBLE_NONE gives qrt_radical_inverse(k, i). NaN for k out of range
 * or an unknown scramble.
 */
QRT_API double qrt_radical_inverse_scrambled(unsigned k, uint64_t i, int scramble,
					      uint64_t seed);

/** As qrt_radical_inverse_scrambled(), rounded to nearest float. */
QRT_API float qrt_radical_inverse_scrambled_f(unsigned k, uint64_t i, int scramble,
					       uint64_t seed);

/**
 * The reference: phi_b(i) (or the scrambled sum) by a plain digit loop in
 * exact integer arithmetic and one long division; slow. Exposed so tests and
 * benchmarks can compare the fast paths with it. Same contract and NaN cases.
 */
QRT_API double qrt_radical_inverse_exact(unsigned k, uint64_t i, int scramble,
					 uint64_t seed);
/** Float version of qrt_radical_inverse_exact(). */
QRT_API float qrt_radical_inverse_exact_f(unsigned k, uint64_t i, int scramble,
					  uint64_t seed);

#ifdef __cplusplus
}
#endif

#endif /* QRT_RADICAL_H */
