/* SPDX-License-Identifier: MIT */
/* Tests for Halton and Hammersley points (lib/halton.c) and, when built,
 * Sobol' and PMJ02 (lib/sampling/sobol.c, lib/sampling/pmj02.c). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/radical_kat.h"
#include "vectors/sobol_kat.h"
#include <stdlib.h>

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static uint64_t dbits(double d)
{
	uint64_t u;
	memcpy(&u, &d, 8);
	return u;
}

static void halton_is_radical_inverse(void **state)
{
	static double out[QRT_HALTON_MAX_DIM];
	uint64_t idx[] = { 0, 1, 2, 3, 1000, UINT64_C(0xffffffff), UINT64_C(0x100000000),
			   UINT64_MAX - 1, UINT64_MAX };
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(idx); a++) {
		unsigned d;
		assert_int_equal(qrt_halton(idx[a], QRT_HALTON_MAX_DIM, 0, 0, out), 0);
		for (d = 0; d < QRT_HALTON_MAX_DIM; d++) {
			assert_true(out[d] == qrt_radical_inverse(d, idx[a]));
			assert_true(out[d] >= 0.0 && out[d] < 1.0);
		}
		assert_int_equal(qrt_halton(idx[a], 8, QRT_SCRAMBLE_OWEN, 3, out), 0);
		for (d = 0; d < 8; d++)
			assert_true(out[d] == qrt_radical_inverse_scrambled(d, idx[a], 2, 3 + d));
	}
	assert_int_equal(qrt_halton(0, 0, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_halton(0, QRT_HALTON_MAX_DIM + 1, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_halton(0, 2, 3, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_halton(0, 2, 0, 0, NULL), QRT_EINVAL);
}

static void hammersley_first_coordinate(void **state)
{
	double out[4];
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(ratio_kat); a++) {
		assert_int_equal(qrt_hammersley(ratio_kat[a].i, ratio_kat[a].n, 3, 0, 0, out), 0);
		if (dbits(out[0]) != ratio_kat[a].dbits)
			print_error("%llu/%llu: %a\n", (unsigned long long)ratio_kat[a].i,
				    (unsigned long long)ratio_kat[a].n, out[0]);
		assert_true(dbits(out[0]) == ratio_kat[a].dbits);
		assert_true(out[1] == qrt_radical_inverse(0, ratio_kat[a].i));
		assert_true(out[2] == qrt_radical_inverse(1, ratio_kat[a].i));
	}
	/* N = 1: the single point is the origin */
	assert_int_equal(qrt_hammersley(0, 1, 4, 0, 0, out), 0);
	assert_true(out[0] == 0.0 && out[1] == 0.0 && out[2] == 0.0 && out[3] == 0.0);
	/* the largest i/n below 1 stays below 1 */
	assert_int_equal(qrt_hammersley(UINT64_MAX - 1, UINT64_MAX, 1, 0, 0, out), 0);
	assert_true(out[0] == QRT_ONE_MINUS_EPS);
	assert_int_equal(qrt_hammersley(1, 1, 2, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_hammersley(0, 0, 2, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_hammersley(0, 5, 0, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_hammersley(0, 5, QRT_HAMMERSLEY_MAX_DIM + 1, 0, 0, out), QRT_EINVAL);
}

/* Hammersley with N = 3^6 points (not a power of two): the first
 * coordinate is i/N and the base-3 coordinate is R/N for an integer R, so
 * both times N round to distinct integers 0..N-1 (each column and each
 * base-3 stratum holds exactly one point). Rounded, not floored: the
 * rounded double times N can fall a hair below the integer. */
static void hammersley_strata(void **state)
{
	static unsigned char col[729], row[729];
	uint32_t n = 729, i; /* 3^6 */
	double p[3];
	(void)state;
	memset(col, 0, sizeof col);
	memset(row, 0, sizeof row);
	for (i = 0; i < n; i++) {
		assert_int_equal(qrt_hammersley(i, n, 3, 0, 0, p), 0);
		col[(uint32_t)(p[0] * n + 0.5)]++;
		row[(uint32_t)(p[2] * n + 0.5)]++;
	}
	for (i = 0; i < n; i++) {
		assert_int_equal(col[i], 1);
		assert_int_equal(row[i], 1);
	}
}


/* ---- Sobol' ------------------------------------------------------------- */

static void sobol_known_answers(void **state)
{
	size_t a;
	uint32_t i;
	(void)state;
	for (a = 0; a < N_OF(sobol_kat_dims); a++) {
		unsigned d = sobol_kat_dims[a];
		uint32_t x;
		for (i = 0; i < SOBOL_KAT_NPTS; i++) {
			assert_int_equal(qrt_sobol_u32(i, d, &x), 0);
			assert_int_equal(x, sobol_kat[a][i]);
			assert_true(qrt_sobol(i, d, 0, 0) == x * 0x1p-32);
		}
		assert_int_equal(qrt_sobol_u32(UINT64_C(0xffffffff), d, &x), 0);
		assert_int_equal(x, sobol_kat_last[a]);
		assert_true(qrt_sobol(UINT64_C(0xffffffff), d, 0, 0) < 1.0);
	}
	{
		uint32_t x;
		assert_int_equal(qrt_sobol_u32(UINT64_C(0x100000000), 0, &x), QRT_ERANGE);
		assert_int_equal(qrt_sobol_u32(0, QRT_SOBOL_MAX_DIM, &x), QRT_EINVAL);
		assert_true(isnan(qrt_sobol(UINT64_C(0x100000000), 0, 0, 0)));
		assert_true(isnan(qrt_sobol(0, 0, 3, 0)));
	}
}

/* (0,m,2)-net in base 2, by brute force: for every a = 0..m, the 2^a x
 * 2^(m-a) grid has exactly one of the 2^m points in each cell. */
static int is_02_net(const double *xy, unsigned m)
{
	static unsigned char cnt[1 << 16];
	uint32_t n = UINT32_C(1) << m, i;
	unsigned a;
	for (a = 0; a <= m; a++) {
		memset(cnt, 0, n);
		for (i = 0; i < n; i++) {
			uint32_t cx = (uint32_t)(xy[2 * i] * (double)(UINT32_C(1) << a));
			uint32_t cy = (uint32_t)(xy[2 * i + 1] * (double)(UINT32_C(1) << (m - a)));
			if (cx >> a || cy >> (m - a))
				return 0;
			if (cnt[(cy << a) | cx]++)
				return 0;
		}
	}
	return 1;
}

static void sobol_owen_keeps_nets(void **state)
{
	static double xy[2 << 12];
	int sc;
	(void)state;
	for (sc = 0; sc <= 2; sc++) {
		uint32_t i;
		unsigned m;
		for (i = 0; i < (1u << 12); i++) {
			xy[2 * i] = qrt_sobol(i, 0, sc, 42);
			xy[2 * i + 1] = qrt_sobol(i, 1, sc, 42);
			assert_true(xy[2 * i] < 1.0 && xy[2 * i + 1] < 1.0);
		}
		for (m = 0; m <= 12; m++)
			assert_true(is_02_net(xy, m));
		if (sc) {
			assert_true(qrt_sobol(5, 0, sc, 42) != qrt_sobol(5, 0, sc, 43));
			assert_true(qrt_sobol(5, 3, sc, 42) == qrt_sobol(5, 3, sc, 42));
		}
	}
}

/* ---- PMJ02 ---------------------------------------------------------------- */

static void pmj02_every_prefix(void **state)
{
	size_t ns[] = { 1, 2, 3, 4, 100, 1024, 4096 };
	static double xy[2 * 4096], xy2[2 * 4096];
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(ns); a++) {
		size_t n = ns[a], bytes = qrt_pmj02_scratch_size(n), i;
		void *scratch = malloc(bytes);
		unsigned m;
		uint64_t seed;
		for (seed = 0; seed < 3; seed++) {
			assert_int_equal(qrt_pmj02(xy, n, seed, scratch, bytes), 0);
			for (i = 0; i < 2 * n; i++)
				assert_true(xy[i] >= 0.0 && xy[i] < 1.0);
			for (m = 0; ((size_t)1 << m) <= n; m++) {
				if (!is_02_net(xy, m))
					print_error("n=%zu seed=%llu: prefix 2^%u not a net\n", n,
						    (unsigned long long)seed, m);
				assert_true(is_02_net(xy, m));
			}
			/* progressive: a longer run starts with the same points */
			if (n > 1) {
				assert_int_equal(qrt_pmj02(xy2, n - 1, seed, scratch, bytes), 0);
				assert_memory_equal(xy, xy2, 2 * (n - 1) * sizeof(double));
			}
		}
		free(scratch);
	}
	{
		char s[16];
		assert_int_equal(qrt_pmj02(xy, 0, 1, s, sizeof s), QRT_EINVAL);
		assert_int_equal(qrt_pmj02(xy, 4096, 1, s, sizeof s), QRT_ENOSPC);
		assert_int_equal(qrt_pmj02_scratch_size(QRT_PMJ02_MAX_POINTS + 1), 0);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(halton_is_radical_inverse),
		cmocka_unit_test(hammersley_first_coordinate),
		cmocka_unit_test(hammersley_strata),
		cmocka_unit_test(sobol_known_answers),
		cmocka_unit_test(sobol_owen_keeps_nets),
		cmocka_unit_test(pmj02_every_prefix),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
