/* SPDX-License-Identifier: MIT */
/* The jitter backends, shared by every platform (qrt/platform.h): the
 * talk's clock-sampling trick (slide 4) - the time a 1 ms sleep, or a short
 * busy loop, really takes varies with interrupt, scheduler and cache
 * timing; the low byte of that delta is the sample. The platform supplies
 * the clock, the sleep and the loop (qrti_platform.h); everything else is
 * here. */
#include "qrti_platform.h"
#include "qrti_text.h"

#include <string.h>

/* Claims per 8-bit sample (docs/entropy.md). */
#define SLEEP_H_MILLIBITS 2000u
#define BUSY_H_MILLIBITS 500u

struct jitter_ctx {
	struct qrt_jitter_config cfg; /* the hooks in use (platform or test) */
	int busy;                     /* 1: busy-loop variant */
	int platform_clock;           /* cfg.now is the platform's */
	uint32_t loops;               /* busy-loop length settled at open */
};

static void setup(struct jitter_ctx *j, const void *config, int busy)
{
	const struct qrt_jitter_config *c = (const struct qrt_jitter_config *)config;
	memset(j, 0, sizeof *j);
	if (c)
		j->cfg = *c;
	j->platform_clock = !j->cfg.now;
	if (!j->cfg.now)
		j->cfg.now = qrtp_jitter_now;
	if (!j->cfg.wait)
		j->cfg.wait = busy ? qrtp_jitter_spin : qrtp_jitter_sleep;
	j->busy = busy;
	j->loops = busy ? QRT_JITTER_BUSY_LOOPS_MIN : 0;
}

static const char *delay_name(const struct jitter_ctx *j)
{
	return j->busy ? "a busy loop" : qrtp_jitter_sleep_name;
}

/* One delta; QRT_EDEGENERATE when the clock did not advance. */
static int delta(struct jitter_ctx *j, uint64_t *d)
{
	uint64_t t1, t2;
	int rc = j->cfg.now(j->cfg.user, &t1);
	if (rc)
		return rc;
	j->cfg.wait(j->cfg.user, j->loops);
	rc = j->cfg.now(j->cfg.user, &t2);
	if (rc)
		return rc;
	if (t2 <= t1)
		return QRT_EDEGENERATE;
	*d = t2 - t1;
	return 0;
}

/* What the timer test saw in QRT_JITTER_CAL_SAMPLES deltas. */
struct cal {
	uint64_t first, min;
	int distinct, equal;
};

static int timer_sample(struct jitter_ctx *j, struct cal *c, char *reason, size_t len)
{
	unsigned char seen[256];
	uint64_t d;
	int i, rc;
	memset(seen, 0, sizeof seen);
	memset(c, 0, sizeof *c);
	c->equal = 1;
	for (i = 0; i < QRT_JITTER_CAL_SAMPLES; i++) {
		rc = delta(j, &d);
		if (rc == QRT_EDEGENERATE) {
			qrti_text_set(reason, len, "timer test: the clock did not advance across ");
			qrti_text_cat(reason, len, delay_name(j));
			qrti_text_cat(reason, len, " (stuck timer)");
			return QRT_ENOTSUP;
		}
		if (rc) {
			qrti_text_set(reason, len, "timer test: reading the clock failed");
			return rc;
		}
		if (i == 0)
			c->first = c->min = d;
		if (d < c->min)
			c->min = d;
		if (!seen[d & 255u]) {
			seen[d & 255u] = 1;
			c->distinct++;
		}
		if (d != c->first)
			c->equal = 0;
	}
	return 0;
}

static int timer_verdict(const struct jitter_ctx *j, const struct cal *c,
			 char *reason, size_t len)
{
	int need = j->busy ? QRT_JITTER_CAL_MIN_DISTINCT_BUSY : QRT_JITTER_CAL_MIN_DISTINCT;
	if (c->equal) {
		qrti_text_set(reason, len, "timer test: all 64 deltas equal ");
		qrti_text_u64(reason, len, c->first);
		qrti_text_cat(reason, len, " ticks (coarse or stuck timer)");
		return QRT_ENOTSUP;
	}
	if (c->distinct < need) {
		qrti_text_set(reason, len, "timer test: only ");
		qrti_text_u64(reason, len, (uint64_t)c->distinct);
		qrti_text_cat(reason, len, " distinct low bytes in 64 deltas (coarse timer; need ");
		qrti_text_u64(reason, len, (uint64_t)need);
		qrti_text_cat(reason, len, ")");
		return QRT_ENOTSUP;
	}
	if (j->busy && c->min < QRT_JITTER_BUSY_MIN_TICKS) {
		qrti_text_set(reason, len, "timer test: the shortest busy loop spans only ");
		qrti_text_u64(reason, len, c->min);
		qrti_text_cat(reason, len, " ticks (need ");
		qrti_text_u64(reason, len, QRT_JITTER_BUSY_MIN_TICKS);
		qrti_text_cat(reason, len, ")");
		return QRT_ENOTSUP;
	}
	return 0;
}

/* The timer test; the busy loop doubles until the clock resolves it. */
static int calibrate(struct jitter_ctx *j, char *reason, size_t len)
{
	struct cal c;
	unsigned k;
	int rc;
	if (j->platform_clock) {
		rc = qrtp_jitter_clock_check(reason, len);
		if (rc)
			return rc;
	}
	for (k = 0;; k++) {
		rc = timer_sample(j, &c, reason, len);
		if (rc)
			return rc;
		rc = timer_verdict(j, &c, reason, len);
		if (rc == 0 || !j->busy || k == QRT_JITTER_BUSY_DOUBLINGS)
			break;
		j->loops *= 2u;
	}
	if (rc && j->busy) {
		qrti_text_cat(reason, len, " with loops up to ");
		qrti_text_u64(reason, len, j->loops);
		qrti_text_cat(reason, len, " iterations");
	}
	return rc;
}

static int probe_common(const void *config, int busy, char *reason, size_t len)
{
	struct jitter_ctx j;
	uint64_t d;
	int rc;
	setup(&j, config, busy);
	if (j.platform_clock) {
		rc = qrtp_jitter_clock_check(reason, len);
		if (rc)
			return rc;
	}
	if (delta(&j, &d)) {
		qrti_text_set(reason, len, j.platform_clock ? qrtp_jitter_clock_name : "the clock");
		qrti_text_cat(reason, len, " does not advance across ");
		qrti_text_cat(reason, len, delay_name(&j));
		return QRT_ENOTSUP;
	}
	return 0;
}

static int open_common(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len, int busy)
{
	struct jitter_ctx *j = (struct jitter_ctx *)ctx;
	int rc;
	setup(j, config, busy);
	rc = calibrate(j, reason, len);
	if (rc)
		return rc;
	info->sample_bits = 8;
	info->h_millibits = busy ? BUSY_H_MILLIBITS : SLEEP_H_MILLIBITS;
	return 0;
}

static int sleep_probe(const void *config, char *reason, size_t len)
{
	return probe_common(config, 0, reason, len);
}

static int busy_probe(const void *config, char *reason, size_t len)
{
	return probe_common(config, 1, reason, len);
}

static int sleep_open(void *ctx, const void *config, qrt_source_info *info,
		      char *reason, size_t len)
{
	return open_common(ctx, config, info, reason, len, 0);
}

static int busy_open(void *ctx, const void *config, qrt_source_info *info,
		     char *reason, size_t len)
{
	return open_common(ctx, config, info, reason, len, 1);
}

static int jitter_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		       size_t len)
{
	struct jitter_ctx *j = (struct jitter_ctx *)ctx;
	size_t i;
	for (i = 0; i < n; i++) {
		uint64_t d;
		int rc = delta(j, &d);
		if (rc == QRT_EDEGENERATE) {
			qrti_text_set(reason, len, "the clock stopped advancing (stuck timer)");
			return QRT_EIO;
		}
		if (rc) {
			qrti_text_set(reason, len, "reading the clock failed");
			return rc;
		}
		samples[i] = d & 255u;
	}
	return 0;
}

const qrt_source_backend qrt_backend_jitter = {
	.name = "jitter",
	.summary = qrtp_jitter_summary_sleep,
	.claim = { .sample_bits = 8, .h_millibits = SLEEP_H_MILLIBITS },
	.ctx_size = sizeof(struct jitter_ctx),
	.probe = sleep_probe,
	.open = sleep_open,
	.read = jitter_read,
};

const qrt_source_backend qrt_backend_jitter_busy = {
	.name = "jitter-busy",
	.summary = qrtp_jitter_summary_busy,
	.claim = { .sample_bits = 8, .h_millibits = BUSY_H_MILLIBITS },
	.ctx_size = sizeof(struct jitter_ctx),
	.probe = busy_probe,
	.open = busy_open,
	.read = jitter_read,
};
