/* SPDX-License-Identifier: MIT */
/* The float [0,1) contract of qrt_radical_inverse_f() in base 2 over all
 * 2^32 indices below 2^32 (lib/sampling/radical.c). About 30 s of CPU on a 4 GHz
 * core, too long for make check: run by `make check-exhaustive`. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "qrt/radical.h"

/* Every one of the 2^32 base-2 float values (the inline path that
 * qrt_radical_inverse_f(0, i) calls): below 1, and equal to the
 * 32-bit reversal rounded to nearest float (the conversion of an integer
 * below 2^32 to float rounds once, correctly, on every FPU). */
static void exhaustive_float_base2(void **state)
{
	uint64_t i;
	uint32_t bad = 0;
	(void)state;
	for (i = 0; i <= UINT64_C(0xffffffff); i++) {
		uint32_t r = (uint32_t)i;
		float f = qrt_radical_inverse2_f(i), want;
		r = ((r >> 1) & 0x55555555u) | ((r & 0x55555555u) << 1);
		r = ((r >> 2) & 0x33333333u) | ((r & 0x33333333u) << 2);
		r = ((r >> 4) & 0x0f0f0f0fu) | ((r & 0x0f0f0f0fu) << 4);
		r = ((r >> 8) & 0x00ff00ffu) | ((r & 0x00ff00ffu) << 8);
		r = (r >> 16) | (r << 16);
		want = (float)r * 0x1p-32f;
		if (want >= 1.0f)
			want = QRT_ONE_MINUS_EPS_F;
		bad += !(f < 1.0f) | (f != want);
	}
	assert_int_equal(bad, 0);
	/* the out-of-line call is the same function */
	for (i = 0; i <= UINT64_C(0xffffffff); i += 65521)
		assert_true(qrt_radical_inverse_f(0, i) == qrt_radical_inverse2_f(i));
	assert_true(qrt_radical_inverse_f(0, 0xffffffffu) == qrt_radical_inverse2_f(0xffffffffu));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(exhaustive_float_base2),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
