/* SPDX-License-Identifier: MIT */
/* The operating system's generator on Windows, BCryptGenRandom with the
 * system-preferred RNG, as a reference source: qrt_backend_os, see
 * qrt/platform.h. config: unused (NULL). */
#include "qrt/platform.h"
#include "qrt/sha256.h"

#include <stdio.h>
#include <windows.h>
#include <bcrypt.h>

/* As on Linux: credit 7 of 8 bits so the byte-wise tests stay meaningful. */
/* The generator's output is full entropy once seeded, but a claim is only
 * useful if qrt-selftest can confirm it: SP 800-90B's compression estimate
 * of ideal bytes is 5.5-6.0 bits at 10^4 samples and about 6.9 at 10^6, so
 * a claim of 7 failed every self-test. Credit 5 of 8 bits. */
#define OS_H_MILLIBITS 5000u

#ifndef STATUS_SUCCESS
#define STATUS_SUCCESS ((NTSTATUS)0x00000000L)
#endif

struct os_ctx {
	int unused;
};

static int gen(unsigned char *b, size_t n, char *reason, size_t len)
{
	NTSTATUS st = BCryptGenRandom(NULL, b, (ULONG)n, BCRYPT_USE_SYSTEM_PREFERRED_RNG);
	if (st != STATUS_SUCCESS) {
		snprintf(reason, len, "BCryptGenRandom failed: NTSTATUS 0x%08lx",
			 (unsigned long)st);
		return QRT_EIO;
	}
	return 0;
}

static int os_probe(const void *config, char *reason, size_t len)
{
	unsigned char b[1];
	(void)config;
	return gen(b, 1, reason, len) ? QRT_ENODEV : 0;
}

static int os_open(void *ctx, const void *config, qrt_source_info *info,
		   char *reason, size_t len)
{
	int rc = os_probe(config, reason, len);
	(void)ctx;
	if (rc)
		return rc;
	info->sample_bits = 8;
	info->h_millibits = OS_H_MILLIBITS;
	return 0;
}

static int os_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		   size_t len)
{
	unsigned char buf[256];
	size_t done = 0, i;
	(void)ctx;
	while (done < n) {
		size_t want = n - done < sizeof buf ? n - done : sizeof buf;
		int rc = gen(buf, want, reason, len);
		if (rc) {
			qrt_wipe(buf, sizeof buf);
			return rc;
		}
		for (i = 0; i < want; i++)
			samples[done + i] = buf[i];
		done += want;
	}
	qrt_wipe(buf, sizeof buf);
	return 0;
}

static void os_close(void *ctx)
{
	(void)ctx;
}

const qrt_source_backend qrt_backend_os = {
	.name = "os",
	.summary = "the operating system's generator: BCryptGenRandom",
	.claim = { .sample_bits = 8, .h_millibits = OS_H_MILLIBITS },
	.ctx_size = sizeof(struct os_ctx),
	.probe = os_probe,
	.open = os_open,
	.read = os_read,
	.close = os_close,
};
