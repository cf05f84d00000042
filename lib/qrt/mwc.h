/* SPDX-License-Identifier: MIT */
/*
 * qrt/mwc.h - lag-1 multiply-with-carry generator (slides 5-6 of the talk).
 *
 *   t = a*x + c,  x' = t mod 2^32,  c' = t div 2^32,  output x'
 *
 * with a = 1965537969 and base b = 2^32. The pair (x, c) is equivalent to the
 * single number z = c*2^32 + x, and one step is z' = a*z mod p with the prime
 * p = a*2^32 - 1 (because 2^32 * a = p + 1). Valid states are 1 <= z <= p - 1;
 * z = 0 and z = p, i.e. (0, 0) and (2^32-1, a-1), are fixed points. The period
 * of every valid state is exactly (p - 1)/2 (about 2^61.87): see docs/mwc.md.
 *
 * State is caller-owned; nothing here touches a global.
 */
#ifndef QRT_MWC_H
#define QRT_MWC_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The multiplier a of the talk's generator. */
#define QRT_MWC_A 1965537969u
/** p = a*2^32 - 1, prime; the generator is z -> a*z mod p. */
#define QRT_MWC_P UINT64_C(8441921295901261823)
/** The period (p - 1)/2 of every non-degenerate state; also prime. */
#define QRT_MWC_PERIOD UINT64_C(4220960647950630911)

/** Generator state. Seed it with qrt_mwc_seed() or qrt_mwc_seed64(). */
typedef struct qrt_mwc {
	uint32_t x; /**< last output */
	uint32_t c; /**< carry, always < QRT_MWC_A */
} qrt_mwc;

/** A static initializer for a valid state (the state qrt_mwc_seed64(g, 0) gives). */
#define QRT_MWC_INITIALIZER { UINT32_C(2065550770), UINT32_C(1828253064) }

/**
 * Sets the state to (x, c) exactly. Returns QRT_ERANGE if c >= QRT_MWC_A and
 * QRT_EDEGENERATE for the fixed points (0, 0) and (2^32-1, a-1); the state is
 * then left unchanged. An explicit state is never silently altered.
 */
QRT_API int qrt_mwc_seed(qrt_mwc *g, uint32_t x, uint32_t c);

/**
 * Maps any 64-bit value to a valid state: s is mixed (SplitMix64 finalizer),
 * reduced to z = 1 + (mix(s) mod (p - 1)) and split into (x, c). Never fails.
 */
QRT_API void qrt_mwc_seed64(qrt_mwc *g, uint64_t s);

/** Portable C99 step (the reference every other path must equal). */
static inline uint32_t qrt_mwc_next_portable(qrt_mwc *g)
{
	uint64_t t = (uint64_t)QRT_MWC_A * g->x + g->c;
	g->x = (uint32_t)t;
	g->c = (uint32_t)(t >> 32);
	return g->x;
}

#if (defined(__GNUC__) || defined(__clang__)) && \
	(defined(__i386__) || defined(__x86_64__)) && !defined(QRT_NO_ASM)
/** Defined when the x86 assembly step qrt_mwc_next_asm() is compiled in. */
#define QRT_MWC_HAVE_ASM 1
/**
 * The talk's instruction sequence: mul (edx:eax = a*x), add eax, c;
 * adc edx, 0. The same 32-bit sequence serves i386 and x86-64.
 */
static inline uint32_t qrt_mwc_next_asm(qrt_mwc *g)
{
	uint32_t lo = g->x, hi;
	__asm__("mull %[a]\n\t"
		"addl %[c], %%eax\n\t"
		"adcl $0, %%edx"
		: "+a"(lo), "=&d"(hi)
		: [a] "r"((uint32_t)QRT_MWC_A), [c] "r"(g->c)
		: "cc");
	g->x = lo;
	g->c = hi;
	return lo;
}
#endif

/** Next 32-bit output: the assembly step where compiled in, else portable C. */
static inline uint32_t qrt_mwc_next(qrt_mwc *g)
{
#ifdef QRT_MWC_HAVE_ASM
	return qrt_mwc_next_asm(g);
#else
	return qrt_mwc_next_portable(g);
#endif
}

/** Out-of-line qrt_mwc_next(), for callers that want a function pointer. */
QRT_API uint32_t qrt_mwc_u32(qrt_mwc *g);

/**
 * A double in [0, 1) with 53 random bits: two outputs u, v give
 * ((u >> 5) * 2^26 + (v >> 6)) * 2^-53.
 */
QRT_API double qrt_mwc_double(qrt_mwc *g);

/** A float in [0, 1), never 1.0f: (u >> 8) * 2^-24 from one output. */
QRT_API float qrt_mwc_float(qrt_mwc *g);

/**
 * An unbiased integer in [0, n) (Lemire's multiply-and-reject). Returns
 * QRT_EINVAL for n = 0 (nothing is written and the state is unchanged).
 */
QRT_API int qrt_mwc_bounded(qrt_mwc *g, uint32_t n, uint32_t *out);

/**
 * Advances the state by k steps in O(log k): z <- a^k * z mod p. After the
 * jump, qrt_mwc_next() returns what it would have returned after k calls.
 */
QRT_API void qrt_mwc_jump(qrt_mwc *g, uint64_t k);

/** Number of streams qrt_mwc_stream() can derive: 2^21. */
#define QRT_MWC_STREAMS (UINT32_C(1) << 21)
/** Spacing of derived streams: stream i starts 2^40 * i steps after base. */
#define QRT_MWC_STREAM_LOG2_SPACING 40

/**
 * Derives stream i of base: base jumped ahead by i * 2^40 steps, so streams
 * 0 .. 2^21-1 are disjoint for their first 2^40 outputs. Returns QRT_ERANGE
 * for i >= QRT_MWC_STREAMS.
 */
QRT_API int qrt_mwc_stream(qrt_mwc *g, const qrt_mwc *base, uint32_t i);

/* ---- multi-lane batch fill ---------------------------------------------- */

/** Lanes in a qrt_mwc_lanes; fixed so every kernel yields the same output. */
#define QRT_MWC_LANES 32
/** Lane l starts 2^56 * l steps after the seed state (32 * 2^56 < period). */
#define QRT_MWC_LANE_LOG2_SPACING 56

/** Batch kernels. AUTO picks the fastest this CPU supports. */
enum qrt_mwc_kernel {
	QRT_MWC_KERNEL_AUTO = 0,
	QRT_MWC_KERNEL_PORTABLE = 1,
	QRT_MWC_KERNEL_SSE2 = 2,
	QRT_MWC_KERNEL_AVX2 = 3,
	QRT_MWC_KERNEL_AVX512 = 4
};

/**
 * QRT_MWC_LANES independent generators filled in lockstep. Each lane holds
 * z = c*2^32 + x. Output row r is the r-th output of lanes 0..31 in lane
 * order: out[32*r + l] is lane l's r-th output.
 */
typedef struct qrt_mwc_lanes {
	uint64_t z[QRT_MWC_LANES];
	int kernel; /**< the enum qrt_mwc_kernel in use */
} qrt_mwc_lanes;

/** Whether this build and CPU can run the kernel (1) or not (0). */
QRT_API int qrt_mwc_kernel_supported(int kernel);

/** The kernel's name: "portable", "sse2", "avx2", "avx512", "auto". */
QRT_API const char *qrt_mwc_kernel_name(int kernel);

/**
 * Seeds the lanes from seed (lane l = seed jumped by l * 2^56) and selects a
 * kernel. Returns QRT_ENOTSUP for a kernel this CPU or build cannot run and
 * QRT_EINVAL for an unknown kernel number.
 */
QRT_API int qrt_mwc_lanes_init(qrt_mwc_lanes *L, const qrt_mwc *seed, int kernel);

/** Outputs of at least this many bytes, aligned to the kernel's vector
 * width, are written with non-temporal (cache-bypassing) stores. */
#define QRT_MWC_LANES_STREAM_BYTES ((size_t)8 << 20)

/**
 * Writes n outputs: the first n values of the row-major sequence. A partial
 * last row still advances every lane, so the output depends only on the
 * total of whole and partial rows requested, never on the kernel. The SIMD
 * kernels write whole rows of at least QRT_MWC_LANES_STREAM_BYTES to an out
 * aligned to their vector width (16, 32, 64 bytes) with non-temporal stores:
 * fastest for buffers larger than the cache, but the data is then not left
 * in cache. The values are the same either way.
 */
QRT_API void qrt_mwc_lanes_fill(qrt_mwc_lanes *L, uint32_t *out, size_t n);

/**
 * Lane l's state as a scalar generator (for checks and hand-off). Returns
 * QRT_EINVAL for l >= QRT_MWC_LANES.
 */
QRT_API int qrt_mwc_lanes_get(const qrt_mwc_lanes *L, unsigned l, qrt_mwc *g);

/* ---- exact arithmetic modulo p (exposed for tests and tools) ------------ */

/** (u * v) mod QRT_MWC_P for u, v < QRT_MWC_P, in portable C99. */
QRT_API uint64_t qrt_mwc_mulmod(uint64_t u, uint64_t v);

/** (base^e) mod QRT_MWC_P, base < QRT_MWC_P. */
QRT_API uint64_t qrt_mwc_powmod(uint64_t base, uint64_t e);

#ifdef __cplusplus
}
#endif

#endif /* QRT_MWC_H */
