/* SPDX-License-Identifier: MIT */
/* Sleep-jitter and busy-loop jitter backends for Windows: the talk's
 * PentiumNoise() (slide 4): QueryPerformanceCounter around Sleep(1), keep
 * the low bits of the delta. qrt_backend_jitter and qrt_backend_jitter_busy,
 * see qrt/platform.h. config: optional const struct qrt_jitter_config *. */
#include "qrt/platform.h"
#include "entropy/qrti_jitter.h"

#include <stdio.h>
#include <string.h>
#include <windows.h>

/* Same claims as the POSIX backends (docs/entropy.md). */
#define SLEEP_H_MILLIBITS 2000u
#define BUSY_H_MILLIBITS 500u
/* QueryPerformanceCounter usually ticks at 10 MHz: a loop of ~1 us (the
 * POSIX length) spans ~10 ticks with 2 distinct low bytes and fails the
 * timer test, so the Windows loop is 32 times longer. */
#define BUSY_LOOPS 32768u
/* A performance counter slower than 1 MHz cannot resolve the jitter. */
#define MIN_QPC_HZ 1000000

static int qpc_now(void *user, uint64_t *t)
{
	LARGE_INTEGER v;
	(void)user;
	if (!QueryPerformanceCounter(&v))
		return QRT_EIO;
	*t = (uint64_t)v.QuadPart;
	return 0;
}

static void win_sleep(void *user)
{
	(void)user;
	Sleep(1);
}

static void win_busy(void *user)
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
		c->cfg.now = qpc_now;
	if (!c->cfg.wait)
		c->cfg.wait = busy ? win_busy : win_sleep;
	c->busy = busy;
}

static int check_qpc(const struct qrti_jitter *c, char *reason, size_t len)
{
	LARGE_INTEGER f;
	if (c->cfg.now != qpc_now)
		return 0;
	if (!QueryPerformanceFrequency(&f) || f.QuadPart < MIN_QPC_HZ) {
		snprintf(reason, len, "QueryPerformanceFrequency %ld Hz is too coarse "
				      "(need >= 1 MHz)", (long)f.QuadPart);
		return QRT_ENOTSUP;
	}
	return 0;
}

static int probe_common(const void *config, char *reason, size_t len, int busy)
{
	struct qrti_jitter c;
	uint64_t d;
	int rc;
	setup(&c, config, busy);
	rc = check_qpc(&c, reason, len);
	if (rc)
		return rc;
	if (qrti_jitter_delta(&c, &d)) {
		snprintf(reason, len, "QueryPerformanceCounter does not advance across %s",
			 busy ? "a busy loop" : "Sleep(1)");
		return QRT_ENOTSUP;
	}
	return 0;
}

static int jitter_probe(const void *config, char *reason, size_t len)
{
	return probe_common(config, reason, len, 0);
}

static int busy_probe(const void *config, char *reason, size_t len)
{
	return probe_common(config, reason, len, 1);
}

static int open_common(void *ctx, const void *config, qrt_source_info *info,
		       char *reason, size_t len, int busy)
{
	struct qrti_jitter *c = (struct qrti_jitter *)ctx;
	int rc;
	setup(c, config, busy);
	rc = check_qpc(c, reason, len);
	if (rc)
		return rc;
	rc = qrti_jitter_calibrate(c, reason, len);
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
	.summary = "QueryPerformanceCounter around Sleep(1)",
	.claim = { .sample_bits = 8, .h_millibits = SLEEP_H_MILLIBITS },
	.ctx_size = sizeof(struct qrti_jitter),
	.probe = jitter_probe,
	.open = jitter_open,
	.read = jitter_read,
	.close = jitter_close,
};

const qrt_source_backend qrt_backend_jitter_busy = {
	.name = "jitter-busy",
	.summary = "QueryPerformanceCounter around a short busy loop",
	.claim = { .sample_bits = 8, .h_millibits = BUSY_H_MILLIBITS },
	.ctx_size = sizeof(struct qrti_jitter),
	.probe = busy_probe,
	.open = busy_open,
	.read = jitter_read,
	.close = jitter_close,
};
