/* SPDX-License-Identifier: MIT */
/* The hidapi backend (platform/hid_hidapi.c) end to end through the real
 * hidapi (hidraw), with a HID device presented by umockdev:
 * tests/umockdev/hid-rng.umockdev (by hand), hid-rng.ioctl (report
 * descriptor) and the input reports hid-*.script. `make entropy-umockdev`
 * runs it per scenario; plainly it checks the absent device is reported. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "common/mock_source.h"
#include "common/umockdev_util.h"

#define CANARY 0xA5

static qrt_source_ctx_word mem[256];

/* Data byte i of the report stream (the report ID bytes left out). */
static void expected(uint32_t seed, uint64_t *out, size_t from, size_t n)
{
	struct lcg g;
	size_t i;
	g.s = seed;
	for (i = 0; i < from + n; i++) {
		uint32_t b = lcg_next(&g) & 255;
		if (b == 32 || b == 94) /* kept out of the script: see make_recordings.py */
			b++;
		if (i >= from)
			out[i - from] = b;
	}
}

static void absent_on_this_machine(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	int rc;
	(void)state;
	if (umockdev_scenario())
		skip();
	rc = qrt_source_probe(&qrt_backend_hid, NULL, why, sizeof why);
	if (rc == 0) {
		printf("SKIP: a HID entropy device is attached: %s\n", why);
		skip();
	}
	assert_int_equal(rc, QRT_ENODEV);
	assert_non_null(strstr(why, "1209:0001"));
}

static void ok(void **state)
{
	qrt_source s;
	uint64_t raw[256], want[256];
	size_t i;
	(void)state;
	need_scenario("hid-ok");
	assert_int_equal(qrt_source_open(&s, &qrt_backend_hid, NULL, mem, sizeof mem, 0), 0);
	assert_int_equal(qrt_source_read_raw(&s, raw, 256), 0);
	expected(5, want, 1024, 256);
	for (i = 0; i < 256; i++)
		assert_int_equal(raw[i], want[i]);
	qrt_source_close(&s);
}

static void fails(const char *scenario, int code, const char *text)
{
	qrt_source s;
	uint64_t raw[256];
	need_scenario(scenario);
	assert_int_equal(qrt_source_open(&s, &qrt_backend_hid, NULL, mem, sizeof mem, 0), 0);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, 256), code);
	assert_true(all_zero(raw, sizeof raw));
	printf("%s: %s\n", scenario, qrt_source_reason(&s));
	assert_non_null(strstr(qrt_source_reason(&s), text));
	assert_int_equal(s.state, QRT_SOURCE_FAILED);
	qrt_source_close(&s);
}

/* The device stops sending (unplugged or hung): no report within the
 * timeout is permanent, and the bytes already buffered are not delivered. */
static void stops(void **state)
{
	(void)state;
	fails("hid-stop", QRT_ETIMEDOUT, "no input report within");
}

static void bad_report(void **state)
{
	(void)state;
	fails("hid-bad", QRT_EIO, "malformed report");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(absent_on_this_machine),
		cmocka_unit_test(ok),
		cmocka_unit_test(stops),
		cmocka_unit_test(bad_report),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
