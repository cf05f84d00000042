/* SPDX-License-Identifier: MIT */
/* The Windows clock, sleep and busy loop of the jitter backends: the talk's
 * PentiumNoise() (slide 4), QueryPerformanceCounter around Sleep(1). The
 * backends themselves are shared code (lib/entropy/jitter.c,
 * qrti_platform.h); the busy loop's length adapts there to QPC's resolution
 * (usually 10 MHz). */
#include "entropy/qrti_platform.h"

#include <stdio.h>
#include <windows.h>

/* A performance counter slower than 1 MHz cannot resolve the jitter. */
#define MIN_QPC_HZ 1000000

const char qrtp_jitter_clock_name[] = "QueryPerformanceCounter";
const char qrtp_jitter_sleep_name[] = "Sleep(1)";
const char qrtp_jitter_summary_sleep[] = "QueryPerformanceCounter around Sleep(1)";
const char qrtp_jitter_summary_busy[] =
	"QueryPerformanceCounter around a short busy loop";

int qrtp_jitter_now(void *user, uint64_t *t)
{
	LARGE_INTEGER v;
	(void)user;
	if (!QueryPerformanceCounter(&v))
		return QRT_EIO;
	*t = (uint64_t)v.QuadPart;
	return 0;
}

void qrtp_jitter_sleep(void *user, uint32_t loops)
{
	(void)user;
	(void)loops;
	Sleep(1);
}

void qrtp_jitter_spin(void *user, uint32_t loops)
{
	volatile uint32_t x = 0;
	uint32_t i;
	(void)user;
	for (i = 0; i < loops; i++)
		x += i;
	(void)x;
}

int qrtp_jitter_clock_check(char *reason, size_t len)
{
	LARGE_INTEGER f;
	if (!QueryPerformanceFrequency(&f) || f.QuadPart < MIN_QPC_HZ) {
		snprintf(reason, len, "QueryPerformanceFrequency %ld Hz is too coarse "
				      "(need >= 1 MHz)", (long)f.QuadPart);
		return QRT_ENOTSUP;
	}
	return 0;
}
