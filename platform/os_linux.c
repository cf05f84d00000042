/* SPDX-License-Identifier: MIT */
/* The operating system's generator on Linux, getrandom(2), as a reference
 * source: qrt_backend_os, see qrt/platform.h. config: unused (NULL). */
#define _DEFAULT_SOURCE
#include "qrt/platform.h"
#include "qrt/sha256.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>

/* The generator's output is full entropy once seeded, but a claim is only
 * useful if qrt-selftest can confirm it: SP 800-90B's compression estimate
 * of ideal bytes is 5.5-6.0 bits at 10^4 samples and about 6.9 at 10^6, so
 * a claim of 7 failed every self-test. Credit 5 of 8 bits. */
#define OS_H_MILLIBITS 5000u

struct os_ctx {
	int unused;
};

static int os_probe(const void *config, char *reason, size_t len)
{
	unsigned char b;
	(void)config;
	/* GRND_NONBLOCK: EAGAIN means the pool is not yet initialized. */
	if (getrandom(&b, 1, GRND_NONBLOCK) != 1) {
		int e = errno;
		snprintf(reason, len, "getrandom(2): %s", strerror(e));
		return e == ENOSYS ? QRT_ENOTSUP : QRT_ENODEV;
	}
	return 0;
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
		ssize_t r = getrandom(buf, want, 0);
		if (r < 0 && errno == EINTR)
			continue;
		if (r != (ssize_t)want) {
			snprintf(reason, len, "getrandom(2): %s",
				 r < 0 ? strerror(errno) : "short read");
			qrt_wipe(buf, sizeof buf);
			return QRT_EIO;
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
	.summary = "the operating system's generator: getrandom(2)",
	.claim = { .sample_bits = 8, .h_millibits = OS_H_MILLIBITS },
	.ctx_size = sizeof(struct os_ctx),
	.probe = os_probe,
	.open = os_open,
	.read = os_read,
	.close = os_close,
};
