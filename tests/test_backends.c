/* SPDX-License-Identifier: MIT */
/* The platform backends: RDRAND/RDSEED, /dev/hwrng, sleep and busy-loop
 * jitter, getrandom. Each runs against the machine's real instruction or
 * device (skipped, with the reason printed, where absent) and against
 * injected faults through its config hooks: a carry flag that never sets,
 * 0 and all-ones values, EACCES/ENOENT/EIO/EOF/short reads, stuck and
 * coarse clocks. Every fault asserts that nothing was delivered. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "common/mock_source.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))
#define CANARY 0xA5

/* room for every backend's context: the jitter sources hold their start-up
 * assessment's scratch (about 3.4 MB for jitter-busy) */
static qrt_source_ctx_word mem[(4u << 20) / sizeof(qrt_source_ctx_word)];

static void skip_because(const char *what, const char *reason)
{
	printf("SKIP %s: %s\n", what, reason);
	skip();
}

static int open_b(qrt_source *s, const qrt_source_backend *b, const void *cfg)
{
	return qrt_source_open(s, b, cfg, mem, sizeof mem, 0);
}

static void registry(void **state)
{
	static const char *names[] = { "rdrand", "rdseed", "hwrng", "fwh", "jitter",
				       "jitter-busy", "usb", "hid", "os" };
	size_t i;
	(void)state;
	assert_int_equal(qrt_platform_backend_count(), N_OF(names));
	for (i = 0; i < N_OF(names); i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		assert_non_null(b);
		assert_string_equal(b->name, names[i]);
		assert_true(b->ctx_size <= sizeof mem);
		assert_ptr_equal(qrt_platform_backend(i), b);
	}
	assert_null(qrt_platform_find("pool"));
	assert_null(qrt_platform_find(NULL));
	assert_null(qrt_platform_backend(N_OF(names)));
}

/* ---- RDRAND / RDSEED ------------------------------------------------------ */

static void rdrand_real(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	uint64_t raw[256];
	uint8_t out[64];
	size_t i, j, dup = 0;
	(void)state;
	if (qrt_source_probe(&qrt_backend_rdrand, NULL, why, sizeof why)) {
		assert_non_null(strstr(why, "RDRAND"));
		skip_because("rdrand", why);
	}
	assert_int_equal(open_b(&s, &qrt_backend_rdrand, NULL), 0);
	assert_int_equal(s.info.sample_bits, 64);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	for (i = 0; i < N_OF(raw); i++) {
		assert_false(raw[i] == 0 || raw[i] == ~(uint64_t)0);
		for (j = 0; j < i; j++)
			dup += raw[i] == raw[j];
	}
	assert_int_equal(dup, 0);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	assert_false(all_zero(out, sizeof out));
	qrt_source_close(&s);
}

/* This machine's CPU has RDRAND but not RDSEED; either way the probe must
 * agree with CPUID and say why. */
static void rdseed_real(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	uint64_t raw[64];
	int rc;
	(void)state;
	why[0] = '\0';
	rc = qrt_source_probe(&qrt_backend_rdseed, NULL, why, sizeof why);
	if (rc) {
		assert_int_equal(rc, QRT_ENODEV);
		assert_non_null(strstr(why, "RDSEED"));
		printf("rdseed absent as expected here: %s\n", why);
		assert_int_equal(open_b(&s, &qrt_backend_rdseed, NULL), QRT_ENODEV);
		assert_non_null(strstr(qrt_source_reason(&s), "bit 18"));
		return;
	}
	assert_int_equal(open_b(&s, &qrt_backend_rdseed, NULL), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	qrt_source_close(&s);
}

struct insn {
	int mode;        /* 0 good, 1 carry never, 2 zeros, 3 all-ones, 4 constant */
	uint64_t fail_after; /* good for this many calls, then mode applies */
	uint64_t calls;
	int fail_every_other; /* carry clear on every other call (retry path) */
};

static int fake_step(void *user, uint64_t *v)
{
	struct insn *f = (struct insn *)user;
	uint64_t k = f->calls++;
	uint64_t z = (k + 1) * UINT64_C(0x9E3779B97F4A7C15);
	z ^= z >> 29;
	z *= UINT64_C(0xBF58476D1CE4E5B9);
	z ^= z >> 32;
	if (f->fail_every_other && (k & 1)) {
		*v = 0;
		return 0;
	}
	if (k < f->fail_after) {
		*v = z;
		return 1;
	}
	switch (f->mode) {
	case 1: *v = z; return 0;           /* CF never set */
	case 2: *v = 0; return 1;           /* CF set, value 0 */
	case 3: *v = ~(uint64_t)0; return 1; /* the AMD-after-resume pattern */
	case 4: *v = UINT64_C(0x1234567812345678); return 1; /* valid-looking, constant */
	default: *v = z; return 1;
	}
}

static void rdrand_faults(void **state)
{
	const qrt_source_backend *bk[2] = { &qrt_backend_rdrand, &qrt_backend_rdseed };
	int b, mode;
	(void)state;
	for (b = 0; b < 2; b++) {
		for (mode = 1; mode <= 4; mode++) {
			struct insn f;
			struct qrt_rdrand_config cfg;
			qrt_source s;
			int rc;
			memset(&f, 0, sizeof f);
			f.mode = mode;
			cfg.step = fake_step;
			cfg.user = &f;
			/* at open: the sanity check refuses */
			rc = open_b(&s, bk[b], &cfg);
			assert_int_equal(rc, QRT_EIO);
			assert_non_null(strstr(qrt_source_reason(&s), "sanity check"));
			if (mode == 1)
				/* retried exactly as documented per sample */
				assert_int_equal(f.calls, b == 0 ? QRT_RDRAND_RETRIES
								 : QRT_RDSEED_RETRIES);
			qrt_source_close(&s);
		}
	}
}

/* Carry flag stops in mid-stream: the read fails, nothing is delivered. */
static void rdrand_fault_midstream(void **state)
{
	int mode;
	(void)state;
	for (mode = 1; mode <= 4; mode++) {
		struct insn f;
		struct qrt_rdrand_config cfg;
		qrt_source s;
		uint64_t raw[128];
		uint8_t out[64];
		int rc;
		memset(&f, 0, sizeof f);
		f.mode = mode;
		f.fail_after = 8 + 1024 + 40;
		cfg.step = fake_step;
		cfg.user = &f;
		assert_int_equal(open_b(&s, &qrt_backend_rdrand, &cfg), 0);
		memset(raw, CANARY, sizeof raw);
		rc = qrt_source_read_raw(&s, raw, N_OF(raw));
		/* carry/0/~0 -> EIO from the backend; a constant valid value
		 * passes the backend and is caught by the health tests */
		assert_int_equal(rc, mode == 4 ? QRT_EHEALTH_INTERMITTENT : QRT_EIO);
		assert_true(all_zero(raw, sizeof raw));
		memset(out, CANARY, sizeof out);
		rc = qrt_source_read(&s, out, sizeof out);
		assert_int_equal(rc, mode == 4 ? QRT_EHEALTH_PERMANENT : QRT_EIO);
		assert_true(all_zero(out, sizeof out));
		qrt_source_close(&s);
	}
}

/* Transient carry failures are retried and do not reach the output. */
static void rdrand_retry_succeeds(void **state)
{
	struct insn f;
	struct qrt_rdrand_config cfg;
	qrt_source s;
	uint64_t raw[64];
	size_t i;
	(void)state;
	memset(&f, 0, sizeof f);
	f.fail_every_other = 1;
	cfg.step = fake_step;
	cfg.user = &f;
	assert_int_equal(open_b(&s, &qrt_backend_rdrand, &cfg), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	for (i = 0; i < N_OF(raw); i++)
		assert_true(raw[i] != 0);
	qrt_source_close(&s);
}

/* ---- /dev/hwrng ------------------------------------------------------------- */

static void hwrng_real(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	uint64_t raw[128];
	uint8_t out[32];
	int rc;
	(void)state;
	rc = qrt_source_probe(&qrt_backend_hwrng, NULL, why, sizeof why);
	if (rc) {
		assert_true(rc == QRT_ENODEV || rc == QRT_EACCES);
		assert_non_null(strstr(why, "hwrng"));
		skip_because("hwrng", why);
	}
	printf("hwrng: %s\n", why);
	assert_non_null(strstr(why, "driver "));
	assert_int_equal(open_b(&s, &qrt_backend_hwrng, NULL), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	qrt_source_close(&s);
}

/* A fake kernel: rng_current text, an open result and a read script. */
struct fake_dev {
	const char *current;   /* NULL: the sysfs file is missing */
	int open_errno;        /* for the device node */
	int read_errno;        /* after `good` bytes */
	long good;             /* bytes before the fault; -1 = unlimited */
	long chunk;            /* bytes per read() (short reads) */
	long delivered;
	int closes, opens;
};

static int fake_open(void *user, const char *path)
{
	struct fake_dev *d = (struct fake_dev *)user;
	if (strstr(path, "rng_current"))
		return d->current ? 100 : -ENOENT;
	d->opens++;
	return d->open_errno ? -d->open_errno : 101;
}

static long fake_read(void *user, int fd, void *buf, size_t n)
{
	struct fake_dev *d = (struct fake_dev *)user;
	unsigned char *b = (unsigned char *)buf;
	size_t i;
	if (fd == 100) {
		size_t k = strlen(d->current);
		if (k > n)
			k = n;
		memcpy(buf, d->current, k);
		return (long)k;
	}
	if (d->good >= 0 && d->delivered >= d->good) {
		if (d->read_errno)
			return -d->read_errno;
		return 0; /* EOF */
	}
	if (d->chunk && (long)n > d->chunk)
		n = (size_t)d->chunk;
	if (d->good >= 0 && (long)n > d->good - d->delivered)
		n = (size_t)(d->good - d->delivered);
	for (i = 0; i < n; i++) {
		/* SplitMix64 of the position: a Weyl sequence alone (k times the
		 * golden ratio) steps by nearly the same amount each byte, which
		 * the predictor test rightly refuses */
		uint64_t z = (uint64_t)(d->delivered + (long)i + 1) * UINT64_C(0x9E3779B97F4A7C15);
		z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
		z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
		b[i] = (unsigned char)(z >> 56);
	}
	d->delivered += (long)n;
	return (long)n;
}

static void fake_close(void *user, int fd)
{
	(void)fd;
	((struct fake_dev *)user)->closes++;
}

static struct qrt_hwrng_config hw_cfg(struct fake_dev *d)
{
	struct qrt_hwrng_config c;
	memset(&c, 0, sizeof c);
	c.open_fn = fake_open;
	c.read_fn = fake_read;
	c.close_fn = fake_close;
	c.user = d;
	return c;
}

static void hwrng_open_errors(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	struct fake_dev d;
	struct qrt_hwrng_config c;
	qrt_source s;
	(void)state;
	memset(&d, 0, sizeof d);
	d.current = "virtio_rng.0\n";
	d.open_errno = EACCES;
	c = hw_cfg(&d);
	assert_int_equal(qrt_source_probe(&qrt_backend_hwrng, &c, why, sizeof why), QRT_EACCES);
	assert_non_null(strstr(why, "/dev/hwrng: permission denied"));
	assert_non_null(strstr(why, "virtio_rng.0"));
	assert_int_equal(open_b(&s, &qrt_backend_hwrng, &c), QRT_EACCES);
	d.open_errno = ENOENT;
	assert_int_equal(qrt_source_probe(&qrt_backend_hwrng, &c, why, sizeof why), QRT_ENODEV);
	assert_non_null(strstr(why, "No such file"));
	d.open_errno = 0;
	d.current = "none\n";
	assert_int_equal(qrt_source_probe(&qrt_backend_hwrng, &c, why, sizeof why), QRT_ENODEV);
	assert_non_null(strstr(why, "'none'"));
	/* the firmware-hub RNG is recognised by its driver name */
	d.current = "intel-rng\n";
	d.good = -1;
	assert_int_equal(qrt_source_probe(&qrt_backend_hwrng, &c, why, sizeof why), 0);
	assert_non_null(strstr(why, "intel-rng (the Intel 82802 firmware-hub RNG)"));
	/* every descriptor opened (sysfs and device) was closed again */
	assert_true(d.closes >= d.opens);
}

static void hwrng_read_faults(void **state)
{
	static const struct { int err; long good; long chunk; int want; const char *text; } cases[] = {
		{ EIO, 1024 + 10, 0, QRT_EIO, "Input/output error" },
		{ 0, 1024 + 10, 0, QRT_EIO, "short read: end of file after" },
		{ 0, 1024 + 10, 3, QRT_EIO, "short read: end of file after" },
		{ 0, 500, 0, QRT_EIO, "end of file" },      /* during start-up */
		{ EAGAIN, 1024 + 10, 0, QRT_EAGAIN, "Resource temporarily" },
	};
	size_t k;
	(void)state;
	for (k = 0; k < N_OF(cases); k++) {
		struct fake_dev d;
		struct qrt_hwrng_config c;
		qrt_source s;
		uint64_t raw[64];
		int rc;
		memset(&d, 0, sizeof d);
		d.current = "virtio_rng.0\n";
		d.read_errno = cases[k].err;
		d.good = cases[k].good;
		d.chunk = cases[k].chunk;
		c = hw_cfg(&d);
		rc = open_b(&s, &qrt_backend_hwrng, &c);
		if (cases[k].good < 1024) {
			assert_int_equal(rc, cases[k].want);
		} else {
			assert_int_equal(rc, 0);
			memset(raw, CANARY, sizeof raw);
			assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), cases[k].want);
			assert_true(all_zero(raw, sizeof raw));
		}
		assert_non_null(strstr(qrt_source_reason(&s), cases[k].text));
		qrt_source_close(&s);
	}
}

/* Short reads that keep coming are not errors: they are gathered. */
static void hwrng_short_reads_gathered(void **state)
{
	struct fake_dev d;
	struct qrt_hwrng_config c;
	qrt_source s;
	uint64_t raw[100];
	(void)state;
	memset(&d, 0, sizeof d);
	d.current = "virtio_rng.0\n";
	d.good = -1;
	d.chunk = 7;
	c = hw_cfg(&d);
	assert_int_equal(open_b(&s, &qrt_backend_hwrng, &c), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	assert_int_equal(d.delivered, 1024 + 100);
	qrt_source_close(&s);
}

/* ---- jitter ------------------------------------------------------------------ */

static void jitter_real(void **state)
{
	const qrt_source_backend *b[2] = { &qrt_backend_jitter, &qrt_backend_jitter_busy };
	int k;
	(void)state;
	for (k = 0; k < 2; k++) {
		char why[QRT_SOURCE_REASON_MAX];
		qrt_source s;
		uint64_t raw[64];
		uint8_t out[32];
		int rc;
		if (qrt_source_probe(b[k], NULL, why, sizeof why)) {
			printf("SKIP %s: %s\n", b[k]->name, why);
			continue;
		}
		rc = open_b(&s, b[k], NULL);
		if (rc == QRT_ENOTSUP || (k == 1 && rc == QRT_EHEALTH_PERMANENT)) {
			/* a coarse timer, or (busy loop only) a machine so quiet
			 * that the loop's timing fails its 0.5-bit claim: refused
			 * with a reason, which is the correct behaviour */
			printf("SKIP %s: %s\n", b[k]->name, qrt_source_reason(&s));
			qrt_source_close(&s);
			continue;
		}
		assert_int_equal(rc, 0);
		assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
		assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
		qrt_source_close(&s);
	}
}

struct clock_model {
	int kind;         /* 0 stuck, 1 coarse constant, 2 few low bytes, 3 good, 4 stops */
	uint64_t t, calls, stop_after;
};

static int mock_now(void *user, uint64_t *t)
{
	struct clock_model *m = (struct clock_model *)user;
	uint64_t k = m->calls++;
	uint64_t z = (k + 1) * UINT64_C(0x9E3779B97F4A7C15);
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	z ^= z >> 31;
	switch (m->kind) {
	case 0: break;                                      /* never advances */
	case 1: m->t += 500000; break;                      /* 1 ms tick, every delta equal */
	case 2: m->t += 1000000 + 4096 * (z % 7); break;    /* 4 kHz-granular: low byte constant */
	case 4: if (k < m->stop_after) m->t += 1000000 + (z & 0xFFFF); break;
	default: m->t += 1000000 + (z & 0xFFFF); break;
	}
	*t = m->t;
	return 0;
}

static void no_wait(void *user, uint32_t loops)
{
	(void)user;
	(void)loops;
}

/* A 10 MHz clock (QueryPerformanceCounter's usual rate) timing a busy loop
 * of which 100 iterations take one tick, with a little noise: the first
 * loop (1024 iterations, about 10 ticks) is too short to resolve, so the
 * backend must lengthen it until the timer test passes. */
struct coarse_clock {
	uint64_t t, calls;
	uint32_t last_loops, max_loops;
	uint64_t waits;
};

static int coarse_now(void *user, uint64_t *t)
{
	struct coarse_clock *m = (struct coarse_clock *)user;
	m->calls++;
	*t = m->t;
	return 0;
}

static void coarse_wait(void *user, uint32_t loops)
{
	struct coarse_clock *m = (struct coarse_clock *)user;
	uint64_t z = (++m->waits) * UINT64_C(0x9E3779B97F4A7C15);
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z ^= z >> 27;
	m->last_loops = loops;
	if (loops > m->max_loops)
		m->max_loops = loops;
	/* loops/100 ticks, plus 0..loops/800 ticks of noise */
	m->t += loops / 100u + (loops >= 800u ? z % (loops / 800u + 1u) : 0u);
}

static void jitter_timer_refused(void **state)
{
	static const char *want[] = { "did not advance", "all 64 deltas equal",
				      "distinct low bytes" };
	int kind, b;
	(void)state;
	for (b = 0; b < 2; b++) {
		for (kind = 0; kind < 3; kind++) {
			struct clock_model m;
			struct qrt_jitter_config c;
			qrt_source s;
			memset(&m, 0, sizeof m);
			memset(&c, 0, sizeof c);
			m.kind = kind;
			c.now = mock_now;
			c.wait = no_wait;
			c.user = &m;
			assert_int_equal(open_b(&s, b ? &qrt_backend_jitter_busy
						      : &qrt_backend_jitter, &c),
					 QRT_ENOTSUP);
			assert_non_null(strstr(qrt_source_reason(&s), want[kind]));
			qrt_source_close(&s);
		}
	}
}

/* A clock that ticks 10 times per busy loop whatever its length: no
 * length resolves it, so the loop doubles to its limit and is refused. */
static void ten_tick_wait(void *user, uint32_t loops)
{
	struct coarse_clock *m = (struct coarse_clock *)user;
	m->last_loops = loops;
	if (loops > m->max_loops)
		m->max_loops = loops;
	m->t += 10;
}

static void jitter_busy_adapts_to_coarse_clock(void **state)
{
	struct coarse_clock m;
	struct qrt_jitter_config c;
	qrt_source s;
	uint64_t raw[64];
	int rc;
	(void)state;
	memset(&c, 0, sizeof c);
	memset(&m, 0, sizeof m);
	c.now = coarse_now;
	c.wait = coarse_wait;
	c.user = &m;
	rc = open_b(&s, &qrt_backend_jitter_busy, &c);
	if (rc)
		fail_msg("%s", qrt_source_reason(&s));
	/* 1024 iterations are 10 ticks: refused before; now the loop grew to
	 * at least 64 ticks (6400 iterations -> 8192) and stayed there */
	assert_true(m.max_loops >= 8192u);
	assert_int_equal(m.last_loops, m.max_loops);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	assert_int_equal(m.last_loops, m.max_loops);
	qrt_source_close(&s);
	/* a clock that does not advance is refused at the first delta */
	memset(&m, 0, sizeof m);
	c.wait = no_wait;
	assert_int_equal(open_b(&s, &qrt_backend_jitter_busy, &c), QRT_ENOTSUP);
	assert_non_null(strstr(qrt_source_reason(&s), "stuck timer"));
	qrt_source_close(&s);
	/* a clock that never resolves any loop length: every doubling is
	 * tried, then it is refused, naming the longest loop */
	memset(&m, 0, sizeof m);
	c.wait = ten_tick_wait;
	assert_int_equal(open_b(&s, &qrt_backend_jitter_busy, &c), QRT_ENOTSUP);
	assert_int_equal(m.max_loops, 1024u << QRT_JITTER_BUSY_DOUBLINGS);
	assert_non_null(strstr(qrt_source_reason(&s), "with loops up to 4194304 iterations"));
	qrt_source_close(&s);
}

/* The claim the jitter sources settle at open: a clock whose deltas' low
 * byte is uniform assesses at 3-8 bits on the 1024 start-up samples, so the
 * claim is a quarter of it (the sleep variant's ceiling of 2 bits does not
 * bind), or the configured ceiling when that is lower; a clock whose deltas
 * repeat with period 64 passes the timer test (64 distinct low bytes) but
 * assesses near 0 and is refused with the numbers. */
struct pattern_clock {
	uint64_t t, calls;
	int kind; /* 0: uniform low bytes; 1: period 64 */
};

static int pattern_now(void *user, uint64_t *t)
{
	struct pattern_clock *m = (struct pattern_clock *)user;
	uint64_t k = m->calls++, z;
	if (k % 2 == 1) { /* the end of a delta: advance by the next one */
		uint64_t i = k / 2;
		z = (i + 1) * UINT64_C(0x9E3779B97F4A7C15);
		z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
		z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
		z ^= z >> 31;
		m->t += 1000000u + (m->kind == 0 ? (z & 255u) : 256u + (i % 64u) * 3u);
	}
	*t = m->t;
	return 0;
}

static void jitter_claim_measured(void **state)
{
	struct pattern_clock m;
	struct qrt_jitter_config c;
	qrt_source s;
	int k;
	(void)state;
	for (k = 0; k < 3; k++) {
		memset(&m, 0, sizeof m);
		memset(&c, 0, sizeof c);
		c.now = pattern_now;
		c.wait = no_wait;
		c.user = &m;
		m.kind = k == 2;
		if (k == 1)
			c.ceiling_millibits = 700;
		if (k < 2) {
			if (open_b(&s, &qrt_backend_jitter, &c))
				fail_msg("%s", qrt_source_reason(&s));
			assert_int_equal(s.info.assessed_samples, QRT_JITTER_ASSESS_SLEEP);
			assert_true(s.info.assessed_millibits > 3000 && s.info.assessed_millibits < 8000);
			assert_true(s.info.assessed_by >= 0);
			assert_int_equal(s.info.ceiling_millibits, k ? 700 : 2000);
			assert_int_equal(s.info.h_millibits,
					 k ? 700 : s.info.assessed_millibits / 4);
			assert_int_equal(s.samples_per_block,
					 qrt_condition_samples(s.info.h_millibits));
		} else {
			assert_int_equal(open_b(&s, &qrt_backend_jitter, &c), QRT_ENOTSUP);
			assert_non_null(strstr(qrt_source_reason(&s), "start-up assessment: "));
			assert_non_null(strstr(qrt_source_reason(&s), "below the floor of 0.030"));
		}
		qrt_source_close(&s);
	}
}

static void jitter_mock_good_then_stops(void **state)
{
	struct clock_model m;
	struct qrt_jitter_config c;
	qrt_source s;
	uint64_t raw[64];
	size_t i;
	(void)state;
	memset(&c, 0, sizeof c);
	memset(&m, 0, sizeof m);
	m.kind = 4;
	/* two clock reads per sample: calibration 64, the start-up assessment,
	 * the start-up test 1024, 64 more */
	m.stop_after = 2 * (64 + QRT_JITTER_ASSESS_SLEEP + 1024 + 64) + 20;
	c.now = mock_now;
	c.wait = no_wait;
	c.user = &m;
	if (open_b(&s, &qrt_backend_jitter, &c))
		fail_msg("%s", qrt_source_reason(&s));
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	for (i = 0; i < N_OF(raw); i++)
		assert_true(raw[i] < 256);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EIO);
	assert_true(all_zero(raw, sizeof raw));
	assert_non_null(strstr(qrt_source_reason(&s), "stuck timer"));
	qrt_source_close(&s);
}

/* ---- the OS generator ----------------------------------------------------------- */

static void os_real(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	uint64_t raw[512];
	uint8_t out[64];
	(void)state;
	if (qrt_source_probe(&qrt_backend_os, NULL, why, sizeof why))
		skip_because("os", why);
	assert_int_equal(open_b(&s, &qrt_backend_os, NULL), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	assert_false(all_zero(out, sizeof out));
	qrt_source_close(&s);
}

/* The firmware-hub backend on a hosted OS refuses with a reason. */
static void fwh_hosted_refuses(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	(void)state;
	assert_int_equal(qrt_source_probe(&qrt_backend_fwh, NULL, why, sizeof why), QRT_ENOTSUP);
	assert_non_null(strstr(why, "intel-rng"));
	assert_int_equal(open_b(&s, &qrt_backend_fwh, NULL), QRT_ENOTSUP);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(registry),
		cmocka_unit_test(rdrand_real),
		cmocka_unit_test(rdseed_real),
		cmocka_unit_test(rdrand_faults),
		cmocka_unit_test(rdrand_fault_midstream),
		cmocka_unit_test(rdrand_retry_succeeds),
		cmocka_unit_test(hwrng_real),
		cmocka_unit_test(hwrng_open_errors),
		cmocka_unit_test(hwrng_read_faults),
		cmocka_unit_test(hwrng_short_reads_gathered),
		cmocka_unit_test(jitter_real),
		cmocka_unit_test(jitter_timer_refused),
		cmocka_unit_test(jitter_busy_adapts_to_coarse_clock),
		cmocka_unit_test(jitter_claim_measured),
		cmocka_unit_test(jitter_mock_good_then_stops),
		cmocka_unit_test(os_real),
		cmocka_unit_test(fwh_hosted_refuses),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
