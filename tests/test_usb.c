/* SPDX-License-Identifier: MIT */
/* The libusb backend (platform/usb_libusb.c) end to end through the real
 * libusb-1.0, with a ChaosKey-like device presented by umockdev:
 * tests/umockdev/chaoskey.umockdev (written by hand) and the replayed bulk
 * transfers tests/umockdev/usb-*.ioctl (tests/umockdev/make_recordings.py).
 * `make entropy-umockdev` runs this binary once per scenario; run plainly
 * (make check) it checks that this machine's absent device is reported. */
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

/* Raw sample i of a recording seeded with seed (12 bits of an LE word). */
static void expected_raw(uint32_t seed, uint64_t *out, size_t from, size_t n)
{
	struct lcg g;
	size_t i;
	g.s = seed;
	for (i = 0; i < from; i++)
		lcg_next(&g);
	for (i = 0; i < n; i++)
		out[i] = lcg_next(&g) & 0x0FFF;
}

static void absent_on_this_machine(void **state)
{
	char why[QRT_SOURCE_REASON_MAX];
	int rc;
	(void)state;
	if (umockdev_scenario() && strcmp(umockdev_scenario(), "usb-absent"))
		skip();
	rc = qrt_source_probe(&qrt_backend_usb, NULL, why, sizeof why);
	if (rc == 0) {
		printf("SKIP: a real USB entropy device is attached: %s\n", why);
		skip();
	}
	assert_int_equal(rc, QRT_ENODEV);
	assert_non_null(strstr(why, "chaoskey 1d50:60c6"));
}

static void ok(void **state)
{
	qrt_source s;
	uint64_t raw[256], want[256 + 107];
	uint8_t out[32], bytes[214], digest[32];
	size_t i;
	(void)state;
	need_scenario("usb-ok");
	assert_int_equal(qrt_source_open(&s, &qrt_backend_usb, NULL, mem, sizeof mem, 0), 0);
	assert_int_equal(s.info.sample_bits, 12);
	assert_int_equal(s.samples_per_block, 107); /* ceil(320 / 3) */
	assert_int_equal(qrt_source_read_raw(&s, raw, 256), 0);
	expected_raw(1, want, 1024, 256 + 107);
	for (i = 0; i < 256; i++)
		assert_int_equal(raw[i], want[i]);
	assert_int_equal(qrt_source_read(&s, out, sizeof out), 0);
	assert_int_equal(qrt_source_pack(want + 256, 107, 12, bytes, sizeof bytes), 0);
	qrt_sha256_digest(bytes, sizeof bytes, digest);
	assert_memory_equal(out, digest, 32);
	qrt_source_close(&s);
}

static void fails_after_good(const char *scenario, int code, const char *text)
{
	qrt_source s;
	uint64_t raw[512];
	need_scenario(scenario);
	assert_int_equal(qrt_source_open(&s, &qrt_backend_usb, NULL, mem, sizeof mem, 0), 0);
	/* 256 good samples remain, then the fault: nothing of the 256 leaks */
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, 512), code);
	assert_true(all_zero(raw, sizeof raw));
	printf("%s: %s\n", scenario, qrt_source_reason(&s));
	assert_non_null(strstr(qrt_source_reason(&s), text));
	assert_int_equal(s.state, QRT_SOURCE_FAILED);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, 8), code);
	assert_true(all_zero(raw, 8 * sizeof raw[0]));
	qrt_source_close(&s);
}

static void unplug(void **state)
{
	(void)state;
	fails_after_good("usb-unplug", QRT_ENODEV, "(unplugged)");
}

static void stall(void **state)
{
	(void)state;
	fails_after_good("usb-stall", QRT_EIO, "(endpoint stalled)");
}

static void stuck(void **state)
{
	qrt_source s;
	uint64_t raw[16];
	(void)state;
	need_scenario("usb-stuck");
	assert_int_equal(qrt_source_open(&s, &qrt_backend_usb, NULL, mem, sizeof mem, 0),
			 QRT_EHEALTH_PERMANENT);
	memset(raw, CANARY, sizeof raw);
	assert_int_equal(qrt_source_read_raw(&s, raw, 16), QRT_EHEALTH_PERMANENT);
	assert_true(all_zero(raw, sizeof raw));
	qrt_source_close(&s);
}

static void cooked_profile(void **state)
{
	struct qrt_usb_config cfg;
	qrt_source s;
	uint64_t raw[512];
	struct lcg g;
	size_t i;
	(void)state;
	need_scenario("usb-cooked");
	assert_true(qrt_usb_profile_count >= 2);
	cfg.profile = &qrt_usb_profiles[1];
	assert_int_equal(cfg.profile->endpoint, 0x85);
	assert_int_equal(qrt_source_open(&s, &qrt_backend_usb, &cfg, mem, sizeof mem, 0), 0);
	assert_int_equal(s.info.sample_bits, 8);
	assert_int_equal(qrt_source_read_raw(&s, raw, 512), 0);
	g.s = 4;
	for (i = 0; i < 1024; i++)
		lcg_next(&g);
	for (i = 0; i < 512; i++)
		assert_int_equal(raw[i], lcg_next(&g) & 255);
	qrt_source_close(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(absent_on_this_machine),
		cmocka_unit_test(ok),
		cmocka_unit_test(unplug),
		cmocka_unit_test(stall),
		cmocka_unit_test(stuck),
		cmocka_unit_test(cooked_profile),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
