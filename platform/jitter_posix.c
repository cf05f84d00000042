/* SPDX-License-Identifier: MIT */
/* Sleep-jitter and busy-loop jitter backends (POSIX): qrt_backend_jitter and
 * qrt_backend_jitter_busy, see qrt/platform.h. The talk's clock-interrupt
 * trick: the time a 1 ms sleep really takes varies with interrupt and
 * scheduler timing; the low bits of that delta are the sample.
 * config: optional const struct qrt_jitter_config * (clock and wait hooks). */
#define _POSIX_C_SOURCE 200809L
#include "qrt/platform.h"
#include "entropy/qrti_jitter.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

/* Claims (measured in docs/entropy.md; the most-common-value estimate of
 * the low byte was about 7 bits for sleeps and 1.4 bits for the busy loop
 * on the development VM, and we credit far less). */
#define SLEEP_H_MILLIBITS 2000u
#define BUSY_H_MILLIBITS 500u
#define BUSY_LOOPS 1024u

static int sys_now(void *user, uint64_t *t)
{
	struct timespec ts;
	(void)user;
	if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0)
		return QRT_EIO;
	*t = (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
	return 0;
}

static void sys_sleep(void *user)
{
	struct timespec d = { 0, 1000000L };
	(void)user;
	nanosleep(&d, NULL);
}

static void sys_busy(void *user)
{
	volatile uint32_t x = 0;
	uint32_t i;
	(void)user;
	for (i = 0; i < BUSY_LOOPS; i++)
		x += i;
	(void)x;
}

static void setup(struct qrti_jitter *c, const void *config, int busy)
{
	memset(c, 0, sizeof *c);
	if (config)
		c->cfg = *(const struct qrt_jitter_config *)config;
	if (!c->cfg.now)
		c->cfg.now = sys_now;
	if (!c->cfg.wait)
		c->cfg.wait = busy ? sys_busy : sys_sleep;
	c->busy = busy;
}

/* The real clock must resolve at least 1 us, then the portable timer test. */
static int calibrate(struct qrti_jitter *c, char *reason, size_t len)
{
	if (c->cfg.now == sys_now) {
		struct timespec res;
		if (clock_getres(CLOCK_MONOTONIC, &res) != 0 || res.tv_sec > 0 ||
		    res.tv_nsec > 1000) {
			snprintf(reason, len, "CLOCK_MONOTONIC resolution %ld ns is too "
					      "coarse (need <= 1000 ns)",
				 (long)res.tv_nsec);
			return QRT_ENOTSUP;
		}
	}
	return qrti_jitter_calibrate(c, reason, len);
}

static int jitter_probe(const void *config, char *reason, size_t len)
{
	struct qrti_jitter c;
	uint64_t d;
	int rc;
	setup(&c, config, 0);
	rc = qrti_jitter_delta(&c, &d);
	if (rc) {
		snprintf(reason, len, "CLOCK_MONOTONIC does not advance across a sleep");
		return QRT_ENOTSUP;
	}
	return 0;
}

static int busy_probe(const void *config, char *reason, size_t len)
{
	struct qrti_jitter c;
	uint64_t d;
	setup(&c, config, 1);
	if (qrti_jitter_delta(&c, &d)) {
		snprintf(reason, len, "CLOCK_MONOTONIC does not advance across a busy loop");
		return QRT_ENOTSUP;
	}
	return 0;
}

static int open_common(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len, int busy)
{
	struct qrti_jitter *c = (struct qrti_jitter *)ctx;
	int rc;
	setup(c, config, busy);
	rc = calibrate(c, reason, len);
	if (rc)
		return rc;
	info->sample_bits = 8;
	info->h_millibits = busy ? BUSY_H_MILLIBITS : SLEEP_H_MILLIBITS;
	return 0;
}

static int jitter_open(void *ctx, const void *config, qrt_source_info *info,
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
	return qrti_jitter_read((struct qrti_jitter *)ctx, samples, n, reason, len);
}

static void jitter_close(void *ctx)
{
	(void)ctx;
}

const qrt_source_backend qrt_backend_jitter = {
	.name = "jitter",
	.summary = "clock_gettime(CLOCK_MONOTONIC) around a 1 ms nanosleep",
	.claim = { .sample_bits = 8, .h_millibits = SLEEP_H_MILLIBITS },
	.ctx_size = sizeof(struct qrti_jitter),
	.probe = jitter_probe,
	.open = jitter_open,
	.read = jitter_read,
	.close = jitter_close,
};

const qrt_source_backend qrt_backend_jitter_busy = {
	.name = "jitter-busy",
	.summary = "clock_gettime(CLOCK_MONOTONIC) around a short busy loop",
	.claim = { .sample_bits = 8, .h_millibits = BUSY_H_MILLIBITS },
	.ctx_size = sizeof(struct qrti_jitter),
	.probe = busy_probe,
	.open = busy_open,
	.read = jitter_read,
	.close = jitter_close,
};
