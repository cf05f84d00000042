/* SPDX-License-Identifier: MIT */
/* RDRAND backend (x86, x86-64): qrt_backend_rdrand, see qrt/platform.h.
 * config: optional const struct qrt_rdrand_config * (instruction hook). */
#include "qrt/platform.h"
#include "qrt/sha256.h"
#include "x86_rng.h"

#include <stdio.h>
#include <string.h>

/* RDRAND is the output of a CTR_DRBG reseeded from the on-chip source;
 * we credit half of each 64-bit word. */
#define RDRAND_H_MILLIBITS 32000u

struct rdrand_ctx {
	struct qrt_rdrand_config cfg;
	uint64_t retries; /* failed attempts (CF clear, 0, all-ones) */
};

static int step(const struct rdrand_ctx *c, uint64_t *v)
{
	if (c->cfg.step)
		return c->cfg.step(c->cfg.user, v);
	return qrtp_rdrand64(v);
}

static int rdrand_probe(const void *config, char *reason, size_t len)
{
	const struct qrt_rdrand_config *cfg = (const struct qrt_rdrand_config *)config;
	if (cfg && cfg->step)
		return 0;
	if (!qrtp_cpu_has_rdrand()) {
		snprintf(reason, len, "CPUID.(EAX=1):ECX bit 30 (RDRAND) is clear on this CPU");
		return QRT_ENODEV;
	}
	return 0;
}

/* One sample: up to QRT_RDRAND_RETRIES attempts (Intel's DRNG guide). */
static int one(struct rdrand_ctx *c, uint64_t *out)
{
	int i;
	for (i = 0; i < QRT_RDRAND_RETRIES; i++) {
		uint64_t v;
		if (step(c, &v) && !qrtp_bad_value(v)) {
			*out = v;
			return 0;
		}
		c->retries++;
	}
	return QRT_EIO;
}

static int one_cb(void *c, uint64_t *out)
{
	return one((struct rdrand_ctx *)c, out);
}

static int rdrand_open(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len)
{
	struct rdrand_ctx *c = (struct rdrand_ctx *)ctx;
	int rc = rdrand_probe(config, reason, len);
	if (rc)
		return rc;
	if (config)
		c->cfg = *(const struct qrt_rdrand_config *)config;
	rc = qrtp_sanity(one_cb, c, "RDRAND", QRT_RDRAND_RETRIES, reason, len);
	if (rc)
		return rc;
	info->sample_bits = 64;
	info->h_millibits = RDRAND_H_MILLIBITS;
	return 0;
}

static int rdrand_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		       size_t len)
{
	struct rdrand_ctx *c = (struct rdrand_ctx *)ctx;
	size_t i;
	if (!c->cfg.step) {
		/* Fast path: the bare instruction, retried only on failure. */
		for (i = 0; i < n; i++) {
			uint64_t v;
			if (qrtp_rdrand64(&v) && !qrtp_bad_value(v))
				samples[i] = v;
			else if (one(c, &samples[i]))
				break;
		}
	} else {
		for (i = 0; i < n; i++)
			if (one(c, &samples[i]))
				break;
	}
	if (i < n) {
		snprintf(reason, len, "RDRAND failed %d times in a row (carry clear, "
				      "0 or all-ones) at sample %lu of %lu",
			 QRT_RDRAND_RETRIES, (unsigned long)(i + 1), (unsigned long)n);
		return QRT_EIO;
	}
	return 0;
}

const qrt_source_backend qrt_backend_rdrand = {
	.name = "rdrand",
	.summary = "x86 RDRAND instruction (DRBG output)",
	.claim = { .sample_bits = 64, .h_millibits = RDRAND_H_MILLIBITS },
	.ctx_size = sizeof(struct rdrand_ctx),
	.probe = rdrand_probe,
	.open = rdrand_open,
	.read = rdrand_read,
};
