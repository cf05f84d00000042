/* SPDX-License-Identifier: MIT */
/*
 * The one place qrt reads CPU features (not installed): the SIMD kernels of
 * rng/mwc_lanes.c, the POPCNT kernel of stats/fips.c and the RDRAND / RDSEED
 * backends in platform/ all ask qrti_cpu_features(). It reads CPUID on every
 * call and keeps nothing (the core has no globals); callers ask once, at
 * init or open, and keep the answer in their own state.
 *
 * On anything but i386 / x86-64 under GCC or clang it returns 0, so callers
 * need no #ifdef of their own to be correct, only to compile x86 code.
 */
#ifndef QRTI_CPU_H
#define QRTI_CPU_H

#include <stdint.h>

#define QRTI_CPU_SSE2 (1u << 0)	 /* CPUID.1:EDX bit 26 */
#define QRTI_CPU_POPCNT (1u << 1) /* CPUID.1:ECX bit 23 */
#define QRTI_CPU_RDRAND (1u << 2) /* CPUID.1:ECX bit 30 */
#define QRTI_CPU_LEAF7 (1u << 3)  /* CPUID leaf 7 exists (max leaf >= 7) */
#define QRTI_CPU_RDSEED (1u << 4) /* CPUID.(7,0):EBX bit 18 */
/* AVX2 and AVX-512F count only when the OS saves the wider registers on a
 * context switch (OSXSAVE set and XCR0 enables their state); CPUID alone is
 * not enough, the first instruction would fault. */
#define QRTI_CPU_AVX2 (1u << 5)	  /* CPUID.(7,0):EBX bit 5, XCR0 bits 1-2 */
#define QRTI_CPU_AVX512F (1u << 6) /* CPUID.(7,0):EBX bit 16, XCR0 bits 5-7 */

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__i386__) || defined(__x86_64__))
#include <cpuid.h>

static inline uint64_t qrti_xgetbv0(void)
{
	uint32_t lo, hi;
	__asm__ volatile(".byte 0x0f, 0x01, 0xd0" : "=a"(lo), "=d"(hi) : "c"(0));
	return ((uint64_t)hi << 32) | lo;
}

static inline uint32_t qrti_cpu_features(void)
{
	unsigned a, b, c, d;
	uint32_t f = 0;
	int os_ymm = 0;
	uint64_t xcr0 = 0;
	if (!__get_cpuid(1, &a, &b, &c, &d))
		return 0;
	if ((d >> 26) & 1)
		f |= QRTI_CPU_SSE2;
	if ((c >> 23) & 1)
		f |= QRTI_CPU_POPCNT;
	if ((c >> 30) & 1)
		f |= QRTI_CPU_RDRAND;
	/* OSXSAVE (bit 27) and AVX (bit 28) before XGETBV may run. */
	if (((c >> 27) & 1) && ((c >> 28) & 1)) {
		xcr0 = qrti_xgetbv0();
		os_ymm = (xcr0 & 0x6) == 0x6;
	}
	if (__get_cpuid_max(0, NULL) < 7)
		return f;
	f |= QRTI_CPU_LEAF7;
	__cpuid_count(7, 0, a, b, c, d);
	(void)a;
	(void)c;
	(void)d;
	if ((b >> 18) & 1)
		f |= QRTI_CPU_RDSEED;
	if (os_ymm && ((b >> 5) & 1))
		f |= QRTI_CPU_AVX2;
	if (os_ymm && ((b >> 16) & 1) && (xcr0 & 0xe0) == 0xe0)
		f |= QRTI_CPU_AVX512F;
	return f;
}
#else
static inline uint32_t qrti_cpu_features(void)
{
	return 0;
}
#endif

#endif
