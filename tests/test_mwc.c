/* SPDX-License-Identifier: MIT */
/* Tests for the multiply-with-carry generator (lib/rng/mwc.c, lib/rng/mwc_lanes.c).
 * Known answers come from tests/vectors/mwc_vectors.py (big integers). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/mwc_kat.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

typedef uint32_t (*step_fn)(qrt_mwc *);

static uint32_t step_portable(qrt_mwc *g) { return qrt_mwc_next_portable(g); }
#ifdef QRT_MWC_HAVE_ASM
static uint32_t step_asm(qrt_mwc *g) { return qrt_mwc_next_asm(g); }
#endif

static const struct { const char *name; step_fn f; } paths[] = {
	{ "portable", step_portable },
#ifdef QRT_MWC_HAVE_ASM
	{ "asm", step_asm },
#endif
	{ "qrt_mwc_u32", qrt_mwc_u32 },
};

static void kat_every_path(void **state)
{
	size_t p, s;
	(void)state;
	for (p = 0; p < N_OF(paths); p++) {
		for (s = 0; s < N_OF(kat_xc); s++) {
			qrt_mwc g;
			uint32_t v = 0;
			int i;
			assert_int_equal(qrt_mwc_seed(&g, kat_xc[s].x, kat_xc[s].c), 0);
			for (i = 0; i < 8; i++)
				assert_int_equal(paths[p].f(&g), kat_xc[s].first[i]);
			for (i = 8; i < 1000; i++)
				v = paths[p].f(&g);
			(void)v;
			assert_int_equal(g.x, kat_xc[s].at1000);
			for (i = 1000; i < 1000000; i++)
				paths[p].f(&g);
			assert_int_equal(g.x, kat_xc[s].at1000000);
		}
	}
}

/* 10^6 outputs per path and seed, compared with the portable reference. */
static void paths_bit_identical(void **state)
{
	uint64_t s;
	(void)state;
	for (s = 0; s < 8; s++) {
		size_t p;
		for (p = 1; p < N_OF(paths); p++) {
			qrt_mwc ref, g;
			long i;
			qrt_mwc_seed64(&ref, s * 0x9e3779b97f4a7c15u);
			g = ref;
			for (i = 0; i < 1000000; i++) {
				uint32_t a = qrt_mwc_next_portable(&ref), b = paths[p].f(&g);
				if (a != b)
					fail_msg("path %s differs at seed %u output %ld", paths[p].name,
						 (unsigned)s, i);
			}
			assert_memory_equal(&ref, &g, sizeof g);
		}
	}
}

static void seed_strict(void **state)
{
	qrt_mwc g = QRT_MWC_INITIALIZER, before;
	(void)state;
	before = g;
	assert_int_equal(qrt_mwc_seed(&g, 5, QRT_MWC_A), QRT_ERANGE);
	assert_int_equal(qrt_mwc_seed(&g, 5, UINT32_MAX), QRT_ERANGE);
	assert_int_equal(qrt_mwc_seed(&g, 0, 0), QRT_EDEGENERATE);
	assert_int_equal(qrt_mwc_seed(&g, UINT32_MAX, QRT_MWC_A - 1), QRT_EDEGENERATE);
	assert_memory_equal(&g, &before, sizeof g);
	/* neighbours of the fixed points are valid and do move */
	assert_int_equal(qrt_mwc_seed(&g, 1, 0), 0);
	assert_int_equal(qrt_mwc_seed(&g, UINT32_MAX - 1, QRT_MWC_A - 1), 0);
	assert_int_equal(qrt_mwc_seed(&g, UINT32_MAX, QRT_MWC_A - 2), 0);
}

/* The fixed points really are fixed (so rejecting them matters). */
static void fixed_points_are_fixed(void **state)
{
	qrt_mwc g;
	(void)state;
	g.x = 0; g.c = 0;
	qrt_mwc_next_portable(&g);
	assert_true(g.x == 0 && g.c == 0);
	g.x = UINT32_MAX; g.c = QRT_MWC_A - 1;
	qrt_mwc_next_portable(&g);
	assert_true(g.x == UINT32_MAX && g.c == QRT_MWC_A - 1);
}

static void seed64_kat_and_valid(void **state)
{
	size_t i;
	qrt_mwc g, init = QRT_MWC_INITIALIZER, probe;
	uint64_t s = 1;
	(void)state;
	for (i = 0; i < N_OF(kat_seed64); i++) {
		qrt_mwc_seed64(&g, kat_seed64[i].s);
		assert_int_equal(g.x, kat_seed64[i].x);
		assert_int_equal(g.c, kat_seed64[i].c);
	}
	qrt_mwc_seed64(&g, 0);
	assert_memory_equal(&g, &init, sizeof g);
	for (i = 0; i < 200000; i++) {
		s = s * 6364136223846793005u + 1442695040888963407u;
		qrt_mwc_seed64(&g, s);
		assert_true(g.c < QRT_MWC_A);
		assert_int_equal(qrt_mwc_seed(&probe, g.x, g.c), 0);
	}
}

static void double_float_bounds(void **state)
{
	qrt_mwc g;
	int i;
	uint64_t zmax, zprev;
	(void)state;
	assert_int_equal(qrt_mwc_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		assert_true(qrt_mwc_double(&g) == kat_double[i]);
	assert_int_equal(qrt_mwc_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		assert_true(qrt_mwc_float(&g) == kat_float[i]);
	/* A state whose next output is 0xFFFFFFFF: step back from
	 * z' = 5*2^32 + 0xFFFFFFFF by multiplying with a^-1 = 2^32 mod p. */
	zmax = (UINT64_C(5) << 32) | UINT32_MAX;
	zprev = qrt_mwc_mulmod(UINT64_C(1) << 32, zmax);
	g.x = (uint32_t)zprev; g.c = (uint32_t)(zprev >> 32);
	assert_int_equal(qrt_mwc_next_portable(&g), UINT32_MAX);
	g.x = (uint32_t)zprev; g.c = (uint32_t)(zprev >> 32);
	{
		float f = qrt_mwc_float(&g);
		assert_true(f < 1.0f);
		assert_true(f == 1.0f - 1.0f / 16777216.0f);
	}
	/* two all-ones outputs in a row give the largest double, 1 - 2^-53 */
	{
		qrt_mwc h;
		/* find z with two consecutive 0xFFFFFFFF outputs by search is
		 * hopeless; check the arithmetic on the formula's extremes instead */
		double d = ((double)(UINT32_MAX >> 5) * 67108864.0 + (double)(UINT32_MAX >> 6)) *
			   (1.0 / 9007199254740992.0);
		assert_true(d < 1.0);
		assert_true(d == 1.0 - 1.0 / 9007199254740992.0);
		qrt_mwc_seed64(&h, 99);
		for (i = 0; i < 100000; i++) {
			double v = qrt_mwc_double(&h);
			float f = qrt_mwc_float(&h);
			assert_true(v >= 0.0 && v < 1.0);
			assert_true(f >= 0.0f && f < 1.0f);
		}
	}
}

static void bounded(void **state)
{
	size_t i;
	qrt_mwc g, before;
	uint32_t v = 12345;
	unsigned counts[3] = { 0, 0, 0 };
	(void)state;
	for (i = 0; i < N_OF(kat_bounded); i++) {
		int j;
		qrt_mwc_seed64(&g, 7);
		for (j = 0; j < 6; j++) {
			assert_int_equal(qrt_mwc_bounded(&g, kat_bounded[i].n, &v), 0);
			assert_int_equal(v, kat_bounded[i].v[j]);
			assert_true(v < kat_bounded[i].n);
		}
	}
	qrt_mwc_seed64(&g, 8);
	before = g;
	v = 12345;
	assert_int_equal(qrt_mwc_bounded(&g, 0, &v), QRT_EINVAL);
	assert_int_equal(v, 12345);
	assert_memory_equal(&g, &before, sizeof g);
	for (i = 0; i < 300000; i++) {
		assert_int_equal(qrt_mwc_bounded(&g, 3, &v), 0);
		counts[v]++;
	}
	/* each count ~ 100000 +- 258 (1 sigma); 8 sigma bounds */
	for (i = 0; i < 3; i++)
		assert_true(counts[i] > 97900 && counts[i] < 102100);
}

static void jump_kat(void **state)
{
	size_t i;
	(void)state;
	for (i = 0; i < N_OF(kat_jump); i++) {
		qrt_mwc g;
		assert_int_equal(qrt_mwc_seed(&g, 123456789, 362436069), 0);
		qrt_mwc_jump(&g, kat_jump[i].k);
		assert_int_equal(g.x, kat_jump[i].x);
		assert_int_equal(g.c, kat_jump[i].c);
	}
}

static void jump_equals_stepping(void **state)
{
	qrt_mwc stepped, jumped, start;
	uint64_t k;
	(void)state;
	qrt_mwc_seed64(&start, 2024);
	stepped = start;
	for (k = 0; k <= 3000; k++) {
		jumped = start;
		qrt_mwc_jump(&jumped, k);
		assert_memory_equal(&jumped, &stepped, sizeof jumped);
		qrt_mwc_next_portable(&stepped);
	}
	/* jump(period) is the identity, and jumps compose */
	jumped = start;
	qrt_mwc_jump(&jumped, QRT_MWC_PERIOD);
	assert_memory_equal(&jumped, &start, sizeof start);
	jumped = start;
	qrt_mwc_jump(&jumped, UINT64_C(1) << 62);
	qrt_mwc_jump(&jumped, UINT64_C(1) << 62);
	stepped = start;
	qrt_mwc_jump(&stepped, (uint64_t)((UINT64_C(1) << 63) % QRT_MWC_PERIOD));
	assert_memory_equal(&jumped, &stepped, sizeof start);
}

static void period_facts(void **state)
{
	(void)state;
	assert_true(KAT_PERIOD == QRT_MWC_PERIOD);
	assert_true(QRT_MWC_P == (uint64_t)QRT_MWC_A * (UINT64_C(1) << 32) - 1);
	/* a * 2^32 = 1 (mod p), a^period = 1, a^2 != 1 */
	assert_true(qrt_mwc_mulmod(QRT_MWC_A, UINT64_C(1) << 32) == 1);
	assert_true(qrt_mwc_powmod(QRT_MWC_A, QRT_MWC_PERIOD) == 1);
	assert_true(qrt_mwc_powmod(QRT_MWC_A, 2) != 1);
	assert_true(qrt_mwc_mulmod(QRT_MWC_P - 1, QRT_MWC_P - 1) == 1);
}

static void streams(void **state)
{
	qrt_mwc base, s1, j;
	(void)state;
	qrt_mwc_seed64(&base, 5);
	assert_int_equal(qrt_mwc_stream(&s1, &base, QRT_MWC_STREAMS), QRT_ERANGE);
	assert_int_equal(qrt_mwc_stream(&s1, &base, 0), 0);
	assert_memory_equal(&s1, &base, sizeof base);
	assert_int_equal(qrt_mwc_stream(&s1, &base, 3), 0);
	j = base;
	qrt_mwc_jump(&j, UINT64_C(3) << 40);
	assert_memory_equal(&s1, &j, sizeof j);
	assert_int_equal(qrt_mwc_stream(&s1, &base, QRT_MWC_STREAMS - 1), 0);
}

static const int kernels[] = { QRT_MWC_KERNEL_PORTABLE, QRT_MWC_KERNEL_SSE2,
			       QRT_MWC_KERNEL_AVX2, QRT_MWC_KERNEL_AVX512 };

static void lanes_kat_every_kernel(void **state)
{
	size_t k;
	static uint32_t buf[1000 * QRT_MWC_LANES];
	qrt_mwc seed;
	int tested = 0;
	(void)state;
	qrt_mwc_seed64(&seed, 42);
	for (k = 0; k < N_OF(kernels); k++) {
		qrt_mwc_lanes L;
		int rc = qrt_mwc_lanes_init(&L, &seed, kernels[k]);
		if (!qrt_mwc_kernel_supported(kernels[k])) {
			assert_int_equal(rc, QRT_ENOTSUP);
			print_message("kernel %s not supported here: skipped\n",
				      qrt_mwc_kernel_name(kernels[k]));
			continue;
		}
		assert_int_equal(rc, 0);
		assert_int_equal(L.kernel, kernels[k]);
		qrt_mwc_lanes_fill(&L, buf, 1000 * QRT_MWC_LANES);
		assert_memory_equal(buf, kat_lanes_row0, sizeof kat_lanes_row0);
		assert_memory_equal(buf + QRT_MWC_LANES, kat_lanes_row1, sizeof kat_lanes_row1);
		assert_memory_equal(buf + 999 * QRT_MWC_LANES, kat_lanes_row999,
				    sizeof kat_lanes_row999);
		tested++;
	}
	assert_true(tested >= 1);
	{
		qrt_mwc_lanes L;
		assert_int_equal(qrt_mwc_lanes_init(&L, &seed, 99), QRT_EINVAL);
		assert_int_equal(qrt_mwc_lanes_init(&L, &seed, -1), QRT_EINVAL);
		assert_int_equal(qrt_mwc_lanes_get(&L, QRT_MWC_LANES, &seed), QRT_EINVAL);
	}
}

/* Each kernel against 32 scalar reference generators: > 10^6 outputs per
 * kernel and seed, with odd call sizes so partial rows are exercised. */
static void lanes_bit_identical(void **state)
{
	enum { ROWS = 32768 + 7 };
	static uint32_t buf[ROWS * QRT_MWC_LANES];
	static const size_t chunks[] = { 1, 31, 32, 33, 64, 1000, 4095, 100000 };
	size_t k;
	uint64_t s;
	(void)state;
	for (s = 0; s < 4; s++) {
		qrt_mwc seed;
		qrt_mwc_seed64(&seed, 1000 + s);
		for (k = 0; k < N_OF(kernels); k++) {
			qrt_mwc_lanes L;
			qrt_mwc ref[QRT_MWC_LANES];
			size_t done = 0, ci = 0, r;
			unsigned l;
			if (qrt_mwc_lanes_init(&L, &seed, kernels[k]))
				continue;
			for (l = 0; l < QRT_MWC_LANES; l++) {
				qrt_mwc j = seed;
				assert_int_equal(qrt_mwc_lanes_get(&L, l, &ref[l]), 0);
				qrt_mwc_jump(&j, (uint64_t)l << QRT_MWC_LANE_LOG2_SPACING);
				assert_memory_equal(&j, &ref[l], sizeof j);
			}
			/* whole rows in uneven calls */
			while (done < ROWS * QRT_MWC_LANES) {
				size_t n = chunks[ci++ % N_OF(chunks)] * QRT_MWC_LANES;
				if (n > ROWS * QRT_MWC_LANES - done)
					n = ROWS * QRT_MWC_LANES - done;
				qrt_mwc_lanes_fill(&L, buf + done, n);
				done += n;
			}
			for (r = 0; r < ROWS; r++)
				for (l = 0; l < QRT_MWC_LANES; l++)
					if (buf[r * QRT_MWC_LANES + l] != qrt_mwc_next_portable(&ref[l]))
						fail_msg("kernel %s row %u lane %u",
							 qrt_mwc_kernel_name(kernels[k]), (unsigned)r, l);
			/* a partial row still advances every lane */
			qrt_mwc_lanes_fill(&L, buf, 5);
			for (l = 0; l < QRT_MWC_LANES; l++) {
				uint32_t v = qrt_mwc_next_portable(&ref[l]);
				qrt_mwc got;
				if (l < 5)
					assert_int_equal(buf[l], v);
				qrt_mwc_lanes_get(&L, l, &got);
				assert_memory_equal(&got, &ref[l], sizeof got);
			}
		}
	}
}

/* Large fills take the non-temporal store path when the output is aligned
 * (qrt_mwc_lanes_fill): it must give the same words as the portable kernel,
 * aligned or not, and leave the lanes in the same state. */
static void lanes_streaming_path(void **state)
{
	enum { WORDS = QRT_MWC_LANES_STREAM_BYTES / 4 + 3 * QRT_MWC_LANES + 5 };
	static uint32_t ref[WORDS], raw[WORDS + 16 + 1];
	size_t k, off;
	uint32_t *buf = raw;
	qrt_mwc seed;
	(void)state;
	/* 64-byte alignment from a static array, without C11 _Alignas */
	while ((uintptr_t)(void *)buf & 63)
		buf++;
	qrt_mwc_seed64(&seed, 77);
	for (k = 1; k < N_OF(kernels); k++) {
		for (off = 0; off < 2; off++) {
			qrt_mwc_lanes P, L;
			qrt_mwc a, b;
			unsigned l;
			if (qrt_mwc_lanes_init(&L, &seed, kernels[k]))
				continue;
			assert_int_equal(qrt_mwc_lanes_init(&P, &seed, QRT_MWC_KERNEL_PORTABLE), 0);
			qrt_mwc_lanes_fill(&P, ref, WORDS);
			/* off = 1: the output is only 4-byte aligned */
			qrt_mwc_lanes_fill(&L, buf + off, WORDS);
			if (memcmp(ref, buf + off, sizeof ref))
				fail_msg("kernel %s offset %u: streamed fill differs",
					 qrt_mwc_kernel_name(kernels[k]), (unsigned)off);
			for (l = 0; l < QRT_MWC_LANES; l++) {
				qrt_mwc_lanes_get(&P, l, &a);
				qrt_mwc_lanes_get(&L, l, &b);
				assert_memory_equal(&a, &b, sizeof a);
			}
		}
	}
}

static void errors_named(void **state)
{
	int c, d;
	(void)state;
	for (c = QRT_ERROR_LAST; c <= 0; c++) {
		assert_string_not_equal(qrt_strerror(c), "unknown error");
		assert_string_not_equal(qrt_error_name(c), "QRT_E?");
		for (d = c + 1; d <= 0; d++)
			assert_string_not_equal(qrt_strerror(c), qrt_strerror(d));
	}
	assert_string_equal(qrt_strerror(1), "unknown error");
	assert_string_equal(qrt_strerror(QRT_ERROR_LAST - 1), "unknown error");
	assert_string_equal(qrt_version(), QRT_VERSION_STRING);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(kat_every_path),
		cmocka_unit_test(paths_bit_identical),
		cmocka_unit_test(seed_strict),
		cmocka_unit_test(fixed_points_are_fixed),
		cmocka_unit_test(seed64_kat_and_valid),
		cmocka_unit_test(double_float_bounds),
		cmocka_unit_test(bounded),
		cmocka_unit_test(jump_kat),
		cmocka_unit_test(jump_equals_stepping),
		cmocka_unit_test(period_facts),
		cmocka_unit_test(streams),
		cmocka_unit_test(lanes_kat_every_kernel),
		cmocka_unit_test(lanes_bit_identical),
		cmocka_unit_test(lanes_streaming_path),
		cmocka_unit_test(errors_named),
	};
	return cmocka_run_group_tests_name("mwc", tests, NULL, NULL);
}
