/* SPDX-License-Identifier: MIT */
/* The POSIX clock, sleep and busy loop of the jitter backends; the backends
 * themselves are shared code (lib/entropy/jitter.c, qrti_platform.h). */
#define _POSIX_C_SOURCE 200809L
#include "entropy/qrti_platform.h"

#include <stdio.h>
#include <time.h>

const char qrtp_jitter_clock_name[] = "CLOCK_MONOTONIC";
const char qrtp_jitter_sleep_name[] = "a 1 ms nanosleep";
const char qrtp_jitter_summary_sleep[] =
	"clock_gettime(CLOCK_MONOTONIC) around a 1 ms nanosleep";
const char qrtp_jitter_summary_busy[] =
	"clock_gettime(CLOCK_MONOTONIC) around a short busy loop";

int qrtp_jitter_now(void *user, uint64_t *t)
{
	struct timespec ts;
	(void)user;
	if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
		return QRT_EIO;
	*t = (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
	return 0;
}

void qrtp_jitter_sleep(void *user, uint32_t loops)
{
	struct timespec d = { 0, 1000000L };
	(void)user;
	(void)loops;
	nanosleep(&d, NULL);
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
	struct timespec res;
	if (clock_getres(CLOCK_MONOTONIC, &res) != 0 || res.tv_sec > 0 ||
	    res.tv_nsec > 1000) {
		snprintf(reason, len, "CLOCK_MONOTONIC resolution %ld ns is too "
				      "coarse (need <= 1000 ns)",
			 (long)res.tv_nsec);
		return QRT_ENOTSUP;
	}
	return 0;
}
