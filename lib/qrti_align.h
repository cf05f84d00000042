/* SPDX-License-Identifier: MIT */
/* Private: aligning caller scratch (qrt/common.h: any alignment is accepted,
 * the size queries include QRTI_ALIGN_SLACK). Not installed. */
#ifndef QRTI_ALIGN_H
#define QRTI_ALIGN_H

#include <stdint.h>

/* 8 bytes: enough for uint64_t and double on every target qrt builds for */
#define QRTI_ALIGN_SLACK 8

static inline void *qrti_align8(void *p)
{
	uintptr_t u = (uintptr_t)p;
	return (void *)((u + 7u) & ~(uintptr_t)7u);
}

#endif
