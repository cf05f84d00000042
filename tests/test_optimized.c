/* SPDX-License-Identifier: MIT */
/* Tests for the shipped optimized patterns (lib/sampling/optimized_tables.c): the
 * recorded discrepancies are recomputed, and each pattern beats every one
 * of 50 uniform random sets of its size on the edge discrepancy (2 above
 * N = 256, where one exact measurement takes a noticeable time) and a
 * correlated multi-jittered set, the best of the others at large N. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "qrt/discrepancy.h"
#include "qrt/optimized.h"
#include "qrt/patterns.h"

static void tables_are_what_they_claim(void **state)
{
	size_t sizes[16], count = qrt_optimized_sizes(sizes, 16), k;
	qrt_mwc g;
	(void)state;
	assert_true(count >= 7 && count <= 16);
	qrt_mwc_seed64(&g, 77);
	for (k = 0; k < count; k++) {
		size_t n = sizes[k], i, es = qrt_discrepancy_edge_topo_scratch_size(n);
		size_t ss = qrt_discrepancy_star2d_scratch_size(n);
		const double *p = NULL;
		struct qrt_optimized_info info;
		double edge, star, *r = malloc(2 * n * sizeof *r);
		void *s = malloc(es > ss ? es : ss);
		int rep, reps = n <= 256 ? 50 : 2;
		uint32_t nx = 1;
		assert_int_equal(qrt_optimized_pattern(n, &p, &info), 0);
		assert_true(info.n == n);
		if (k > 0)
			assert_true(sizes[k] > sizes[k - 1]);
		for (i = 0; i < 2 * n; i++)
			assert_true(p[i] >= 0 && p[i] <= 1);
		assert_int_equal(qrt_discrepancy_edge_topo(p, n, s, es, &edge), 0);
		assert_int_equal(qrt_discrepancy_star2d(p, n, s, ss, &star), 0);
		assert_true(fabs(edge - info.edge) < 1e-12);
		assert_true(fabs(star - info.star) < 1e-12);
		assert_true(info.seconds > 0 && info.evals > 0);
		for (rep = 0; rep < reps; rep++) {
			double v;
			for (i = 0; i < 2 * n; i++)
				r[i] = qrt_mwc_double(&g);
			assert_int_equal(qrt_discrepancy_edge_topo(r, n, s, es, &v), 0);
			assert_true(edge < v);
		}
		for (i = 1; i * i <= n; i++)
			if (n % i == 0)
				nx = (uint32_t)i;
		{
			double v;
			assert_int_equal(qrt_pattern_cmj(r, nx, (uint32_t)(n / nx), 1000), 0);
			assert_int_equal(qrt_discrepancy_edge_topo(r, n, s, es, &v), 0);
			assert_true(edge < v);
		}
		free(r);
		free(s);
	}
	{
		const double *p = NULL;
		assert_int_equal(qrt_optimized_pattern(5, &p, NULL), QRT_EINVAL);
		assert_int_equal(qrt_optimized_pattern(0, &p, NULL), QRT_EINVAL);
		assert_null(p);
		assert_int_equal(qrt_optimized_pattern(4, NULL, NULL), QRT_EINVAL);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(tables_are_what_they_claim),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
