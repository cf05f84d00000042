/* SPDX-License-Identifier: MIT */
/* Private to platform/rdrand.c and platform/rdseed.c: CPUID feature bits
 * and the RDRAND / RDSEED instructions for i386 and x86-64 (GCC, clang). */
#ifndef QRTP_X86_RNG_H
#define QRTP_X86_RNG_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "qrt/sha256.h" /* qrt_wipe */
#include "qrti_cpu.h"

/* CPUID.(EAX=1):ECX bit 30 */
static inline int qrtp_cpu_has_rdrand(void)
{
	return (qrti_cpu_features() & QRTI_CPU_RDRAND) != 0;
}

/* CPUID.(EAX=7,ECX=0):EBX bit 18; leaf 7 must exist (max leaf >= 7). */
static inline int qrtp_cpu_has_rdseed(int *leaf7)
{
	uint32_t f = qrti_cpu_features();
	*leaf7 = (f & QRTI_CPU_LEAF7) != 0;
	return (f & QRTI_CPU_RDSEED) != 0;
}

/* One attempt; returns the carry flag. 32-bit builds have no 64-bit form,
 * so they issue the 32-bit instruction twice and both must succeed. */
#if defined(__x86_64__)
static inline int qrtp_rdrand64(uint64_t *v)
{
	unsigned char ok;
	__asm__ __volatile__("rdrand %0\n\tsetc %1" : "=r"(*v), "=qm"(ok) : : "cc");
	return ok;
}
static inline int qrtp_rdseed64(uint64_t *v)
{
	unsigned char ok;
	__asm__ __volatile__("rdseed %0\n\tsetc %1" : "=r"(*v), "=qm"(ok) : : "cc");
	return ok;
}
/* 0 and all-ones: parts exist that return ~0 with CF=1 after resume. */
static inline int qrtp_bad_value(uint64_t v)
{
	return v == 0 || v == ~(uint64_t)0;
}
#else
static inline int qrtp_rdrand32(uint32_t *v)
{
	unsigned char ok;
	__asm__ __volatile__("rdrand %0\n\tsetc %1" : "=r"(*v), "=qm"(ok) : : "cc");
	return ok;
}
static inline int qrtp_rdseed32(uint32_t *v)
{
	unsigned char ok;
	__asm__ __volatile__("rdseed %0\n\tsetc %1" : "=r"(*v), "=qm"(ok) : : "cc");
	return ok;
}
static inline int qrtp_rdrand64(uint64_t *v)
{
	uint32_t lo, hi;
	int ok = qrtp_rdrand32(&lo) & qrtp_rdrand32(&hi);
	*v = (uint64_t)hi << 32 | lo;
	return ok;
}
static inline int qrtp_rdseed64(uint64_t *v)
{
	uint32_t lo, hi;
	int ok = qrtp_rdseed32(&lo) & qrtp_rdseed32(&hi);
	*v = (uint64_t)hi << 32 | lo;
	return ok;
}
/* Each 32-bit half is one instruction result: reject 0 and ~0 in either. */
static inline int qrtp_bad_value(uint64_t v)
{
	uint32_t lo = (uint32_t)v, hi = (uint32_t)(v >> 32);
	return lo == 0 || lo == 0xFFFFFFFFu || hi == 0 || hi == 0xFFFFFFFFu;
}
#endif

static inline void qrtp_pause(void)
{
	__asm__ __volatile__("pause");
}

/* Linux-style sanity check (arch/x86/kernel/cpu/rdrand.c takes 8 samples):
 * of 8 samples at least 7 must be distinct. */
#define QRTP_SANITY_SAMPLES 8
#define QRTP_SANITY_MIN_DISTINCT 7
static inline int qrtp_distinct(const uint64_t *v, int n)
{
	int i, j, d = 0;
	for (i = 0; i < n; i++) {
		for (j = 0; j < i; j++)
			if (v[j] == v[i])
				break;
		d += j == i;
	}
	return d;
}

/* The open-time check both backends run: QRTP_SANITY_SAMPLES draws through
 * one() (which retries `retries` times and rejects 0 and all-ones) must all
 * succeed and mostly differ. 0, or QRT_EIO with the reason. */
static inline int qrtp_sanity(int (*one)(void *, uint64_t *), void *ctx,
			      const char *insn, int retries, char *reason, size_t len)
{
	uint64_t v[QRTP_SANITY_SAMPLES];
	int i, d;
	for (i = 0; i < QRTP_SANITY_SAMPLES; i++) {
		if (one(ctx, &v[i])) {
			snprintf(reason, len, "sanity check: %s gave no valid value "
					      "in %d attempts (carry clear, 0 or all-ones)",
				 insn, retries);
			qrt_wipe(v, sizeof v);
			return QRT_EIO;
		}
	}
	d = qrtp_distinct(v, QRTP_SANITY_SAMPLES);
	qrt_wipe(v, sizeof v);
	if (d < QRTP_SANITY_MIN_DISTINCT) {
		snprintf(reason, len, "sanity check: only %d of %d %s values distinct",
			 d, QRTP_SANITY_SAMPLES, insn);
		return QRT_EIO;
	}
	return 0;
}

#endif
