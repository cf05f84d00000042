/* SPDX-License-Identifier: MIT */
/* Private helpers of the renderer sampler (lib/sampling/sampler*.c). */
#ifndef QRTI_SAMPLER_H
#define QRTI_SAMPLER_H

#include <stdint.h>

#include "qrt/sampler.h"
#include "qrti_sampling.h"

/* ---- bit tricks ------------------------------------------------------------ */

#if defined(__has_builtin)
#if __has_builtin(__builtin_bitreverse32)
#define QRTI_HAVE_BITREVERSE32 1
#endif
#endif

static inline uint32_t qrti_bitrev32(uint32_t x)
{
#ifdef QRTI_HAVE_BITREVERSE32
	return __builtin_bitreverse32(x);
#endif
#if defined(__GNUC__) || defined(__clang__)
	x = __builtin_bswap32(x);
#else
	x = (x >> 16) | (x << 16);
	x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
/* Halton internals, shared with the tests: the chunk shape of base b (B =
 * b^k <= 4096 digits at a time, C chunks), the key of a sampler's digit
 * permutations, and the permutation of digit position j. */
void qrti_halton_shape(uint32_t b, uint32_t *B, unsigned *k, unsigned *C);
uint64_t qrti_halton_key(const qrt_sampler *s);
void qrti_halton_digit_perm(uint64_t key, uint32_t b, unsigned j, uint16_t *perm);

#endif
	x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
	x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
	x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
	return x;
}

/* Reverses the bits of both 32-bit halves of x at once and swaps the halves:
 * returns (rev(lo) << 32) | rev(hi), for half the cost of two qrti_bitrev32. */
static inline uint64_t qrti_bitrev32x2(uint64_t x)
{
	x = ((x >> 1) & UINT64_C(0x5555555555555555)) | ((x & UINT64_C(0x5555555555555555)) << 1);
	x = ((x >> 2) & UINT64_C(0x3333333333333333)) | ((x & UINT64_C(0x3333333333333333)) << 2);
	x = ((x >> 4) & UINT64_C(0x0f0f0f0f0f0f0f0f)) | ((x & UINT64_C(0x0f0f0f0f0f0f0f0f)) << 4);
#if defined(__GNUC__) || defined(__clang__)
	return __builtin_bswap64(x);
#else
	x = ((x >> 8) & UINT64_C(0x00ff00ff00ff00ff)) | ((x & UINT64_C(0x00ff00ff00ff00ff)) << 8);
	x = ((x >> 16) & UINT64_C(0x0000ffff0000ffff)) | ((x & UINT64_C(0x0000ffff0000ffff)) << 16);
	return (x >> 32) | (x << 32);
#endif
}

/* Bit t of x moves to bit 2t. */
static inline uint64_t qrti_spread32(uint32_t x)
{
	uint64_t v = x;
	v = (v | (v << 16)) & UINT64_C(0x0000ffff0000ffff);
	v = (v | (v << 8)) & UINT64_C(0x00ff00ff00ff00ff);
	v = (v | (v << 4)) & UINT64_C(0x0f0f0f0f0f0f0f0f);
	v = (v | (v << 2)) & UINT64_C(0x3333333333333333);
	v = (v | (v << 1)) & UINT64_C(0x5555555555555555);
	return v;
}

/* ---- fast hash-based Owen scrambling ----------------------------------------- */

/*
 * A Laine-Karras style permutation of 32-bit words in which output bit k
 * depends only on input bits 0..k: every step is x += c, x *= odd, or
 * x ^= x * even, and each carries information only upward. Applied to the
 * bit-reversed value, that is a nested (Owen) scramble: bit k from the top
 * is flipped by a function of the seed and the bits above it. Steps and
 * constants are Vegdahl's ("Building a Better LK Hash", psychopath.io,
 * 2021), which mix better than Laine and Karras' and Burley's originals
 * (Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020).
 * The flips are a fixed function of (seed, higher bits), not independent
 * coins: a fast approximation of Owen's random scramble, but exactly a
 * nested one, so it keeps every (t,m,s)-net property of what it scrambles.
 */
static inline uint32_t qrti_lk32(uint32_t x, uint32_t seed)
{
	x ^= x * 0x3d20adeau;
	x += seed;
	x *= (seed >> 16) | 1u;
	x ^= x * 0x05526c56u;
	x ^= x * 0x53a22864u;
	return x;
}

/* The nested scramble of a 32-bit fraction (bit 31 is its first digit). */
static inline uint32_t qrti_owen32(uint32_t v, uint32_t seed)
{
	return qrti_bitrev32(qrti_lk32(qrti_bitrev32(v), seed));
}

/* A 32-bit hash of a 64-bit key (the SplitMix64 finalizer, top half). */
static inline uint32_t qrti_seed32(uint64_t k)
{
	return (uint32_t)(qrti_splitmix64_mix(k) >> 32);
}

/* Rev-domain Sobol' dimension 1: the Joe-Kuo dimension with polynomial
 * x + 1 has the Pascal matrix mod 2 as generator, whose column j holds the
 * bits t with t a submask of j (Lucas), so the reversed value's bit t is
 * the parity of the set index bits j that are supermasks of t: a superset
 * transform over the 5-bit bit positions, five shift-xor steps. */
static inline uint32_t qrti_sobol1_rev(uint32_t s)
{
	s ^= (s >> 1) & 0x55555555u;
	s ^= (s >> 2) & 0x33333333u;
	s ^= (s >> 4) & 0x0f0f0f0fu;
	s ^= (s >> 8) & 0x00ff00ffu;
	s ^= (s >> 16) & 0x0000ffffu;
	return s;
}

/* ---- exact integer helpers ------------------------------------------------------ */

/*
 * Division of a 32-bit n by a fixed d >= 1 with a precomputed M =
 * floor((2^64 - 1) / d) + 1 (Lemire, Kaser and Kurz, "Faster remainder by
 * direct computation", 2019): floor(n / d) = floor(M n / 2^64) for every
 * n, d < 2^32. The 96-bit product is formed from two 32x32 products so the
 * code stays C99 and exact on 32-bit targets. d = 1 needs M = 2^64: use
 * qrti_fastdiv_m() and qrti_fastdiv(), which special-case it with M = 0.
 */
static inline uint64_t qrti_fastdiv_m(uint32_t d)
{
	return d <= 1 ? 0 : UINT64_C(0xffffffffffffffff) / d + 1;
}

static inline uint32_t qrti_fastdiv(uint32_t n, uint64_t M)
{
	uint64_t hi;
	if (M == 0)
		return n;
	hi = (M >> 32) * n + (((M & 0xffffffffu) * n) >> 32);
	return (uint32_t)(hi >> 32);
}

/*
 * A point of stratum j of n (j < n <= 2^32) at offset u / 2^32 inside it,
 * as a 32-bit fraction v with j/n <= v/2^32 < (j+1)/n exactly: the floor of
 * (j + u/2^32)/n in units of 2^-32, raised to the smallest fraction >= j/n
 * when the floor fell below it.
 */
static inline uint32_t qrti_stratum32(uint32_t j, uint64_t n, unsigned log2n, uint32_t u)
{
	uint64_t t, q;
	if ((n & (n - 1)) == 0) {
		if (log2n == 0)
			return u;
		if (log2n >= 32)
			return j;
		return (j << (32 - log2n)) | (u >> log2n);
	}
	t = ((uint64_t)j << 32) | u;
	q = t / n;
	if (q * n < ((uint64_t)j << 32))
		q++;
	return (uint32_t)q;
}

/*
 * A pseudo-random permutation of [0, n), n <= 2^32, chosen by key: a
 * bijective hash on the w = ceil(log2 n) low bits, walked until it falls
 * below n (it terminates because the hash permutes [0, 2^w) and x < n).
 * The rounds follow the shape of Kensler's permute() ("Correlated
 * Multi-Jittered Sampling", Pixar TM 13-01, 2013), whose odd multipliers
 * 0xe170893d, 0x0929eb3f and 0x6935fa69 they reuse: xor or add a key word,
 * multiply by an odd number, xor-shift, all masked to w bits, each step a
 * bijection of [0, 2^w).
 */
static inline uint32_t qrti_permute32(uint32_t x, uint64_t n, unsigned w, uint64_t key)
{
	uint32_t mask = w >= 32 ? 0xffffffffu : (UINT32_C(1) << w) - 1u;
	uint32_t k0 = (uint32_t)key, k1 = (uint32_t)(key >> 32) | 1u;
	unsigned s1 = (w + 1) / 2, s2 = (w + 2) / 3;
	if (n <= 1)
		return 0;
	do {
		/* the low w bits of a sum or product depend only on the low w
		 * bits of its inputs, so masking before each right shift is
		 * enough */
		x ^= k0;
		x *= 0xe170893du;
		x &= mask;
		x ^= x >> s1;
		x += k1;
		x *= k1 | 1u;
		x &= mask;
		x ^= x >> s2;
		x *= 0x0929eb3fu;
		x &= mask;
		x ^= x >> s1;
		x += k0 >> 7;
		x *= 0x6935fa69u;
		x &= mask;
		x ^= x >> s2;
	} while ((uint64_t)x >= n);
	return x;
}

/* ---- per-technique entry points (sampler_*.c) ------------------------------------ */

/* Each technique: scratch bytes, init (tables), start, get. get writes the
 * effect's values (size 1 or 2) for effect handle e of the sampler. */
struct qrti_tech {
	int (*scratch)(const qrt_sampler *s, size_t *bytes);
	int (*init)(qrt_sampler *s, void *scratch, size_t bytes);
	void (*start)(const qrt_sampler *s, qrt_sample *st);
	void (*get)(const qrt_sample *st, int e, uint32_t out[2]);
};

/* Halton internals, shared with the tests: the chunk shape of base b (B =
 * b^k <= 4096 digits at a time, C chunks), the key of a sampler's digit
 * permutations, and the permutation of digit position j. */
void qrti_halton_shape(uint32_t b, uint32_t *B, unsigned *k, unsigned *C);
uint64_t qrti_halton_key(const qrt_sampler *s);
void qrti_halton_digit_perm(uint64_t key, uint32_t b, unsigned j, uint16_t *perm);

#endif
