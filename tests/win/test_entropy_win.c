/* SPDX-License-Identifier: MIT */
/* Windows entropy backends under Wine or Windows, self-contained (no
 * cmocka): QueryPerformanceCounter around Sleep(1) and the busy loop
 * (platform/jitter_win.c) on the real clock, the same backends on injected
 * stuck and coarse clocks, and BCryptGenRandom (platform/os_win.c). Each
 * fault case checks that nothing was delivered. Prints TAP; exit status is
 * the number of failures. Build and run: make entropy-win-test. */
#include <stdio.h>
#include <string.h>

#include "qrt/qrt.h"

static int failures, count;

#define CHECK(cond, name)                                                     \
	do {                                                                  \
		count++;                                                      \
		if (cond) {                                                   \
			printf("ok %d - %s\n", count, name);                  \
		} else {                                                      \
			printf("not ok %d - %s (line %d)\n", count, name, __LINE__); \
			failures++;                                           \
		}                                                             \
	} while (0)

/* room for every backend's context (jitter-busy's holds its start-up
 * assessment's scratch, about 3.4 MB) */
static qrt_source_ctx_word mem[(4u << 20) / sizeof(qrt_source_ctx_word)];

static int all_zero(const void *p, size_t n)
{
	const unsigned char *b = (const unsigned char *)p;
	size_t i;
	for (i = 0; i < n; i++)
		if (b[i])
			return 0;
	return 1;
}

static void real_source(const char *name)
{
	const qrt_source_backend *b = qrt_platform_find(name);
	char why[QRT_SOURCE_REASON_MAX], label[96];
	qrt_source s;
	uint64_t raw[64];
	uint8_t out[32];
	size_t i, distinct = 0;
	int rc;
	snprintf(label, sizeof label, "%s is in the Windows build", name);
	CHECK(b != NULL, label);
	if (!b)
		return;
	rc = qrt_source_probe(b, NULL, why, sizeof why);
	snprintf(label, sizeof label, "%s probe (%s)", name, rc ? why : "available");
	CHECK(rc == 0, label);
	rc = qrt_source_open(&s, b, NULL, mem, sizeof mem, 0);
	snprintf(label, sizeof label, "%s open + 1024-sample start-up test (%s)", name,
		 rc ? qrt_source_reason(&s) : "passed");
	if (rc == 0 && s.info.assessed_by >= 0)
		printf("# %s: claims %u millibits: a quarter of %u (start-up assessment, %u samples), "
		       "ceiling %u\n", name, (unsigned)s.info.h_millibits,
		       (unsigned)s.info.assessed_millibits, (unsigned)s.info.assessed_samples,
		       (unsigned)s.info.ceiling_millibits);
	/* jitter-busy lengthens its loop until QueryPerformanceCounter
	 * resolves it (lib/entropy/jitter.c), so a timer-test refusal here is
	 * a failure. Refusing itself for too little entropy (its start-up
	 * assessment below the floor, possible on a loaded machine) is the
	 * documented behaviour: a skip, with the numbers. */
	if (rc == QRT_ENOTSUP && strstr(qrt_source_reason(&s), "below the floor")) {
		count++;
		printf("ok %d - %s # SKIP %s\n", count, label, qrt_source_reason(&s));
		return;
	}
	CHECK(rc == 0, label);
	if (rc)
		return;
	rc = qrt_source_read_raw(&s, raw, 64);
	for (i = 0; i < 64; i++) {
		size_t j;
		for (j = 0; j < i && raw[j] != raw[i]; j++)
			;
		distinct += j == i;
	}
	printf("# %s: 64 raw samples, %u distinct low bytes\n", name, (unsigned)distinct);
	snprintf(label, sizeof label, "%s raw read", name);
	CHECK(rc == 0 && distinct > 1, label);
	rc = qrt_source_read(&s, out, sizeof out);
	snprintf(label, sizeof label, "%s conditioned read", name);
	CHECK(rc == 0 && !all_zero(out, sizeof out), label);
	qrt_source_close(&s);
}

struct clock_model {
	int kind; /* 0 stuck, 1 constant 10000 ticks, 2 good then stops */
	uint64_t t, calls, stop_after;
};

static int mock_now(void *user, uint64_t *t)
{
	struct clock_model *m = (struct clock_model *)user;
	uint64_t k = m->calls++;
	uint64_t z = (k + 1) * 0x9E3779B97F4A7C15ull;
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z ^= z >> 27;
	if (m->kind == 1)
		m->t += 10000;
	else if (m->kind == 2 && k < m->stop_after)
		m->t += 10000 + (z & 0x3FF);
	*t = m->t;
	return 0;
}

static void no_wait(void *user, uint32_t loops)
{
	(void)user;
	(void)loops;
}

/* 10 MHz ticks, 100 loop iterations per tick plus a little noise: the
 * busy loop must grow from 1024 iterations (10 ticks) until the timer test
 * passes, as it must on Wine's QueryPerformanceCounter. */
struct coarse_clock {
	uint64_t t, waits;
	uint32_t max_loops;
};

static int coarse_now(void *user, uint64_t *t)
{
	*t = ((struct coarse_clock *)user)->t;
	return 0;
}

static void coarse_wait(void *user, uint32_t loops)
{
	struct coarse_clock *m = (struct coarse_clock *)user;
	uint64_t z = (++m->waits) * 0x9E3779B97F4A7C15ull;
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z ^= z >> 27;
	if (loops > m->max_loops)
		m->max_loops = loops;
	m->t += loops / 100u + (loops >= 800u ? z % (loops / 800u + 1u) : 0u);
}

static void coarse_busy(void)
{
	struct coarse_clock m;
	struct qrt_jitter_config c;
	qrt_source s;
	char label[160];
	int rc;
	memset(&c, 0, sizeof c);
	memset(&m, 0, sizeof m);
	c.now = coarse_now;
	c.wait = coarse_wait;
	c.user = &m;
	rc = qrt_source_open(&s, &qrt_backend_jitter_busy, &c, mem, sizeof mem, 0);
	snprintf(label, sizeof label, "busy loop grows on a 10 MHz clock to %u iterations (%s)",
		 (unsigned)m.max_loops, rc ? qrt_source_reason(&s) : "opened");
	CHECK(rc == 0 && m.max_loops >= 8192u, label);
	qrt_source_close(&s);
}

static void mock_clocks(void)
{
	static const char *want[] = { "did not advance", "all 64 deltas equal" };
	int kind;
	for (kind = 0; kind < 2; kind++) {
		struct clock_model m;
		struct qrt_jitter_config c;
		qrt_source s;
		char label[160];
		int rc;
		memset(&c, 0, sizeof c);
		memset(&m, 0, sizeof m);
		m.kind = kind;
		c.now = mock_now;
		c.wait = no_wait;
		c.user = &m;
		rc = qrt_source_open(&s, &qrt_backend_jitter, &c, mem, sizeof mem, 0);
		snprintf(label, sizeof label, "%s clock refused: %s",
			 kind ? "coarse" : "stuck", qrt_source_reason(&s));
		CHECK(rc == QRT_ENOTSUP && strstr(qrt_source_reason(&s), want[kind]), label);
	}
	{
		struct clock_model m;
		struct qrt_jitter_config c;
		qrt_source s;
		uint64_t raw[64];
		int rc;
		memset(&c, 0, sizeof c);
		memset(&m, 0, sizeof m);
		m.kind = 2;
		m.stop_after = 2 * (64 + QRT_JITTER_ASSESS_SLEEP + 1024) + 10;
		c.now = mock_now;
		c.wait = no_wait;
		c.user = &m;
		rc = qrt_source_open(&s, &qrt_backend_jitter, &c, mem, sizeof mem, 0);
		CHECK(rc == 0, "mock clock passes the timer and start-up tests");
		memset(raw, 0xA5, sizeof raw);
		rc = qrt_source_read_raw(&s, raw, 64);
		CHECK(rc == QRT_EIO && all_zero(raw, sizeof raw),
		      "clock stops mid-read: QRT_EIO, nothing delivered");
		qrt_source_close(&s);
	}
}

static void sha_abc(void)
{
	static const uint8_t want[32] = {
		0xba, 0x78, 0x16, 0xbf, 0x8f, 0x01, 0xcf, 0xea, 0x41, 0x41, 0x40, 0xde,
		0x5d, 0xae, 0x22, 0x23, 0xb0, 0x03, 0x61, 0xa3, 0x96, 0x17, 0x7a, 0x9c,
		0xb4, 0x10, 0xff, 0x61, 0xf2, 0x00, 0x15, 0xad
	};
	uint8_t d[32];
	qrt_sha256_digest("abc", 3, d);
	CHECK(memcmp(d, want, 32) == 0, "SHA-256(\"abc\") = FIPS 180-2 B.1");
}

int main(void)
{
	size_t i;
	printf("# qrt Windows entropy backends, %u in this build:",
	       (unsigned)qrt_platform_backend_count());
	for (i = 0; i < qrt_platform_backend_count(); i++)
		printf(" %s", qrt_platform_backend(i)->name);
	printf("\n");
	sha_abc();
	real_source("jitter");
	real_source("jitter-busy");
	real_source("os");
	real_source("rdrand");
	mock_clocks();
	coarse_busy();
	CHECK(qrt_platform_find("hwrng") == NULL, "no hwrng in a Windows build");
	printf("1..%d\n", count);
	return failures;
}
