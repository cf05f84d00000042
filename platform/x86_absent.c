/* SPDX-License-Identifier: MIT */
/* RDRAND / RDSEED on a CPU that is not x86: both report ENOTSUP.
 * See qrt/platform.h. */
#include "qrt/platform.h"

#include <stdio.h>

static int absent_probe(const void *config, char *reason, size_t len)
{
	(void)config;
	snprintf(reason, len, "not an x86 CPU: this build has no RDRAND/RDSEED");
	return QRT_ENOTSUP;
}

static int absent_open(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len)
{
	(void)ctx;
	(void)info;
	return absent_probe(config, reason, len);
}

static int absent_read(void *ctx, uint64_t *s, size_t n, char *reason, size_t len)
{
	(void)ctx;
	(void)s;
	(void)n;
	return absent_probe(NULL, reason, len);
}

const qrt_source_backend qrt_backend_rdrand = {
	.name = "rdrand",
	.summary = "x86 RDRAND instruction",
	.claim = { .sample_bits = 64, .h_millibits = 32000u },
	.ctx_size = 8,
	.probe = absent_probe,
	.open = absent_open,
	.read = absent_read,
};

const qrt_source_backend qrt_backend_rdseed = {
	.name = "rdseed",
	.summary = "x86 RDSEED instruction",
	.claim = { .sample_bits = 64, .h_millibits = 48000u },
	.ctx_size = 8,
	.probe = absent_probe,
	.open = absent_open,
	.read = absent_read,
};
