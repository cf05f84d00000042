/* SPDX-License-Identifier: MIT */
/*
 * qrt/sequences.h - low-discrepancy sequences in any dimension: Halton,
 * Hammersley (slide 10), Sobol' with Owen scrambling, and progressive
 * multi-jittered (0,2) sequences (PMJ02).
 *
 * Halton, Hammersley and Sobol' are index-addressable: coordinate d of point
 * i costs the same whatever was computed before. Every coordinate is in
 * [0, 1), never 1.0. No allocation, no globals.
 */
#ifndef QRT_SEQUENCES_H
#define QRT_SEQUENCES_H

#include "qrt/common.h"
#include "qrt/radical.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most dimensions of a Halton point (one prime base each). */
#define QRT_HALTON_MAX_DIM QRT_RADICAL_NPRIMES
/** Most dimensions of a Hammersley point (i/N plus one base each). */
#define QRT_HAMMERSLEY_MAX_DIM (QRT_RADICAL_NPRIMES + 1)

/**
 * Halton point i: out[d] = phi_{p_d}(i), p_d = qrt_prime(d), d < dims,
 * scrambled as qrt_radical_inverse_scrambled() with seed + d as the seed of
 * dimension d. Returns QRT_EINVAL for dims = 0 or above QRT_HALTON_MAX_DIM
 * or an unknown scramble (out untouched).
 */
QRT_API int qrt_halton(uint64_t i, unsigned dims, int scramble, uint64_t seed,
		       double *out);

/**
 * Hammersley point i of an n-point set: out[0] = i/n, out[d] =
 * phi_{p_{d-1}}(i) for 1 <= d < dims (scrambled like qrt_halton()).
 * i/n is the correctly rounded quotient (integer arithmetic), below 1.
 * Returns QRT_EINVAL for n = 0, i >= n, dims = 0 or above
 * QRT_HAMMERSLEY_MAX_DIM, or an unknown scramble.
 */
QRT_API int qrt_hammersley(uint64_t i, uint64_t n, unsigned dims, int scramble,
			   uint64_t seed, double *out);

/** Dimensions of the built-in Sobol' direction numbers. */
#define QRT_SOBOL_MAX_DIM 1024
/** Sobol' indices are 32-bit: i < 2^32. */
#define QRT_SOBOL_MAX_INDEX UINT64_C(0xffffffff)

/**
 * The unscrambled Sobol' coordinate d of point i as a 32-bit fraction
 * (value / 2^32): the xor of the direction numbers v_{d,j} for the set bits
 * j of i (no Gray code, so index-addressable). Dimension 0 is the van der
 * Corput sequence; dimensions 1.. use the Joe-Kuo new-joe-kuo-6.21201
 * direction numbers. Returns QRT_EINVAL for d >= QRT_SOBOL_MAX_DIM and
 * QRT_ERANGE for i > QRT_SOBOL_MAX_INDEX.
 */
QRT_API int qrt_sobol_u32(uint64_t i, unsigned d, uint32_t *out);

/**
 * Consecutive Sobol' points, fast: out[k * dims + t] = the qrt_sobol_u32()
 * value of coordinate d0 + t of point i0 + k, for k < n, t < dims. The
 * first point is computed directly, each next one from the last with one
 * xor per coordinate (from i - 1 to i the index bits 0..c flip, c = the
 * trailing zeros of i, so the value changes by the xor of the direction
 * numbers 0..c, tabulated per call), so the cost per coordinate is a load
 * and an xor. Index-addressable like qrt_sobol_u32(): the values do not
 * depend on i0 or n. Returns QRT_EINVAL for out = NULL with n > 0, dims = 0
 * or d0 + dims > QRT_SOBOL_MAX_DIM, and QRT_ERANGE when i0 + n - 1 exceeds
 * QRT_SOBOL_MAX_INDEX (out untouched). n = 0 writes nothing.
 */
QRT_API int qrt_sobol_fill_u32(uint64_t i0, size_t n, unsigned d0, unsigned dims,
			       uint32_t *out);

/**
 * Sobol' coordinate d of point i in [0, 1): QRT_SCRAMBLE_NONE, or
 * QRT_SCRAMBLE_OWEN (nested scrambling of the 32 bits, each bit flipped by a
 * hash of (seed, d, bit position, the bits above it)). QRT_SCRAMBLE_PERMUTE
 * is a random digital shift (xor with a hash of (seed, d)). The 32-bit
 * value v gives v / 2^32 exactly. NaN for d, i out of range or an unknown
 * scramble.
 */
QRT_API double qrt_sobol(uint64_t i, unsigned d, int scramble, uint64_t seed);

/**
 * Fast hash-based nested (Owen) scrambling of a 32-bit fraction v (v / 2^32;
 * bit 31 is its first binary digit): digit t is flipped by a function of
 * (seed, the t digits above it), so fractions that share their first t
 * digits keep sharing them and every (t,m,s)-net stays one. Laine-Karras
 * style (Burley, "Practical Hash-based Owen Scrambling", JCGT 2020): the
 * bits are reversed, put through a few multiply/xor/add steps that only
 * carry upward (Vegdahl's constants), and reversed back; about 25
 * operations. The flips are a fixed function of the seed and the higher
 * digits, not independent fair coins as in Owen's definition: use
 * QRT_SCRAMBLE_OWEN (qrt_sobol(), qrt_radical_inverse_scrambled()) for the
 * exact per-digit scramble. seed: any value.
 */
QRT_API uint32_t qrt_owen_fast_u32(uint32_t v, uint64_t seed);

/**
 * Sobol' dimensions 0 and 1 of point i (a (0,2)-sequence: every aligned block
 * of 2^m points is a (0,m,2)-net), each scrambled with qrt_owen_fast_u32()
 * under its own seed derived from seed: out[0], out[1] are 32-bit fractions.
 * Every power-of-two prefix (and aligned block) stays a (0,m,2)-net. About 20
 * times faster than qrt_sobol(i, 0 and 1, QRT_SCRAMBLE_OWEN, seed) (`make
 * bench`). Returns QRT_EINVAL for out = NULL, QRT_ERANGE for
 * i > QRT_SOBOL_MAX_INDEX.
 */
QRT_API int qrt_sobol_owen2d_u32(uint64_t i, uint64_t seed, uint32_t out[2]);

/** Most points qrt_pmj02() generates (2^16): generation costs about O(N^2). */
#define QRT_PMJ02_MAX_POINTS (UINT32_C(1) << 16)

/**
 * Bytes of scratch qrt_pmj02() needs for n points (0 for n out of range);
 * any alignment (the size includes the slack to align it).
 */
QRT_API size_t qrt_pmj02_scratch_size(size_t n);

/**
 * The first n points of a progressive multi-jittered (0,2) sequence
 * (Christensen, Kensler, Kilpatrick, EGSR 2018) written as xy[2i], xy[2i+1]:
 * every prefix of 2^m points is a (0,m,2)-net in base 2 (one point in every
 * elementary interval of area 2^-m) and every prefix of 4^m points is also
 * jittered on the 2^m x 2^m grid. Points are random within their strata
 * (seeded MWC), coordinates multiples of 2^-32. Not index-addressable: the
 * sequence is built in order, so sample i needs the i before it.
 * Returns QRT_EINVAL for n = 0 or n > QRT_PMJ02_MAX_POINTS and QRT_ENOSPC for
 * too little scratch.
 */
QRT_API int qrt_pmj02(double *xy, size_t n, uint64_t seed, void *scratch,
		      size_t scratch_bytes);

#ifdef __cplusplus
}
#endif

#endif /* QRT_SEQUENCES_H */
