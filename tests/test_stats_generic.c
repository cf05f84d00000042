/* SPDX-License-Identifier: MIT */
/*
 * The portable (non-POPCNT) FIPS kernel, which x86 builds never select:
 * lib/stats/fips.c compiled here with QRT_NO_SIMD, checked against a
 * bit-by-bit count. Its qrt_fips_* definitions take the place of libqrt.a's.
 */
#define QRT_NO_SIMD 1
#include "stats/fips.c"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "qrt/mwc.h"

static void ref(const uint8_t *b, uint32_t runs[2][6], uint8_t lr[2], uint32_t *ones)
{
	int p = 0;
	memset(runs, 0, 12 * sizeof(uint32_t));
	lr[0] = lr[1] = 0;
	*ones = 0;
	while (p < 20000) {
		int v = (b[p >> 3] >> (7 - (p & 7))) & 1, len = 0;
		while (p < 20000 && ((b[p >> 3] >> (7 - (p & 7))) & 1) == v) {
			len++;
			p++;
		}
		if (v)
			*ones += (uint32_t)len;
		runs[v][len < 6 ? len - 1 : 5]++;
		if (len >= 26)
			lr[v] = 1;
	}
}

static void test_generic_kernel(void **state)
{
	uint8_t b[QRT_FIPS_BLOCK_BYTES];
	qrt_mwc g;
	int k, i;
	(void)state;
	assert_int_equal(detect_kernel(), 0);
	qrt_mwc_seed64(&g, 5);
	for (k = 0; k < 300; k++) {
		qrt_fips_counts c;
		uint32_t runs[2][6], ones;
		uint8_t lr[2];
		for (i = 0; i < QRT_FIPS_BLOCK_BYTES; i++)
			b[i] = (uint8_t)(qrt_mwc_u32(&g) >> 24);
		if (k % 3 == 1) /* long runs at a word seam and at the end */
			memset(b + 8 * (k % 300) % 2480, k & 4 ? 0xFF : 0, 4);
		if (k % 5 == 2)
			memset(b + 2496, k & 8 ? 0xFF : 0, 4);
		qrt_fips_count(b, &c);
		ref(b, runs, lr, &ones);
		assert_int_equal(c.ones, ones);
		assert_memory_equal(c.runs, runs, sizeof runs);
		assert_memory_equal(c.longrun, lr, sizeof lr);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_generic_kernel),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
