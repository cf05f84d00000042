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

static void absent_close(void *ctx)
{
	(void)ctx;
}

const qrt_source_backend qrt_backend_rdrand = {
	"rdrand", "x86 RDRAND instruction", { 64, 32000u }, 8,
	absent_probe, absent_open, absent_read, absent_close,
};

const qrt_source_backend qrt_backend_rdseed = {
	"rdseed", "x86 RDSEED instruction", { 64, 48000u }, 8,
	absent_probe, absent_open, absent_read, absent_close,
};
