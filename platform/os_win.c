/* SPDX-License-Identifier: MIT */
/* The Windows generator of the os backend, BCryptGenRandom with the
 * system-preferred RNG; the backend itself is shared code
 * (lib/entropy/os.c, qrti_platform.h). */
#include "entropy/qrti_platform.h"

#include <stdio.h>
#include <windows.h>
#include <bcrypt.h>

#ifndef STATUS_SUCCESS
#define STATUS_SUCCESS ((NTSTATUS)0x00000000L)
#endif

const char qrtp_os_summary[] = "the operating system's generator: BCryptGenRandom";

int qrtp_os_random(uint8_t *buf, size_t n, int nonblock, char *reason, size_t len)
{
	NTSTATUS st;
	(void)nonblock; /* BCryptGenRandom does not wait for seeding */
	st = BCryptGenRandom(NULL, buf, (ULONG)n, BCRYPT_USE_SYSTEM_PREFERRED_RNG);
	if (st != STATUS_SUCCESS) {
		snprintf(reason, len, "BCryptGenRandom failed: NTSTATUS 0x%08lx",
			 (unsigned long)st);
		return QRT_EIO;
	}
	return 0;
}
