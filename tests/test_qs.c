/* SPDX-License-Identifier: MIT */
/* Tests for the quasi-spectral sampler (lib/sampling/qs.c). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"

static int in_stratum(double x, uint32_t j, uint32_t n)
{
	return fma(x, (double)n, -(double)j) >= 0.0 &&
	       fma(x, (double)n, -(double)j - 1.0) < 0.0;
}

/* Sample s lies in the cell the map gives for s; every cell once; the
 * further dimensions are the radical inverses of s. */
static void samples_follow_the_map(void **state)
{
	static unsigned char seen[4096];
	int map, sc;
	(void)state;
	for (map = 0; map < QRT_MAP_COUNT; map++)
		for (sc = 0; sc <= 2; sc++) {
			unsigned m;
			for (m = 0; m <= 6; m++) {
				qrt_qs q;
				uint32_t spp = UINT32_C(1) << (2 * m), s, n = UINT32_C(1) << m;
				assert_int_equal(qrt_qs_init(&q, map, spp, 6, sc, 5), 0);
				memset(seen, 0, spp);
				for (s = 0; s < spp; s++) {
					double p[6];
					uint32_t j, k;
					unsigned d;
					assert_int_equal(qrt_qs_point(&q, 3, 4, s, p), 0);
					assert_int_equal(qrt_map_cell(map, m, s, &j, &k), 0);
					assert_true(in_stratum(p[0], j, n));
					assert_true(in_stratum(p[1], k, n));
					seen[j * n + k]++;
					for (d = 2; d < 6; d++) {
						double want = sc ? qrt_radical_inverse_scrambled(
									   d - 2, s, sc, 0) :
								   qrt_radical_inverse(d - 2, s);
						assert_true(p[d] >= 0.0 && p[d] < 1.0);
						if (!sc)
							assert_true(p[d] == want);
						assert_true(p[d] == qrt_qs_sample(&q, 3, 4, s, d));
					}
				}
				for (s = 0; s < spp; s++)
					assert_int_equal(seen[s], 1);
			}
		}
}

/* Scrambled dimensions differ between pixels; unscrambled ones repeat. */
static void pixels_decorrelated(void **state)
{
	qrt_qs q;
	uint32_t s, same = 0;
	(void)state;
	assert_int_equal(qrt_qs_init(&q, QRT_MAP_HILBERT, 16, 4, QRT_SCRAMBLE_OWEN, 1), 0);
	for (s = 0; s < 16; s++)
		same += qrt_qs_sample(&q, 0, 0, s, 2) == qrt_qs_sample(&q, 1, 0, s, 2);
	assert_true(same < 4);
	assert_int_equal(qrt_qs_init(&q, QRT_MAP_HILBERT, 16, 4, QRT_SCRAMBLE_NONE, 1), 0);
	for (s = 0; s < 16; s++)
		assert_true(qrt_qs_sample(&q, 0, 0, s, 3) == qrt_qs_sample(&q, 9, 7, s, 3));
	/* jitter differs between pixels */
	assert_true(qrt_qs_sample(&q, 0, 0, 1, 0) != qrt_qs_sample(&q, 1, 0, 1, 0));
}

static void errors(void **state)
{
	qrt_qs q;
	double p[4];
	(void)state;
	assert_int_equal(qrt_qs_init(&q, 0, 8, 4, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 2, 4, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 0, 4, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 16, 1, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 16, QRT_QS_MAX_DIMS + 1, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 4, 16, 4, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 16, 4, 3, 0), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, UINT32_C(1) << 30, QRT_QS_MAX_DIMS, 0, 0), 0);
	assert_true(qrt_qs_sample(&q, 0, 0, (UINT32_C(1) << 30) - 1, 1) < 1.0);
	assert_int_equal(qrt_qs_init(&q, 0, 1, 4, 0, 0), 0);
	assert_int_equal(qrt_qs_point(&q, 0, 0, 0, p), 0);
	assert_true(p[2] == 0.0 && p[3] == 0.0);
	assert_true(isnan(qrt_qs_sample(&q, 0, 0, 1, 0)));
	assert_true(isnan(qrt_qs_sample(&q, 0, 0, 0, 4)));
	assert_int_equal(qrt_qs_point(&q, 0, 0, 1, p), QRT_EINVAL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(samples_follow_the_map),
		cmocka_unit_test(pixels_decorrelated),
		cmocka_unit_test(errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
