/* SPDX-License-Identifier: MIT */
/* Scripted entropy backend for the tests: see mock_source.h. */
#include "mock_source.h"

#include <stdio.h>
#include <string.h>

struct mock_ctx {
	struct mock_config cfg;
	uint64_t idx;
	int again_done;
};

static uint64_t mask_of(uint32_t bits)
{
	return bits >= 64 ? ~(uint64_t)0 : (((uint64_t)1 << bits) - 1u);
}

uint64_t mock_good(const struct mock_config *c, uint64_t i)
{
	/* SplitMix64 finalizer of (seed, i): distinct, well mixed values */
	uint64_t z = c->seed * UINT64_C(0x9E3779B97F4A7C15) + i + 1u;
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	z ^= z >> 31;
	return z & mask_of(c->sample_bits);
}

uint64_t mock_produced(const qrt_source *s)
{
	return ((const struct mock_ctx *)s->ctx)->idx;
}

int all_zero(const void *p, size_t n)
{
	const unsigned char *b = (const unsigned char *)p;
	size_t i;
	for (i = 0; i < n; i++)
		if (b[i])
			return 0;
	return 1;
}

static int mock_probe(const void *config, char *reason, size_t len)
{
	const struct mock_config *c = (const struct mock_config *)config;
	if (c && c->open_rc) {
		snprintf(reason, len, "mock: configured to be absent");
		return c->open_rc;
	}
	return 0;
}

static int mock_open(void *ctx, const void *config, qrt_source_info *info,
		     char *reason, size_t len)
{
	struct mock_ctx *m = (struct mock_ctx *)ctx;
	int rc = mock_probe(config, reason, len);
	if (rc)
		return rc;
	m->cfg = *(const struct mock_config *)config;
	info->sample_bits = m->cfg.sample_bits;
	info->h_millibits = m->cfg.h_millibits;
	return 0;
}

static int mock_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		     size_t len)
{
	struct mock_ctx *m = (struct mock_ctx *)ctx;
	const struct mock_config *c = &m->cfg;
	size_t i;
	for (i = 0; i < n; i++) {
		uint64_t k = m->idx + i;
		uint64_t v = mock_good(c, k);
		int active = c->fault != MOCK_NONE && k >= c->fault_at;
		if (active) {
			switch (c->fault) {
			case MOCK_STUCK:
				v = 0x5A & mask_of(c->sample_bits);
				break;
			case MOCK_ALLONES:
				v = mask_of(c->sample_bits);
				break;
			case MOCK_GLITCH:
				if (k < c->fault_at + c->fault_len)
					v = 0x5A & mask_of(c->sample_bits);
				break;
			case MOCK_COUNTER:
				v = k & mask_of(c->sample_bits);
				break;
			case MOCK_WIDE:
				if (k == c->fault_at)
					v |= (uint64_t)1 << c->sample_bits;
				break;
			case MOCK_EIO:
			case MOCK_NODEV:
				/* the partial samples stay in the buffer: the core
				 * must wipe them */
				samples[i] = v;
				snprintf(reason, len, "mock: %s at sample %lu",
					 c->fault == MOCK_EIO ? "I/O error" : "unplugged",
					 (unsigned long)k);
				return c->fault == MOCK_EIO ? QRT_EIO : QRT_ENODEV;
			case MOCK_EAGAIN:
				if (!m->again_done) {
					m->again_done = 1;
					samples[i] = v;
					snprintf(reason, len, "mock: not ready");
					return QRT_EAGAIN;
				}
				break;
			default:
				break;
			}
		}
		samples[i] = v;
	}
	m->idx += n;
	return 0;
}

const qrt_source_backend mock_backend = {
	.name = "mock",
	.summary = "scripted test source",
	.claim = { .sample_bits = 8, .h_millibits = 4000 },
	.ctx_size = sizeof(struct mock_ctx),
	.probe = mock_probe,
	.open = mock_open,
	.read = mock_read,
};
