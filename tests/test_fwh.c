/* SPDX-License-Identifier: MIT */
/* The Intel 82802 firmware-hub RNG driver (lib/entropy/fwh.c) against a
 * register-level model of the chip: present and healthy, absent, disabled
 * (the driver must enable it), never ready, slow to become ready, stuck
 * data. Register addresses and the 20 x 10 us polling budget are those of
 * Linux's drivers/char/hw_random/intel-rng.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "common/mock_source.h"

#define CANARY 0xA5

struct chip {
	uint8_t hw_status;     /* 0xFFBC015F */
	int enable_works;      /* a write of the enable bit takes effect */
	int ready_after;       /* status reads before each byte is ready; <0 never */
	int stuck;             /* data register returns one value */
	int polls_this_byte;
	uint64_t bytes, status_reads, data_reads, bad_reads, writes;
	uint64_t delay_us_total, delays;
	uint64_t seed;
};

static uint8_t chip_byte(const struct chip *c, uint64_t i)
{
	uint64_t z = (c->seed + i + 1) * UINT64_C(0x9E3779B97F4A7C15);
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	return (uint8_t)(z ^ (z >> 31));
}

static uint8_t rd8(void *user, uint32_t addr)
{
	struct chip *c = (struct chip *)user;
	switch (addr) {
	case QRT_FWH_HW_STATUS:
		return c->hw_status;
	case QRT_FWH_STATUS:
		c->status_reads++;
		if (c->ready_after < 0)
			return 0;
		if (c->polls_this_byte++ >= c->ready_after)
			return QRT_FWH_DATA_PRESENT;
		return 0;
	case QRT_FWH_DATA:
		c->data_reads++;
		c->polls_this_byte = 0;
		if (c->stuck)
			return 0x3C;
		return chip_byte(c, c->bytes++);
	default:
		c->bad_reads++;
		return 0xFF;
	}
}

static void wr8(void *user, uint32_t addr, uint8_t v)
{
	struct chip *c = (struct chip *)user;
	c->writes++;
	if (addr == QRT_FWH_HW_STATUS && c->enable_works)
		c->hw_status = v;
	else if (addr != QRT_FWH_HW_STATUS)
		c->bad_reads++;
}

static void delay(void *user, uint32_t us)
{
	struct chip *c = (struct chip *)user;
	c->delay_us_total += us;
	c->delays++;
}

static qrt_source_ctx_word mem[64];

static struct qrt_fwh_hooks hooks(struct chip *c)
{
	struct qrt_fwh_hooks h;
	h.read8 = rd8;
	h.write8 = wr8;
	h.delay_us = delay;
	h.user = c;
	return h;
}

static struct chip healthy(void)
{
	struct chip c;
	memset(&c, 0, sizeof c);
	c.hw_status = QRT_FWH_PRESENT | QRT_FWH_ENABLED;
	c.enable_works = 1;
	c.ready_after = 0;
	c.seed = 3;
	return c;
}

static void present_and_healthy(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	qrt_source s;
	uint64_t raw[200];
	uint8_t out[32];
	size_t i;
	(void)state;
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0), 0);
	assert_int_equal(c.bytes, QRT_HEALTH_STARTUP_SAMPLES);
	assert_int_equal(qrt_source_read_raw(&s, raw, 200), 0);
	for (i = 0; i < 200; i++)
		assert_int_equal(raw[i], chip_byte(&c, 1024 + i));
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	assert_int_equal(c.bytes, 1024 + 200 + 80); /* 320 bits / 4 per byte */
	assert_int_equal(c.writes, 0);
	assert_int_equal(c.bad_reads, 0);
	assert_int_equal(c.delays, 0); /* always ready: no waiting */
	qrt_source_close(&s);
}

static void disabled_gets_enabled(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	qrt_source s;
	(void)state;
	c.hw_status = QRT_FWH_PRESENT;
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0), 0);
	assert_int_equal(c.writes, 1);
	assert_int_equal(c.hw_status, QRT_FWH_PRESENT | QRT_FWH_ENABLED);
	qrt_source_close(&s);
	/* an enable that does not take */
	c = healthy();
	c.hw_status = QRT_FWH_PRESENT;
	c.enable_works = 0;
	h = hooks(&c);
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0), QRT_EIO);
	assert_non_null(strstr(qrt_source_reason(&s), "did not enable"));
	assert_int_equal(c.data_reads, 0);
}

static void absent(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	(void)state;
	c.hw_status = 0xFF & ~QRT_FWH_PRESENT; /* floating bus but no present bit */
	assert_int_equal(qrt_source_probe(&qrt_backend_fwh, &h, why, sizeof why), QRT_ENODEV);
	assert_non_null(strstr(why, "hw status 0xbf"));
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0), QRT_ENODEV);
	assert_int_equal(c.data_reads, 0);
	assert_int_equal(c.writes, 0);
}

static void never_ready(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	uint8_t b[4];
	uint32_t polls = 0;
	qrt_source s;
	(void)state;
	c.ready_after = -1;
	memset(b, CANARY, sizeof b);
	assert_int_equal(qrt_fwh_read_bytes(&h, b, sizeof b, &polls), QRT_ETIMEDOUT);
	assert_true(all_zero(b, sizeof b));
	assert_int_equal(polls, QRT_FWH_POLLS);
	assert_int_equal(c.status_reads, QRT_FWH_POLLS);
	assert_int_equal(c.delays, QRT_FWH_POLLS);
	assert_int_equal(c.delay_us_total, QRT_FWH_POLLS * QRT_FWH_POLL_US);
	assert_int_equal(c.data_reads, 0);
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0), QRT_ETIMEDOUT);
	assert_non_null(strstr(qrt_source_reason(&s), "no data after 20 polls"));
	qrt_source_close(&s);
}

/* Ready on the 20th poll is still in budget; on the 21st it is not. */
static void slow_ready_boundary(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	uint8_t b[3];
	uint32_t polls = 0;
	(void)state;
	c.ready_after = QRT_FWH_POLLS - 1;
	assert_int_equal(qrt_fwh_read_bytes(&h, b, sizeof b, &polls), 0);
	assert_int_equal(polls, 3 * QRT_FWH_POLLS);
	assert_int_equal(c.delays, 3 * (QRT_FWH_POLLS - 1));
	assert_int_equal(b[0], chip_byte(&c, 0));
	assert_int_equal(b[2], chip_byte(&c, 2));
	c = healthy();
	c.ready_after = QRT_FWH_POLLS;
	h = hooks(&c);
	memset(b, CANARY, sizeof b);
	assert_int_equal(qrt_fwh_read_bytes(&h, b, sizeof b, &polls), QRT_ETIMEDOUT);
	assert_true(all_zero(b, sizeof b));
}

static void stuck_data(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	qrt_source s;
	uint64_t raw[16];
	(void)state;
	c.stuck = 1;
	assert_int_equal(qrt_source_open(&s, &qrt_backend_fwh, &h, mem, sizeof mem, 0),
			 QRT_EHEALTH_PERMANENT);
	/* the RCT stopped it after C = 1 + ceil(30/4) = 9 identical bytes */
	assert_true(c.data_reads <= 64);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, 16), QRT_EHEALTH_PERMANENT);
	assert_true(all_zero(raw, sizeof raw));
	qrt_source_close(&s);
}

static void bad_hooks(void **state)
{
	struct chip c = healthy();
	struct qrt_fwh_hooks h = hooks(&c);
	char why[QRT_SOURCE_REASON_MAX];
	(void)state;
	h.delay_us = NULL;
	assert_int_equal(qrt_source_probe(&qrt_backend_fwh, &h, why, sizeof why), QRT_EINVAL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(present_and_healthy),
		cmocka_unit_test(disabled_gets_enabled),
		cmocka_unit_test(absent),
		cmocka_unit_test(never_ready),
		cmocka_unit_test(slow_ready_boundary),
		cmocka_unit_test(stuck_data),
		cmocka_unit_test(bad_hooks),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
