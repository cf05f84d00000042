/* SPDX-License-Identifier: MIT */
/* Tests for the spatial maps (lib/sampling/spatial.c): bijection on every cell for
 * small grids, inverse pairs on random cells up to 2^32 x 2^32, Hilbert
 * adjacency, and each map against a bit-by-bit reference. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"

static uint64_t rnd(uint64_t *s)
{
	uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* The interleave of the header, one bit at a time. */
static uint64_t ref_interleave(uint32_t a, uint32_t b, unsigned m)
{
	uint64_t v = 0;
	unsigned t;
	for (t = 0; t < m; t++) {
		v |= (uint64_t)((a >> t) & 1) << (2 * t + 1);
		v |= (uint64_t)((b >> t) & 1) << (2 * t);
	}
	return v;
}

static void all_cells_small(void **state)
{
	static unsigned char seen[1 << 16];
	int map;
	(void)state;
	for (map = 0; map < QRT_MAP_COUNT; map++) {
		unsigned m;
		for (m = 0; m <= 8; m++) {
			uint64_t n = UINT64_C(1) << (2 * m), i;
			uint32_t pj = 0, pk = 0;
			memset(seen, 0, (size_t)n);
			for (i = 0; i < n; i++) {
				uint32_t j, k;
				uint64_t back;
				assert_int_equal(qrt_map_cell(map, m, i, &j, &k), 0);
				assert_true(j < (1u << m) && k < (1u << m));
				assert_int_equal(seen[(j << m) | k], 0);
				seen[(j << m) | k] = 1;
				assert_int_equal(qrt_map_index(map, m, j, k, &back), 0);
				assert_true(back == i);
				if (map == QRT_MAP_HILBERT && i > 0) {
					uint32_t dj = j > pj ? j - pj : pj - j;
					uint32_t dk = k > pk ? k - pk : pk - k;
					assert_int_equal(dj + dk, 1);
				}
				if (map == QRT_MAP_MORTON)
					assert_true(i == ref_interleave(j, k, m));
				if (map == QRT_MAP_XOR)
					assert_true(i == ref_interleave(j, j ^ k, m));
				if (map == QRT_MAP_GRAY) {
					uint64_t g = i ^ (i >> 1);
					assert_true(g == ref_interleave(j, k, m));
				}
				pj = j;
				pk = k;
			}
			if (map == QRT_MAP_HILBERT && m > 0) {
				uint32_t j, k;
				qrt_map_cell(map, m, 0, &j, &k);
				assert_true(j == 0 && k == 0);
				qrt_map_cell(map, m, n - 1, &j, &k);
				assert_true(j == (1u << m) - 1 && k == 0);
			}
		}
	}
}

static void random_cells_large(void **state)
{
	uint64_t s = 1;
	int map;
	(void)state;
	for (map = 0; map < QRT_MAP_COUNT; map++) {
		unsigned m;
		for (m = 9; m <= 32; m++) {
			int r;
			for (r = 0; r < 2000; r++) {
				uint64_t i = m == 32 ? rnd(&s) : rnd(&s) >> (64 - 2 * m), back, next;
				uint32_t j, k, j2, k2;
				if (r == 0)
					i = 0;
				if (r == 1)
					i = m == 32 ? UINT64_MAX : (UINT64_C(1) << (2 * m)) - 1;
				assert_int_equal(qrt_map_cell(map, m, i, &j, &k), 0);
				assert_true(m == 32 || (j >> m == 0 && k >> m == 0));
				assert_int_equal(qrt_map_index(map, m, j, k, &back), 0);
				assert_true(back == i);
				/* and from the cell side */
				j2 = m == 32 ? (uint32_t)rnd(&s) : (uint32_t)(rnd(&s) >> (64 - m));
				k2 = m == 32 ? (uint32_t)rnd(&s) : (uint32_t)(rnd(&s) >> (64 - m));
				assert_int_equal(qrt_map_index(map, m, j2, k2, &back), 0);
				assert_int_equal(qrt_map_cell(map, m, back, &j, &k), 0);
				assert_true(j == j2 && k == k2);
				if (map == QRT_MAP_HILBERT && i + 1 != 0 &&
				    (m == 32 || i + 1 < (UINT64_C(1) << (2 * m)))) {
					uint32_t dj, dk;
					next = i + 1;
					assert_int_equal(qrt_map_cell(map, m, i, &j, &k), 0);
					assert_int_equal(qrt_map_cell(map, m, next, &j2, &k2), 0);
					dj = j > j2 ? j - j2 : j2 - j;
					dk = k > k2 ? k - k2 : k2 - k;
					assert_int_equal(dj + dk, 1);
				}
			}
		}
	}
}

static void errors(void **state)
{
	uint32_t j, k;
	uint64_t i;
	(void)state;
	assert_int_equal(qrt_map_cell(QRT_MAP_COUNT, 2, 0, &j, &k), QRT_EINVAL);
	assert_int_equal(qrt_map_cell(-1, 2, 0, &j, &k), QRT_EINVAL);
	assert_int_equal(qrt_map_cell(0, 33, 0, &j, &k), QRT_EINVAL);
	assert_int_equal(qrt_map_cell(0, 2, 16, &j, &k), QRT_ERANGE);
	assert_int_equal(qrt_map_cell(1, 0, 1, &j, &k), QRT_ERANGE);
	assert_int_equal(qrt_map_index(0, 2, 4, 0, &i), QRT_ERANGE);
	assert_int_equal(qrt_map_index(0, 2, 0, 4, &i), QRT_ERANGE);
	assert_int_equal(qrt_map_index(2, 33, 0, 0, &i), QRT_EINVAL);
	assert_int_equal(qrt_map_index(2, 3, 0, 0, NULL), QRT_EINVAL);
	assert_string_equal(qrt_map_name(QRT_MAP_HILBERT), "hilbert");
	assert_string_equal(qrt_map_name(QRT_MAP_XOR), "xor");
	assert_null(qrt_map_name(9));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(all_cells_small),
		cmocka_unit_test(random_cells_large),
		cmocka_unit_test(errors),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
