/* SPDX-License-Identifier: MIT */
/* The jitter backends, shared by every platform (qrt/platform.h): the
 * talk's clock-sampling trick (slide 4) - the time a 1 ms sleep, or a short
 * busy loop, really takes varies with interrupt, scheduler and cache
 * timing; the low byte of that delta is the sample. The platform supplies
 * the clock, the sleep and the loop (qrti_platform.h); everything else is
 * here. */
#include "qrti_platform.h"
#include "qrti_text.h"
#include "qrt/sha256.h"
#include "qrt/stats.h"

#include <string.h>

/* The ceilings of the claims per 8-bit sample (docs/entropy.md): the claim
 * itself is measured at open (qrt/platform.h). */
#define SLEEP_H_MILLIBITS 2000u
#define BUSY_H_MILLIBITS 500u

/* The start-up assessment's estimators (qrt/platform.h): on the samples
 * MCV, t-tuple, LRS, MultiMCW, lag; on the bits all but t-tuple and LRS,
 * whose suffix arrays of 8 n entries the context would have to hold. */
#define BIT(e) (1u << (e))
#define ASSESS_ORIGINAL (BIT(QRT_SP90B_MCV) | BIT(QRT_SP90B_TTUPLE) | BIT(QRT_SP90B_LRS) | \
			 BIT(QRT_SP90B_MULTI_MCW) | BIT(QRT_SP90B_LAG))
#define ASSESS_BITSTRING (QRT_SP90B_ALL & ~(BIT(QRT_SP90B_TTUPLE) | BIT(QRT_SP90B_LRS)))

/* Context memory for n assessed samples: the samples, then the assessment's
 * scratch - the mapped samples and the bits (9 n), then the largest
 * estimator: the suffix arrays on the samples (24 n + 1048) or the direct
 * binary tables of MultiMMC/LZ78Y (1 MiB); the compression estimator's
 * 10.7 n and the others are smaller. open() checks the bound against
 * qrt_sp90b_assess_scratch_size(). */
#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)
#define EST_BYTES(n) ((24u * (size_t)(n) + 1048u) > ((size_t)1 << 20) \
			      ? (24u * (size_t)(n) + 1048u) : ((size_t)1 << 20))
#define ASSESS_BYTES(n) (ALIGN8(n) + ALIGN8(n) + ALIGN8(8u * (size_t)(n)) + EST_BYTES(n))

struct jitter_ctx {
	struct qrt_jitter_config cfg; /* the hooks in use (platform or test) */
	int busy;                     /* 1: busy-loop variant */
	int platform_clock;           /* cfg.now is the platform's */
	uint32_t loops;               /* busy-loop length settled at open */
	uint32_t ceiling;             /* the claim's ceiling, millibits */
	uint64_t mem[1];              /* ASSESS_BYTES(n) follow: samples, scratch */
};

#define CTX_BYTES(n) (offsetof(struct jitter_ctx, mem) + ASSESS_BYTES(n))

static void setup(struct jitter_ctx *j, const void *config, int busy)
{
	const struct qrt_jitter_config *c = (const struct qrt_jitter_config *)config;
	memset(j, 0, offsetof(struct jitter_ctx, mem));
	if (c)
		j->cfg = *c;
	j->ceiling = j->cfg.ceiling_millibits ? j->cfg.ceiling_millibits
					      : busy ? BUSY_H_MILLIBITS : SLEEP_H_MILLIBITS;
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

/* A number of millibits as "0.123" into the reason. */
static void cat_bits(char *reason, size_t len, uint32_t millibits)
{
	char f[5];
	f[0] = '.';
	f[1] = (char)('0' + millibits / 100u % 10u);
	f[2] = (char)('0' + millibits / 10u % 10u);
	f[3] = (char)('0' + millibits % 10u);
	f[4] = '\0';
	qrti_text_u64(reason, len, millibits / 1000u);
	qrti_text_cat(reason, len, f);
}

/* The start-up assessment: n samples, collected and not used, assessed;
 * the claim is min(ceiling, H * NUM / DEN), refused below the floor. */
static int measure(struct jitter_ctx *j, uint32_t n, qrt_source_info *info,
		   char *reason, size_t len)
{
	qrt_sp90b_assess_opts o;
	qrt_sp90b_assessment a;
	uint8_t *smp = (uint8_t *)j->mem;
	void *scr = smp + ALIGN8(n);
	size_t have = ASSESS_BYTES(n) - ALIGN8(n), need;
	uint64_t h, claim;
	uint32_t i;
	int rc;
	memset(&o, 0, sizeof o);
	o.original = ASSESS_ORIGINAL;
	o.bitstring = ASSESS_BITSTRING;
	need = qrt_sp90b_assess_scratch_size(n, 8, &o, NULL);
	if (need == 0 || need > have) {
		qrti_text_set(reason, len, "start-up assessment: the context is too small "
					   "for its scratch (build error)");
		return QRT_ENOSPC;
	}
	for (i = 0; i < n; i++) {
		uint64_t d;
		rc = delta(j, &d);
		if (rc == QRT_EDEGENERATE) {
			qrti_text_set(reason, len, "start-up assessment: the clock stopped "
						   "advancing (stuck timer)");
			rc = QRT_EIO;
		}
		if (rc) {
			qrt_wipe(smp, n);
			if (reason[0] == '\0')
				qrti_text_set(reason, len, "start-up assessment: reading the clock failed");
			return rc;
		}
		smp[i] = (uint8_t)d;
	}
	rc = qrt_sp90b_assess(smp, n, 8, &o, scr, have, &a);
	qrt_wipe(smp, n);
	qrt_wipe(scr, need);
	if (rc) {
		qrti_text_set(reason, len, "start-up assessment failed: ");
		qrti_text_cat(reason, len, qrt_error_name(rc));
		return rc == QRT_ENOSPC ? QRT_ENOSPC : QRT_EIO;
	}
	h = (uint64_t)(a.h_assessed * 1000.0); /* floor: below the estimate */
	claim = h * QRT_JITTER_CLAIM_NUM / QRT_JITTER_CLAIM_DEN;
	if (claim > j->ceiling)
		claim = j->ceiling;
	info->assessed_millibits = (uint32_t)h;
	info->assessed_samples = n;
	info->assessed_by = a.lowest < 0 ? -1 : a.lowest + (a.lowest_bitstring ? 16 : 0);
	info->ceiling_millibits = j->ceiling;
	if (claim < QRT_JITTER_FLOOR_MILLIBITS) {
		qrti_text_set(reason, len, "start-up assessment: ");
		cat_bits(reason, len, (uint32_t)h);
		qrti_text_cat(reason, len, " bits per sample (");
		qrti_text_cat(reason, len, a.lowest < 0 ? "no estimate" : qrt_sp90b_name(a.lowest));
		qrti_text_cat(reason, len, a.lowest_bitstring ? " on the bits" : "");
		qrti_text_cat(reason, len, ", ");
		qrti_text_u64(reason, len, n);
		qrti_text_cat(reason, len, " samples) allows a claim of ");
		cat_bits(reason, len, (uint32_t)claim);
		qrti_text_cat(reason, len, ", below the floor of ");
		cat_bits(reason, len, QRT_JITTER_FLOOR_MILLIBITS);
		qrti_text_cat(reason, len, " (timer too regular to use)");
		return QRT_ENOTSUP;
	}
	info->h_millibits = (uint32_t)claim;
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
	info->assessed_by = -1;
	return measure(j, busy ? QRT_JITTER_ASSESS_BUSY : QRT_JITTER_ASSESS_SLEEP, info,
		       reason, len);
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
	.ctx_size = CTX_BYTES(QRT_JITTER_ASSESS_SLEEP),
	.probe = sleep_probe,
	.open = sleep_open,
	.read = jitter_read,
};

const qrt_source_backend qrt_backend_jitter_busy = {
	.name = "jitter-busy",
	.summary = qrtp_jitter_summary_busy,
	.claim = { .sample_bits = 8, .h_millibits = BUSY_H_MILLIBITS },
	.ctx_size = CTX_BYTES(QRT_JITTER_ASSESS_BUSY),
	.probe = busy_probe,
	.open = busy_open,
	.read = jitter_read,
};
