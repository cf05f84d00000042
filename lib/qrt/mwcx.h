/* SPDX-License-Identifier: MIT */
/*
 * qrt/mwcx.h - lag-1 multiply-with-carry with an output mixing step.
 *
 *   t = A*x + c,  x' = t mod 2^32,  c' = t div 2^32,  output x' XOR c'
 *
 * with A = 4294883355 (the multiplier of David Thomas's MWC64X) and base
 * 2^32. Like qrt_mwc it is z -> A*z mod P on z = c*2^32 + x, with the safe
 * prime P = A*2^32 - 1; every valid state (1 <= z <= P-1) has period exactly
 * (P-1)/2, about 2^63. The talk's generator (qrt/mwc.h) fails TestU01 Crush's
 * 3-dimensional birthday-spacings test; this one passes Crush. Why, and the
 * measurements, are in docs/mwc.md. Same API shape as qrt_mwc.
 *
 * State is caller-owned; nothing here touches a global.
 */
#ifndef QRT_MWCX_H
#define QRT_MWCX_H

#include "qrt/common.h"
#include "qrt/mwc.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The multiplier A. */
#define QRT_MWCX_A 4294883355u
/** P = A*2^32 - 1, prime, with (P - 1)/2 prime. */
#define QRT_MWCX_P UINT64_C(18446383549859758079)
/** The period (P - 1)/2 of every non-degenerate state. */
#define QRT_MWCX_PERIOD UINT64_C(9223191774929879039)

/** Generator state. Seed it with qrt_mwcx_seed() or qrt_mwcx_seed64(). */
typedef struct qrt_mwcx {
	uint32_t x; /**< low word of the state */
	uint32_t c; /**< carry, always < QRT_MWCX_A */
} qrt_mwcx;

/**
 * Sets the state to (x, c) exactly. Returns QRT_ERANGE if c >= QRT_MWCX_A
 * and QRT_EDEGENERATE for the fixed points (0, 0) and (2^32-1, A-1); the
 * state is then left unchanged.
 */
QRT_API int qrt_mwcx_seed(qrt_mwcx *g, uint32_t x, uint32_t c);

/**
 * Maps any 64-bit value to a valid state: s is mixed (SplitMix64 finalizer),
 * reduced to z = 1 + (mix(s) mod (P - 1)) and split into (x, c). Never fails.
 */
QRT_API void qrt_mwcx_seed64(qrt_mwcx *g, uint64_t s);

/** Portable C99 step (the reference the assembly path must equal). */
static inline uint32_t qrt_mwcx_next_portable(qrt_mwcx *g)
{
	/* t <= A*(2^32-1) + A-1 = P < 2^64: no overflow */
	uint64_t t = (uint64_t)QRT_MWCX_A * g->x + g->c;
	g->x = (uint32_t)t;
	g->c = (uint32_t)(t >> 32);
	return g->x ^ g->c;
}

#if (defined(__GNUC__) || defined(__clang__)) && \
	(defined(__i386__) || defined(__x86_64__)) && !defined(QRT_NO_ASM)
/** Defined when qrt_mwcx_next_asm() is compiled in. */
#define QRT_MWCX_HAVE_ASM 1
/** The talk's mul / add / adc sequence, then the xor of the two halves. */
static inline uint32_t qrt_mwcx_next_asm(qrt_mwcx *g)
{
	uint32_t lo = g->x, hi;
	__asm__("mull %[a]\n\t"
		"addl %[c], %%eax\n\t"
		"adcl $0, %%edx"
		: "+a"(lo), "=&d"(hi)
		: [a] "r"((uint32_t)QRT_MWCX_A), [c] "r"(g->c)
		: "cc");
	g->x = lo;
	g->c = hi;
	return lo ^ hi;
}
#endif

/** Next 32-bit output: the assembly step where compiled in, else portable C. */
static inline uint32_t qrt_mwcx_next(qrt_mwcx *g)
{
#ifdef QRT_MWCX_HAVE_ASM
	return qrt_mwcx_next_asm(g);
#else
	return qrt_mwcx_next_portable(g);
#endif
}

/** Out-of-line qrt_mwcx_next(). */
QRT_API uint32_t qrt_mwcx_u32(qrt_mwcx *g);

/** A double in [0, 1) with 53 random bits, as qrt_mwc_double(). */
QRT_API double qrt_mwcx_double(qrt_mwcx *g);

/** A float in [0, 1), never 1.0f: (u >> 8) * 2^-24 from one output. */
QRT_API float qrt_mwcx_float(qrt_mwcx *g);

/**
 * An unbiased integer in [0, n) (Lemire's multiply-and-reject). Returns
 * QRT_EINVAL for n = 0 (nothing is written and the state is unchanged).
 */
QRT_API int qrt_mwcx_bounded(qrt_mwcx *g, uint32_t n, uint32_t *out);

/** Advances the state by k steps in O(log k): z <- A^k * z mod P. */
QRT_API void qrt_mwcx_jump(qrt_mwcx *g, uint64_t k);

/** Number of streams qrt_mwcx_stream() can derive: 2^22. */
#define QRT_MWCX_STREAMS (UINT32_C(1) << 22)
/** Stream i starts 2^40 * i steps after its base. */
#define QRT_MWCX_STREAM_LOG2_SPACING 40

/**
 * Derives stream i of base: base jumped ahead by i * 2^40 steps, so streams
 * 0 .. 2^22-1 are disjoint for their first 2^40 outputs. Returns QRT_ERANGE
 * for i >= QRT_MWCX_STREAMS.
 */
QRT_API int qrt_mwcx_stream(qrt_mwcx *g, const qrt_mwcx *base, uint32_t i);

/* ---- multi-lane batch fill (the qrt_mwc kernels, enum qrt_mwc_kernel) --- */

/** Lane l starts 2^56 * l steps after the seed state. */
#define QRT_MWCX_LANE_LOG2_SPACING 56

/**
 * QRT_MWC_LANES independent qrt_mwcx generators filled in lockstep; out[32*r
 * + l] is lane l's r-th output, whatever the kernel.
 */
typedef struct qrt_mwcx_lanes {
	uint64_t z[QRT_MWC_LANES];
	int kernel; /**< the enum qrt_mwc_kernel in use */
} qrt_mwcx_lanes;

/**
 * Seeds the lanes from seed (lane l = seed jumped by l * 2^56) and selects a
 * kernel as qrt_mwc_lanes_init() does. Returns QRT_ENOTSUP for a kernel
 * this CPU or build cannot run and QRT_EINVAL for an unknown kernel.
 */
QRT_API int qrt_mwcx_lanes_init(qrt_mwcx_lanes *L, const qrt_mwcx *seed, int kernel);

/** Writes n outputs of the row-major sequence, as qrt_mwc_lanes_fill(). */
QRT_API void qrt_mwcx_lanes_fill(qrt_mwcx_lanes *L, uint32_t *out, size_t n);

/** Lane l's state as a scalar generator. QRT_EINVAL for l >= QRT_MWC_LANES. */
QRT_API int qrt_mwcx_lanes_get(const qrt_mwcx_lanes *L, unsigned l, qrt_mwcx *g);

/** (u * v) mod QRT_MWCX_P for u, v < QRT_MWCX_P, in portable C99. */
QRT_API uint64_t qrt_mwcx_mulmod(uint64_t u, uint64_t v);

#ifdef __cplusplus
}
#endif

#endif /* QRT_MWCX_H */
