/* SPDX-License-Identifier: MIT */
/* SP 800-90B health tests (lib/entropy/health.c), the source wrapper's failure
 * policy (lib/entropy/source.c) and the pool (lib/entropy/pool.c), with fault injection
 * through the scripted backend in tests/common/mock_source.c. Every fault
 * case asserts that no byte derived from the faulty samples was delivered:
 * the caller's buffer, pre-filled with a canary, is all zero afterwards. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "common/mock_source.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))
#define CANARY 0xA5

static qrt_source_ctx_word ctxmem[256];

/* ---- cutoffs ------------------------------------------------------------ */

static void rct_cutoffs(void **state)
{
	uint32_t c;
	(void)state;
	/* C = 1 + ceil(30 / H) */
	assert_int_equal(qrt_health_rct_cutoff(1000, 30, &c), 0);
	assert_int_equal(c, 31);
	assert_int_equal(qrt_health_rct_cutoff(2000, 30, &c), 0);
	assert_int_equal(c, 16);
	assert_int_equal(qrt_health_rct_cutoff(3000, 30, &c), 0);
	assert_int_equal(c, 11);
	assert_int_equal(qrt_health_rct_cutoff(7000, 30, &c), 0);
	assert_int_equal(c, 6); /* 30/7 = 4.29 -> 5, +1 */
	assert_int_equal(qrt_health_rct_cutoff(500, 30, &c), 0);
	assert_int_equal(c, 61);
	assert_int_equal(qrt_health_rct_cutoff(64000, 30, &c), 0);
	assert_int_equal(c, 2);
	assert_int_equal(qrt_health_rct_cutoff(0, 30, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_rct_cutoff(1000, 0, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_rct_cutoff(1000, 61, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_rct_cutoff(1000, 30, NULL), QRT_EINVAL);
}

/* SP 800-90B Table 2 (alpha = 2^-20) and our 2^-30 values; the full table
 * is re-derived with SciPy by tests/scipy/health_cutoffs.py. */
static void apt_cutoffs(void **state)
{
	uint32_t c;
	(void)state;
	assert_int_equal(qrt_health_apt_cutoff(1024, 1000, 20, &c), 0);
	assert_int_equal(c, 589);
	assert_int_equal(qrt_health_apt_cutoff(1024, 2000, 20, &c), 0);
	assert_int_equal(c, 325);
	assert_int_equal(qrt_health_apt_cutoff(1024, 8000, 20, &c), 0);
	assert_int_equal(c, 18);
	assert_int_equal(qrt_health_apt_cutoff(512, 1000, 20, &c), 0);
	assert_int_equal(c, 311);
	assert_int_equal(qrt_health_apt_cutoff(1024, 1000, 30, &c), 0);
	assert_int_equal(c, 609);
	/* clamps: huge H -> 2, tiny H -> W */
	assert_int_equal(qrt_health_apt_cutoff(1024, 64000, 30, &c), 0);
	assert_int_equal(c, 2);
	assert_int_equal(qrt_health_apt_cutoff(1024, 1, 30, &c), 0);
	assert_int_equal(c, 1024);
	assert_int_equal(qrt_health_apt_cutoff(1, 1000, 30, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_apt_cutoff(4097, 1000, 30, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_apt_cutoff(1024, 64001, 30, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_apt_cutoff(1024, 0, 30, &c), QRT_EINVAL);
}

static void exp2_no_libm(void **state)
{
	(void)state;
	assert_true(qrt_health_exp2_neg_milli(0) == 1.0);
	assert_true(qrt_health_exp2_neg_milli(1000) == 0.5);
	assert_true(qrt_health_exp2_neg_milli(64000) == 1.0 / 18446744073709551616.0);
	/* 2^-0.5 = 0.70710678118654752440 */
	assert_true(qrt_health_exp2_neg_milli(500) - 0.70710678118654752440 < 1e-15);
	assert_true(qrt_health_exp2_neg_milli(500) - 0.70710678118654752440 > -1e-15);
	/* 2^-2.999 = 0.12508666...: 2^-3 * 2^0.001 */
	assert_true(qrt_health_exp2_neg_milli(2999) > 0.125 * 1.000693);
	assert_true(qrt_health_exp2_neg_milli(2999) < 0.125 * 1.000694);
}

static void init_rejects(void **state)
{
	qrt_health h;
	(void)state;
	assert_int_equal(qrt_health_init(&h, 0, 1000, 0), QRT_EINVAL);
	assert_int_equal(qrt_health_init(&h, 65, 1000, 0), QRT_EINVAL);
	assert_int_equal(qrt_health_init(&h, 8, 8001, 0), QRT_EINVAL);
	assert_int_equal(qrt_health_init(&h, 8, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_health_init(&h, 1, 1000, 0), 0);
	assert_int_equal(h.apt_window, 512);
	assert_int_equal(h.alpha_log2, 30);
	assert_int_equal(qrt_health_init(&h, 8, 8000, 20), 0);
	assert_int_equal(h.apt_window, 1024);
}

/* ---- the tests themselves ------------------------------------------------ */

/* Well-mixed values below `mod` (SplitMix64 of i): no predictor sees a
 * pattern in them, unlike a counter such as i % 97, which the predictor
 * test (rightly) catches. */
static uint64_t mixed(uint64_t i, uint64_t mod)
{
	uint64_t z = (i + 1u) * UINT64_C(0x9E3779B97F4A7C15);
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	return (z ^ (z >> 31)) % mod;
}

/* C-1 repeats pass, the C-th alarms exactly there. */
static void rct_fires_at_cutoff(void **state)
{
	qrt_health h;
	uint64_t s[64];
	size_t used, i;
	(void)state;
	assert_int_equal(qrt_health_init(&h, 8, 2000, 30), 0); /* C = 16 */
	for (i = 0; i < 64; i++)
		s[i] = 8 + mixed(i, 248); /* never 7 */
	for (i = 10; i < 10 + 15; i++)
		s[i] = 7;
	assert_int_equal(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_OK);
	assert_int_equal(used, 64);
	for (i = 10; i < 10 + 16; i++)
		s[i] = 7;
	assert_int_equal(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_RCT);
	assert_int_equal(used, 26);
	assert_int_equal(h.alarm_count, 1);
	/* a run split across two calls is still one run */
	assert_int_equal(qrt_health_init(&h, 8, 2000, 30), 0);
	for (i = 0; i < 64; i++)
		s[i] = 9;
	assert_int_equal(qrt_health_feed(&h, s, 8, &used), QRT_HEALTH_OK);
	assert_int_equal(qrt_health_feed(&h, s, 8, &used), QRT_HEALTH_RCT);
	assert_int_equal(used, 8);
}

/* APT: the first value of a window repeated C-1 times (never twice in a
 * row, so the RCT stays quiet) passes; C times alarms. */
static void apt_fires_at_cutoff(void **state)
{
	qrt_health h;
	static uint64_t s[1024];
	uint32_t C, i, placed;
	size_t used;
	(void)state;
	assert_int_equal(qrt_health_init(&h, 8, 4000, 30), 0);
	C = h.apt_cutoff; /* 116 */
	assert_int_equal(C, 116);
	for (placed = 0, i = 0; i < 1024; i++) {
		if (i % 2 == 0 && placed < C - 1) {
			s[i] = 200;
			placed++;
		} else {
			s[i] = mixed(i, 199); /* never 200 */
		}
	}
	assert_int_equal(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_OK);
	/* next window: one more occurrence */
	for (placed = 0, i = 0; i < 1024; i++) {
		if (i % 2 == 0 && placed < C) {
			s[i] = 200;
			placed++;
		} else {
			s[i] = mixed(i, 199);
		}
	}
	assert_int_equal(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_APT);
	assert_int_equal(used, 2 * (C - 1) + 1);
	/* the same count spread over two windows never alarms */
	assert_int_equal(qrt_health_init(&h, 8, 4000, 30), 0);
	for (i = 0; i < 1024; i++)
		s[i] = (i < 2 * (C - 1) && i % 2 == 0) ? 200 : mixed(i, 199);
	assert_int_equal(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_OK);
	assert_int_equal(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_OK);
}

/* ---- the predictor test ------------------------------------------------------ */

static void predict_cutoffs(void **state)
{
	uint32_t r, c;
	(void)state;
	/* R = ceil((15 + 30) / H) */
	assert_int_equal(qrt_health_predict_cutoffs(4000, 30, &r, &c), 0);
	assert_int_equal(r, 12);
	assert_int_equal(qrt_health_predict_cutoffs(500, 30, &r, &c), 0);
	assert_int_equal(r, 90);
	assert_int_equal(qrt_health_predict_cutoffs(11, 30, &r, &c), 0);
	assert_int_equal(r, 4091); /* the lowest claim caught within 4096 */
	/* C: one right guess of a 64-bit value at 48 bits is too many
	 * (4096 * 2^-48 < 2^-33); at 32 bits two are */
	assert_int_equal(qrt_health_predict_cutoffs(48000, 30, &r, &c), 0);
	assert_int_equal(r, 1);
	assert_int_equal(c, 1);
	assert_int_equal(qrt_health_predict_cutoffs(32000, 30, &r, &c), 0);
	assert_int_equal(r, 2);
	assert_int_equal(c, 2);
	/* 1 millibit: even 4096 of 4096 right is likelier than 2^-33 */
	assert_int_equal(qrt_health_predict_cutoffs(1, 30, &r, &c), 0);
	assert_int_equal(c, QRT_HEALTH_PREDICT_WINDOW + 1);
	assert_int_equal(qrt_health_predict_cutoffs(0, 30, &r, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_predict_cutoffs(64001, 30, &r, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_predict_cutoffs(1000, 0, &r, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_predict_cutoffs(1000, 61, &r, &c), QRT_EINVAL);
	assert_int_equal(qrt_health_predict_cutoffs(1000, 30, NULL, &c), QRT_EINVAL);
	assert_string_equal(qrt_health_predictor_name(QRT_PREDICT_STEP), "step");
	assert_null(qrt_health_predictor_name(3));
}

/* The patterns the RCT and APT never see (issue 12), each caught by the
 * predictor test within 4096 samples at its claim; then, fed on, every
 * alarm is the predictor test's. */
enum { PAT_MOD9, PAT_COUNTER, PAT_ALTERNATE, PAT_PERIOD3, PAT_PERIOD3_REPEAT };

static uint64_t pattern(int kind, uint64_t i)
{
	static const uint64_t p3[3] = { 0x21, 0x9C, 0x47 }, p3r[3] = { 0x5A, 0x5A, 0xC3 };
	switch (kind) {
	case PAT_MOD9: return i % 9;
	case PAT_COUNTER: return i & 255u;
	case PAT_ALTERNATE: return i & 1u ? 0xFF : 0x00;
	case PAT_PERIOD3: return p3[i % 3];
	default: return p3r[i % 3];
	}
}

static size_t first_alarm(int kind, uint32_t h_milli, int *alarm, uint32_t *which)
{
	static uint64_t s[QRT_HEALTH_PREDICT_WINDOW];
	qrt_health h;
	size_t i, used = 0;
	assert_int_equal(qrt_health_init(&h, 8, h_milli, 30), 0);
	for (i = 0; i < QRT_HEALTH_PREDICT_WINDOW; i++)
		s[i] = pattern(kind, i);
	*alarm = qrt_health_feed(&h, s, QRT_HEALTH_PREDICT_WINDOW, &used);
	*which = h.pred_alarm;
	return used;
}

static void predict_catches_patterns(void **state)
{
	/* at: the sample that raises the alarm, as docs/entropy.md quotes it */
	static const struct { int kind; uint32_t h; uint32_t pred; size_t at; } cases[] = {
		{ PAT_MOD9, 4000, QRT_PREDICT_SUCCESSOR, 22 },
		{ PAT_ALTERNATE, 500, QRT_PREDICT_SUCCESSOR, 93 },
		{ PAT_PERIOD3, 2000, QRT_PREDICT_SUCCESSOR, 27 },
		{ PAT_PERIOD3_REPEAT, 2000, QRT_PREDICT_PAIR, 28 },
	};
	static const uint32_t counter_claims[] = { 8000, 6000, 4000, 2000, 1000, 500,
						   100, 20, 12, 11 };
	size_t k, used;
	int alarm;
	uint32_t which;
	(void)state;
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		used = first_alarm(cases[k].kind, cases[k].h, &alarm, &which);
		assert_int_equal(alarm, QRT_HEALTH_PREDICT);
		assert_int_equal(which, cases[k].pred);
		assert_int_equal(used, cases[k].at);
	}
	/* a byte counter, down to 11 millibits (R = 4091) */
	for (k = 0; k < sizeof counter_claims / sizeof counter_claims[0]; k++) {
		uint32_t r, c;
		qrt_health_predict_cutoffs(counter_claims[k], 30, &r, &c);
		used = first_alarm(PAT_COUNTER, counter_claims[k], &alarm, &which);
		assert_int_equal(alarm, QRT_HEALTH_PREDICT);
		assert_int_equal(which, QRT_PREDICT_STEP);
		assert_int_equal(used, r + 2); /* two samples before the first guess */
	}
	/* at 10 millibits the run is too long (R = 4500) but the count (4095
	 * right of 4096, C = 4095) alarms at the window's last sample; at 9
	 * (C = 4096) nothing can in 4096 samples (the guess of sample 1 from
	 * two zeros is wrong), and no test at this false-alarm rate could
	 * below about 7.3 millibits, where a legitimate source produces any
	 * given 4096 samples with probability 2^-30 */
	used = first_alarm(PAT_COUNTER, 10, &alarm, &which);
	assert_int_equal(alarm, QRT_HEALTH_PREDICT);
	assert_int_equal(which, QRT_PREDICT_STEP | QRT_PREDICT_COUNT_FLAG);
	assert_int_equal(used, QRT_HEALTH_PREDICT_WINDOW);
	used = first_alarm(PAT_COUNTER, 9, &alarm, &which);
	assert_int_equal(alarm, QRT_HEALTH_OK);
	/* fed on (10^5 samples), the RCT and APT stay silent on all five */
	for (k = 0; k < 5; k++) {
		static const uint32_t claims[5] = { 4000, 1000, 500, 2000, 2000 };
		static uint64_t s[1000];
		qrt_health h;
		size_t i, j, alarms = 0;
		assert_int_equal(qrt_health_init(&h, 8, claims[k], 30), 0);
		for (j = 0; j < 100; j++) {
			size_t off = 0;
			for (i = 0; i < 1000; i++)
				s[i] = pattern((int)k, j * 1000 + i);
			while (off < 1000) {
				alarm = qrt_health_feed(&h, s + off, 1000 - off, &used);
				off += used;
				if (alarm != QRT_HEALTH_OK) {
					assert_int_equal(alarm, QRT_HEALTH_PREDICT);
					alarms++;
				}
			}
		}
		assert_true(alarms > 0);
	}
}

/* A run of R - 1 right guesses passes, R alarms at exactly that sample:
 * an arithmetic progression inside values the predictors never saw. */
static void predict_fires_at_run_cutoff(void **state)
{
	uint64_t s[64];
	qrt_health h;
	size_t used, i, L;
	(void)state;
	for (L = 13; L <= 14; L++) {
		assert_int_equal(qrt_health_init(&h, 8, 4000, 30), 0); /* R = 12 */
		assert_int_equal(h.pred_run_cutoff, 12);
		for (i = 0; i < 20; i++)
			s[i] = 100 + mixed(i, 100);
		for (i = 0; i < L; i++)
			s[20 + i] = 10 + 3 * i; /* the step predictor is right from the 3rd */
		for (i = 20 + L; i < 64; i++)
			s[i] = 100 + mixed(i, 100);
		if (L == 13) {
			assert_int_equal(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_OK);
		} else {
			assert_int_equal(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_PREDICT);
			assert_int_equal(used, 20 + 14);
			assert_int_equal(h.pred_alarm, QRT_PREDICT_STEP);
		}
	}
}

/* Right often but never for long: the count, not the run, alarms. A
 * 16-value cycle with every 8th sample replaced: the successor is right 6
 * times in 8, runs of at most 6, far below R = 45 at 1 bit, and the count
 * passes C = 2252 within the first window. */
static void predict_count_alarm(void **state)
{
	static uint64_t s[QRT_HEALTH_PREDICT_WINDOW];
	qrt_health h;
	size_t used, i;
	(void)state;
	assert_int_equal(qrt_health_init(&h, 8, 1000, 30), 0);
	assert_int_equal(h.pred_run_cutoff, 45);
	assert_int_equal(h.pred_count_cutoff, 2252);
	for (i = 0; i < QRT_HEALTH_PREDICT_WINDOW; i++)
		s[i] = i % 8 == 0 ? 200 + mixed(i, 56) : (i % 16) * 11;
	assert_int_equal(qrt_health_feed(&h, s, QRT_HEALTH_PREDICT_WINDOW, &used),
			 QRT_HEALTH_PREDICT);
	assert_true(h.pred_alarm & QRT_PREDICT_COUNT_FLAG);
	assert_true(used < QRT_HEALTH_PREDICT_WINDOW);
}

/* Well-mixed data at full claims: no alarm in 10^5 samples (8-bit at 8
 * bits, 64-bit at 32 bits; make entropy-health-bench runs 10^9 of the real
 * RDRAND and OS generator). */
static void predict_quiet_on_random(void **state)
{
	static uint64_t s[1000];
	qrt_health h8, h64;
	size_t i, j, used;
	(void)state;
	assert_int_equal(qrt_health_init(&h8, 8, 8000, 30), 0);
	assert_int_equal(qrt_health_init(&h64, 64, 32000, 30), 0);
	for (j = 0; j < 100; j++) {
		for (i = 0; i < 1000; i++)
			s[i] = mixed(j * 1000 + i, 256);
		assert_int_equal(qrt_health_feed(&h8, s, 1000, &used), QRT_HEALTH_OK);
		for (i = 0; i < 1000; i++)
			s[i] = mixed(j * 1000 + i, UINT64_MAX) * 2 + 1; /* odd: never 0 or all ones */
		assert_int_equal(qrt_health_feed(&h64, s, 1000, &used), QRT_HEALTH_OK);
	}
}

/* ---- the source wrapper ---------------------------------------------------- */

static struct mock_config cfg8(int fault, uint64_t at)
{
	struct mock_config c;
	memset(&c, 0, sizeof c);
	c.sample_bits = 8;
	c.h_millibits = 4000;
	c.seed = 42;
	c.fault = fault;
	c.fault_at = at;
	return c;
}

static int open_mock(qrt_source *s, const struct mock_config *c)
{
	return qrt_source_open(s, &mock_backend, c, ctxmem, sizeof ctxmem, 0);
}

static void healthy_raw_and_conditioned(void **state)
{
	struct mock_config c = cfg8(MOCK_NONE, 0);
	qrt_source s;
	uint64_t raw[300];
	uint8_t out[70], want[32];
	size_t i;
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	assert_int_equal(s.state, QRT_SOURCE_READY);
	/* the start-up samples were consumed and discarded */
	assert_int_equal(mock_produced(&s), QRT_HEALTH_STARTUP_SAMPLES);
	assert_int_equal(s.samples_discarded, QRT_HEALTH_STARTUP_SAMPLES);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	for (i = 0; i < N_OF(raw); i++)
		assert_int_equal(raw[i], mock_good(&c, 1024 + i));
	/* conditioned: 80 samples (320 bits / 4 bits) per 32-byte block */
	assert_int_equal(s.samples_per_block, 80);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	for (i = 0; i < 3; i++) {
		uint8_t bytes[80];
		size_t k;
		for (k = 0; k < 80; k++)
			bytes[k] = (uint8_t)mock_good(&c, 1024 + 300 + 80 * i + k);
		qrt_sha256_digest(bytes, 80, want);
		assert_memory_equal(out + 32 * i, want, i < 2 ? 32 : 6);
	}
	assert_int_equal(mock_produced(&s), 1024 + 300 + 240);
	qrt_source_close(&s);
	assert_int_equal(s.state, QRT_SOURCE_CLOSED);
	assert_int_equal(qrt_source_read_raw(&s, raw, 1), QRT_ESTATE);
}

static void stuck_at_startup_is_permanent(void **state)
{
	struct mock_config c = cfg8(MOCK_STUCK, 0);
	qrt_source s;
	uint8_t out[64];
	(void)state;
	assert_int_equal(open_mock(&s, &c), QRT_EHEALTH_PERMANENT);
	assert_non_null(strstr(s.reason, "repetition count"));
	assert_non_null(strstr(s.reason, "permanent"));
	/* stopped at the alarm: C = 9 identical samples */
	assert_int_equal(s.health.rct_cutoff, 9);
	memset(out, CANARY, sizeof out);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), QRT_EHEALTH_PERMANENT);
	assert_true(all_zero(out, sizeof out));
	qrt_source_close(&s);
}

static void allones_is_permanent(void **state)
{
	struct mock_config c = cfg8(MOCK_ALLONES, 100);
	qrt_source s;
	uint64_t raw[16];
	(void)state;
	assert_int_equal(open_mock(&s, &c), QRT_EHEALTH_PERMANENT);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_PERMANENT);
	assert_true(all_zero(raw, sizeof raw));
	qrt_source_close(&s);
}

/* Stuck in mid-stream: the call that sees the alarm is intermittent and
 * delivers nothing (not even its good prefix); the re-run start-up test
 * then finds the source still stuck: permanent. */
static void stuck_midstream(void **state)
{
	struct mock_config c = cfg8(MOCK_STUCK, 1024 + 200);
	qrt_source s;
	uint64_t raw[256];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_INTERMITTENT);
	assert_true(all_zero(raw, sizeof raw));
	assert_non_null(strstr(s.reason, "intermittent"));
	assert_int_equal(s.intermittent, 1);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_PERMANENT);
	assert_true(all_zero(raw, sizeof raw));
	assert_int_equal(s.state, QRT_SOURCE_FAILED);
	/* and it stays failed */
	assert_int_equal(qrt_source_read_raw(&s, raw, 1), QRT_EHEALTH_PERMANENT);
	qrt_source_close(&s);
	/* reopening a healthy source works again */
	c = cfg8(MOCK_NONE, 0);
	assert_int_equal(open_mock(&s, &c), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, 8), 0);
	qrt_source_close(&s);
}

/* A counter passes the RCT and APT; the predictor test sees it in the
 * wrapper as any other alarm: intermittent, then permanent in the re-test. */
static void counter_midstream(void **state)
{
	struct mock_config c = cfg8(MOCK_COUNTER, 1024 + 100);
	qrt_source s;
	uint64_t raw[256];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_INTERMITTENT);
	assert_true(all_zero(raw, sizeof raw));
	assert_string_equal(s.reason, "mock: predictor test: the step predictor was right 12 "
				      "times in a row (intermittent; samples discarded)");
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_PERMANENT);
	assert_non_null(strstr(s.reason, "start-up test (permanent)"));
	qrt_source_close(&s);
}

/* A short glitch: intermittent, then after a clean start-up test the source
 * delivers again, starting after the re-test's 1024 discarded samples. */
static void glitch_recovers(void **state)
{
	struct mock_config c = cfg8(MOCK_GLITCH, 1024 + 50);
	qrt_source s;
	uint64_t raw[100];
	size_t i;
	(void)state;
	c.fault_len = 9;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EHEALTH_INTERMITTENT);
	assert_true(all_zero(raw, sizeof raw));
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	/* the failed call took 64 + 36... it consumed whole chunks up to the
	 * alarm's chunk; the re-test then consumed 1024 more */
	{
		uint64_t start = mock_produced(&s) - N_OF(raw);
		for (i = 0; i < N_OF(raw); i++)
			assert_int_equal(raw[i], mock_good(&c, start + i));
		assert_true(start >= 1024 + 50 + 9 + 1024);
	}
	assert_int_equal(s.intermittent, 1);
	qrt_source_close(&s);
}

/* Conditioned output: a fault in the second block wipes the first too. */
static void conditioned_fault_wipes_all(void **state)
{
	struct mock_config c = cfg8(MOCK_STUCK, 1024 + 80 + 40);
	qrt_source s;
	uint8_t out[64];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(out, CANARY, sizeof out);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), QRT_EHEALTH_INTERMITTENT);
	assert_true(all_zero(out, sizeof out));
	qrt_source_close(&s);
}

static void eio_is_permanent(void **state)
{
	struct mock_config c = cfg8(MOCK_EIO, 1024 + 10);
	qrt_source s;
	uint64_t raw[64];
	uint8_t out[32];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EIO);
	assert_true(all_zero(raw, sizeof raw));
	assert_non_null(strstr(s.reason, "mock: I/O error at sample 1034"));
	memset(out, CANARY, sizeof out);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), QRT_EIO);
	assert_true(all_zero(out, sizeof out));
	qrt_source_close(&s);
}

static void unplug_is_permanent(void **state)
{
	struct mock_config c = cfg8(MOCK_NODEV, 1024 + 100);
	qrt_source s;
	uint8_t out[96];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(out, CANARY, sizeof out);
	/* block 1 (samples 0..79) is fine, block 2 hits the unplug */
	assert_int_equal(qrt_source_read(&s, out, sizeof out), QRT_ENODEV);
	assert_true(all_zero(out, sizeof out));
	assert_int_equal(s.state, QRT_SOURCE_FAILED);
	qrt_source_close(&s);
}

static void eio_during_startup(void **state)
{
	struct mock_config c = cfg8(MOCK_EIO, 500);
	qrt_source s;
	(void)state;
	assert_int_equal(open_mock(&s, &c), QRT_EIO);
	assert_int_equal(s.state, QRT_SOURCE_FAILED);
	qrt_source_close(&s);
}

static void eagain_is_retryable(void **state)
{
	struct mock_config c = cfg8(MOCK_EAGAIN, 1024 + 5);
	qrt_source s;
	uint64_t raw[32];
	size_t i;
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EAGAIN);
	assert_true(all_zero(raw, sizeof raw));
	assert_int_equal(s.state, QRT_SOURCE_READY);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	for (i = 0; i < N_OF(raw); i++)
		assert_int_equal(raw[i], mock_good(&c, 1024 + i));
	qrt_source_close(&s);
}

static void wide_sample_rejected(void **state)
{
	struct mock_config c = cfg8(MOCK_WIDE, 1024 + 3);
	qrt_source s;
	uint64_t raw[8];
	(void)state;
	assert_int_equal(open_mock(&s, &c), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), QRT_EIO);
	assert_true(all_zero(raw, sizeof raw));
	assert_non_null(strstr(s.reason, "wider"));
	qrt_source_close(&s);
}

static void open_argument_checks(void **state)
{
	struct mock_config c = cfg8(MOCK_NONE, 0);
	qrt_source s;
	(void)state;
	assert_int_equal(qrt_source_open(NULL, &mock_backend, &c, ctxmem, sizeof ctxmem, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&s, NULL, &c, ctxmem, sizeof ctxmem, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&s, &mock_backend, &c, NULL, sizeof ctxmem, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&s, &mock_backend, &c, (char *)ctxmem + 1, 64, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&s, &mock_backend, &c, ctxmem, 4, 0), QRT_ENOSPC);
	assert_int_equal(qrt_source_open(&s, &mock_backend, &c, ctxmem, sizeof ctxmem, 61), QRT_EINVAL);
	/* a claim above the width */
	c.h_millibits = 9000;
	assert_int_equal(open_mock(&s, &c), QRT_EINVAL);
	c = cfg8(MOCK_NONE, 0);
	c.open_rc = QRT_ENODEV;
	assert_int_equal(open_mock(&s, &c), QRT_ENODEV);
	assert_string_equal(qrt_source_reason(&s), "mock: mock: configured to be absent");
	qrt_source_close(&s);
}

/* Required fields of a backend table are checked; the optional close() may
 * be NULL (mock_backend has none, so every test here runs without it). */
static void backend_table_fields(void **state)
{
	struct mock_config c = cfg8(MOCK_NONE, 0);
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source_backend b;
	qrt_source s;
	int k;
	(void)state;
	assert_null(mock_backend.close);
	for (k = 0; k < 7; k++) {
		b = mock_backend;
		switch (k) {
		case 0: b.name = NULL; break;
		case 1: b.summary = NULL; break;
		case 2: b.ctx_size = 0; break;
		case 3: b.probe = NULL; break;
		case 4: b.open = NULL; break;
		case 5: b.read = NULL; break;
		default: break; /* complete */
		}
		if (k < 6) {
			assert_int_equal(qrt_source_probe(&b, &c, why, sizeof why), QRT_EINVAL);
			assert_int_equal(qrt_source_open(&s, &b, &c, ctxmem, sizeof ctxmem, 0),
					 QRT_EINVAL);
		} else {
			assert_int_equal(qrt_source_probe(&b, &c, why, sizeof why), 0);
			assert_int_equal(qrt_source_open(&s, &b, &c, ctxmem, sizeof ctxmem, 0), 0);
		}
		qrt_source_close(&s);
	}
}

static void binary_source(void **state)
{
	struct mock_config c = cfg8(MOCK_NONE, 0);
	qrt_source s;
	uint64_t raw[600];
	(void)state;
	c.sample_bits = 1;
	c.h_millibits = 900;
	assert_int_equal(open_mock(&s, &c), 0);
	assert_int_equal(s.health.apt_window, 512);
	assert_int_equal(qrt_source_read_raw(&s, raw, N_OF(raw)), 0);
	qrt_source_close(&s);
}

static void pack_widths(void **state)
{
	uint64_t v[2] = { 0x0ABC, 0x0123 };
	uint8_t b[8];
	(void)state;
	assert_int_equal(qrt_source_sample_bytes(1), 1);
	assert_int_equal(qrt_source_sample_bytes(12), 2);
	assert_int_equal(qrt_source_sample_bytes(17), 4);
	assert_int_equal(qrt_source_sample_bytes(64), 8);
	assert_int_equal(qrt_source_pack(v, 2, 12, b, 4), 0);
	assert_int_equal(b[0], 0xBC);
	assert_int_equal(b[1], 0x0A);
	assert_int_equal(b[2], 0x23);
	assert_int_equal(b[3], 0x01);
	assert_int_equal(qrt_source_pack(v, 2, 12, b, 3), QRT_ENOSPC);
	assert_int_equal(qrt_source_pack(v, 2, 0, b, 8), QRT_EINVAL);
}

/* ---- pool ------------------------------------------------------------------ */

static qrt_source_ctx_word ctx2[256];

static void pool_combines_and_reports(void **state)
{
	struct mock_config a = cfg8(MOCK_NONE, 0), b = cfg8(MOCK_EIO, 1024 + 10);
	qrt_source sa, sb;
	qrt_pool p;
	uint8_t out[32], want[32], part[32];
	qrt_sha256 h;
	qrt_mwc g;
	size_t k;
	(void)state;
	b.seed = 7;
	assert_int_equal(open_mock(&sa, &a), 0);
	assert_int_equal(qrt_source_open(&sb, &mock_backend, &b, ctx2, sizeof ctx2, 0), 0);
	qrt_pool_init(&p);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), QRT_EINVAL);
	assert_int_equal(qrt_pool_add(&p, &sa), 0);
	assert_int_equal(qrt_pool_add(&p, &sb), 0);
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 0);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), 0);
	/* b left (EIO): reported once */
	{
		uint32_t left = 99, back = 99;
		assert_int_equal(qrt_pool_changes(&p, &left, &back), 2);
		assert_int_equal(left, 2);
		assert_int_equal(back, 0);
		assert_int_equal(p.left_status[1], QRT_EIO);
	}
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 0);
	assert_non_null(strstr(qrt_source_reason(p.src[1]), "I/O error"));
	/* only a delivered: SHA-256("mock\0" || block of a) */
	assert_int_equal(p.contributed_mask, 1);
	assert_int_equal(qrt_pool_contributors(&p), 1);
	assert_int_equal(p.status[1], QRT_EIO);
	{
		uint8_t bytes[80];
		for (k = 0; k < 80; k++)
			bytes[k] = (uint8_t)mock_good(&a, 1024 + k);
		qrt_sha256_digest(bytes, 80, part);
	}
	qrt_sha256_init(&h);
	qrt_sha256_update(&h, "mock", 5);
	qrt_sha256_update(&h, part, 32);
	qrt_sha256_final(&h, want);
	assert_memory_equal(out, want, 32);
	/* demanding two sources fails without output; no new change */
	assert_int_equal(qrt_pool_set_min(&p, 0), QRT_EINVAL);
	assert_int_equal(qrt_pool_set_min(&p, QRT_POOL_MAX + 1), QRT_EINVAL);
	assert_int_equal(qrt_pool_set_min(NULL, 1), QRT_EINVAL);
	assert_int_equal(qrt_pool_set_min(&p, 2), 0);
	memset(out, CANARY, sizeof out);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), QRT_ENODEV);
	assert_true(all_zero(out, sizeof out));
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 0);
	assert_int_equal(qrt_pool_set_min(&p, 1), 0);
	g.x = 1;
	g.c = 2;
	assert_int_equal(qrt_pool_seed_mwc(&p, &g), 0);
	assert_false(g.x == 1 && g.c == 2);
	assert_true(g.c < QRT_MWC_A);
	qrt_source_close(&sa);
	/* no source left: ENODEV, generator unchanged; a left too */
	{
		qrt_mwc before = g;
		assert_int_equal(qrt_pool_seed_mwc(&p, &g), QRT_ENODEV);
		assert_memory_equal(&before, &g, sizeof g);
	}
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 1);
	{
		uint32_t left = 99, back = 99;
		assert_int_equal(qrt_pool_changes(NULL, &left, &back), 0);
		assert_int_equal(left, 0);
		assert_int_equal(back, 0);
	}
	qrt_source_close(&sb);
}

/* A glitch in one source: its block fails (intermittent), the next block
 * re-runs its start-up test and it delivers again; both changes are
 * reported once, and the blocks between carry the other source alone. */
static void pool_source_leaves_and_returns(void **state)
{
	struct mock_config a = cfg8(MOCK_NONE, 0), b = cfg8(MOCK_GLITCH, 1024 + 100);
	qrt_source sa, sb;
	qrt_pool p;
	uint8_t out[32];
	(void)state;
	b.seed = 9;
	b.fault_len = 9;
	assert_int_equal(open_mock(&sa, &a), 0);
	assert_int_equal(qrt_source_open(&sb, &mock_backend, &b, ctx2, sizeof ctx2, 0), 0);
	qrt_pool_init(&p);
	assert_int_equal(qrt_pool_add(&p, &sa), 0);
	assert_int_equal(qrt_pool_add(&p, &sb), 0);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), 0); /* b: 80 good samples */
	assert_int_equal(p.contributed_mask, 3);
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 0);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), 0); /* b: the glitch */
	assert_int_equal(p.contributed_mask, 1);
	assert_int_equal(p.status[1], QRT_EHEALTH_INTERMITTENT);
	{
		uint32_t left, back;
		assert_int_equal(qrt_pool_changes(&p, &left, &back), 2);
		assert_int_equal(left, 2);
		assert_int_equal(back, 0);
	}
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), 0); /* b: re-test, back */
	assert_int_equal(p.contributed_mask, 3);
	{
		uint32_t left, back;
		assert_int_equal(qrt_pool_changes(&p, &left, &back), 2);
		assert_int_equal(left, 0);
		assert_int_equal(back, 2);
	}
	assert_int_equal(qrt_pool_changes(&p, NULL, NULL), 0);
	qrt_source_close(&sa);
	qrt_source_close(&sb);
}

/* The same glitch inside one read of many blocks: the departure is not
 * lost because the source is back by the read's end; both are reported,
 * with the departure's error. */
static void pool_leave_and_return_in_one_read(void **state)
{
	struct mock_config a = cfg8(MOCK_NONE, 0), b = cfg8(MOCK_GLITCH, 1024 + 100);
	qrt_source sa, sb;
	qrt_pool p;
	uint8_t out[32 * 8];
	uint32_t left, back;
	(void)state;
	b.seed = 9;
	b.fault_len = 9;
	assert_int_equal(open_mock(&sa, &a), 0);
	assert_int_equal(qrt_source_open(&sb, &mock_backend, &b, ctx2, sizeof ctx2, 0), 0);
	qrt_pool_init(&p);
	assert_int_equal(qrt_pool_add(&p, &sa), 0);
	assert_int_equal(qrt_pool_add(&p, &sb), 0);
	assert_int_equal(qrt_pool_read(&p, out, sizeof out), 0); /* 8 blocks: glitch, back */
	assert_int_equal(p.contributed_mask, 3);
	assert_int_equal(qrt_pool_changes(&p, &left, &back), 2);
	assert_int_equal(left, 2);
	assert_int_equal(back, 2);
	assert_int_equal(p.left_status[1], QRT_EHEALTH_INTERMITTENT);
	assert_non_null(strstr(qrt_source_reason(p.src[1]), "test"));
	assert_int_equal(qrt_pool_changes(&p, &left, &back), 0);
	assert_int_equal(left, 0);
	assert_int_equal(back, 0);
	qrt_source_close(&sa);
	qrt_source_close(&sb);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(rct_cutoffs),
		cmocka_unit_test(apt_cutoffs),
		cmocka_unit_test(exp2_no_libm),
		cmocka_unit_test(init_rejects),
		cmocka_unit_test(rct_fires_at_cutoff),
		cmocka_unit_test(apt_fires_at_cutoff),
		cmocka_unit_test(predict_cutoffs),
		cmocka_unit_test(predict_catches_patterns),
		cmocka_unit_test(predict_fires_at_run_cutoff),
		cmocka_unit_test(predict_count_alarm),
		cmocka_unit_test(predict_quiet_on_random),
		cmocka_unit_test(healthy_raw_and_conditioned),
		cmocka_unit_test(stuck_at_startup_is_permanent),
		cmocka_unit_test(allones_is_permanent),
		cmocka_unit_test(stuck_midstream),
		cmocka_unit_test(counter_midstream),
		cmocka_unit_test(glitch_recovers),
		cmocka_unit_test(conditioned_fault_wipes_all),
		cmocka_unit_test(eio_is_permanent),
		cmocka_unit_test(unplug_is_permanent),
		cmocka_unit_test(eio_during_startup),
		cmocka_unit_test(eagain_is_retryable),
		cmocka_unit_test(wide_sample_rejected),
		cmocka_unit_test(open_argument_checks),
		cmocka_unit_test(backend_table_fields),
		cmocka_unit_test(binary_source),
		cmocka_unit_test(pack_widths),
		cmocka_unit_test(pool_combines_and_reports),
		cmocka_unit_test(pool_source_leaves_and_returns),
		cmocka_unit_test(pool_leave_and_return_in_one_read),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
