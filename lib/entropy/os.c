/* SPDX-License-Identifier: MIT */
/* The operating system's generator as a reference source (qrt_backend_os,
 * qrt/platform.h). Shared by every platform; the platform supplies only the
 * call that fills a buffer (qrtp_os_random, qrti_platform.h).
 * config: unused (NULL). */
#include "qrti_platform.h"
#include "qrt/sha256.h"

/* The generator's output is full entropy once seeded, but a claim is only
 * useful if qrt-selftest can confirm it on SP 800-90B's 10^6 samples, and
 * there ideal bytes assess at 7.1-7.45 bits in most runs, 6.64 in about one
 * in five (a predictor's longest run of right guesses is 3, not 2: its
 * P_local bound), 5.31 in about one in a thousand (a run of 4) and 4.42 in
 * about one in 10^6 (a run of 5); docs/entropy.md "Claims". Credit 5 of 8
 * bits: below all but the last. */
#define OS_H_MILLIBITS 5000u
#define OS_CHUNK 256u

struct os_ctx {
	int unused;
};

static int os_probe(const void *config, char *reason, size_t len)
{
	uint8_t b[1];
	int rc;
	(void)config;
	/* non-blocking: QRT_EAGAIN means the generator is not yet seeded */
	rc = qrtp_os_random(b, 1, 1, reason, len);
	qrt_wipe(b, sizeof b);
	if (rc)
		return rc == QRT_ENOTSUP ? QRT_ENOTSUP : QRT_ENODEV;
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
	uint8_t buf[OS_CHUNK];
	size_t done = 0, i;
	int rc = 0;
	(void)ctx;
	while (done < n) {
		size_t want = n - done < OS_CHUNK ? n - done : OS_CHUNK;
		rc = qrtp_os_random(buf, want, 0, reason, len);
		if (rc) {
			rc = QRT_EIO;
			break;
		}
		for (i = 0; i < want; i++)
			samples[done + i] = buf[i];
		done += want;
	}
	qrt_wipe(buf, sizeof buf);
	return rc;
}

const qrt_source_backend qrt_backend_os = {
	.name = "os",
	.summary = qrtp_os_summary,
	.claim = { .sample_bits = 8, .h_millibits = OS_H_MILLIBITS },
	.ctx_size = sizeof(struct os_ctx),
	.probe = os_probe,
	.open = os_open,
	.read = os_read,
};
