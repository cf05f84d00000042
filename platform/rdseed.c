/* SPDX-License-Identifier: MIT */
/* RDSEED backend (x86, x86-64): qrt_backend_rdseed, see qrt/platform.h.
 * config: optional const struct qrt_rdrand_config * (instruction hook). */
#include "qrt/platform.h"
#include "qrt/sha256.h"
#include "x86_rng.h"

#include <stdio.h>
#include <string.h>

/* RDSEED returns conditioned noise-source output that Intel states is full
 * entropy; we credit 48 of 64 bits. */
#define RDSEED_H_MILLIBITS 48000u

struct rdseed_ctx {
	struct qrt_rdrand_config cfg;
	uint64_t retries;
};

static int rdseed_probe(const void *config, char *reason, size_t len)
{
	const struct qrt_rdrand_config *cfg = (const struct qrt_rdrand_config *)config;
	int leaf7;
	if (cfg && cfg->step)
		return 0;
	if (!qrtp_cpu_has_rdseed(&leaf7)) {
		if (!leaf7)
			snprintf(reason, len, "CPUID leaf 7 is not implemented, so no RDSEED");
		else
			snprintf(reason, len, "CPUID.(EAX=7,ECX=0):EBX bit 18 (RDSEED) is "
					      "clear on this CPU");
		return QRT_ENODEV;
	}
	return 0;
}

/* RDSEED underflows under load (CF clear) by design; the recommended
 * response is to pause and retry, so the budget is long. */
static int one(struct rdseed_ctx *c, uint64_t *out)
{
	int i;
	for (i = 0; i < QRT_RDSEED_RETRIES; i++) {
		uint64_t v;
		int ok = c->cfg.step ? c->cfg.step(c->cfg.user, &v) : qrtp_rdseed64(&v);
		if (ok && !qrtp_bad_value(v)) {
			*out = v;
			return 0;
		}
		c->retries++;
		qrtp_pause();
	}
	return QRT_EIO;
}

static int one_cb(void *c, uint64_t *out)
{
	return one((struct rdseed_ctx *)c, out);
}

static int rdseed_open(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len)
{
	struct rdseed_ctx *c = (struct rdseed_ctx *)ctx;
	int rc = rdseed_probe(config, reason, len);
	if (rc)
		return rc;
	if (config)
		c->cfg = *(const struct qrt_rdrand_config *)config;
	rc = qrtp_sanity(one_cb, c, "RDSEED", QRT_RDSEED_RETRIES, reason, len);
	if (rc)
		return rc;
	info->sample_bits = 64;
	info->h_millibits = RDSEED_H_MILLIBITS;
	return 0;
}

static int rdseed_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		       size_t len)
{
	struct rdseed_ctx *c = (struct rdseed_ctx *)ctx;
	size_t i;
	for (i = 0; i < n; i++) {
		if (one(c, &samples[i])) {
			snprintf(reason, len, "RDSEED failed %d times in a row (carry "
					      "clear, 0 or all-ones) at sample %lu of %lu",
				 QRT_RDSEED_RETRIES, (unsigned long)(i + 1), (unsigned long)n);
			return QRT_EIO;
		}
	}
	return 0;
}

const qrt_source_backend qrt_backend_rdseed = {
	.name = "rdseed",
	.summary = "x86 RDSEED instruction (conditioned noise source)",
	.claim = { .sample_bits = 64, .h_millibits = RDSEED_H_MILLIBITS },
	.ctx_size = sizeof(struct rdseed_ctx),
	.probe = rdseed_probe,
	.open = rdseed_open,
	.read = rdseed_read,
};
