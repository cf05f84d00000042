/* SPDX-License-Identifier: MIT */
/* Tests for the MWC with output mixing (lib/rng/mwcx.c, qrt/mwcx.h).
 * Known answers come from tests/vectors/mwcx_vectors.py (big integers). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/mwcx_kat.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

typedef uint32_t (*step_fn)(qrt_mwcx *);

static uint32_t step_portable(qrt_mwcx *g) { return qrt_mwcx_next_portable(g); }
#ifdef QRT_MWCX_HAVE_ASM
static uint32_t step_asm(qrt_mwcx *g) { return qrt_mwcx_next_asm(g); }
#endif

static const struct { const char *name; step_fn f; } paths[] = {
	{ "portable", step_portable },
#ifdef QRT_MWCX_HAVE_ASM
	{ "asm", step_asm },
#endif
	{ "qrt_mwcx_u32", qrt_mwcx_u32 },
};

static void set_z(qrt_mwcx *g, uint64_t z)
{
	g->x = (uint32_t)z;
	g->c = (uint32_t)(z >> 32);
}

static void kat_every_path(void **state)
{
	size_t p, s;
	(void)state;
	for (p = 0; p < N_OF(paths); p++) {
		for (s = 0; s < N_OF(katx_xc); s++) {
			qrt_mwcx g;
			uint32_t v = 0;
			long i;
			assert_int_equal(qrt_mwcx_seed(&g, katx_xc[s].x, katx_xc[s].c), 0);
			for (i = 0; i < 8; i++)
				assert_int_equal(paths[p].f(&g), katx_xc[s].first[i]);
			for (i = 8; i < 1000; i++)
				v = paths[p].f(&g);
			assert_int_equal(v, katx_xc[s].at1000);
			for (i = 1000; i < 1000000; i++)
				v = paths[p].f(&g);
			assert_int_equal(v, katx_xc[s].at1000000);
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
			qrt_mwcx ref, g;
			long i;
			qrt_mwcx_seed64(&ref, s * UINT64_C(0x9e3779b97f4a7c15));
			g = ref;
			for (i = 0; i < 1000000; i++)
				if (qrt_mwcx_next_portable(&ref) != paths[p].f(&g))
					fail_msg("path %s differs at seed %u output %ld",
						 paths[p].name, (unsigned)s, i);
			assert_memory_equal(&ref, &g, sizeof g);
		}
	}
}

static void seed_strict(void **state)
{
	qrt_mwcx g, before;
	(void)state;
	qrt_mwcx_seed64(&g, 3);
	before = g;
	assert_int_equal(qrt_mwcx_seed(&g, 5, QRT_MWCX_A), QRT_ERANGE);
	assert_int_equal(qrt_mwcx_seed(&g, 5, UINT32_MAX), QRT_ERANGE);
	assert_int_equal(qrt_mwcx_seed(&g, 0, 0), QRT_EDEGENERATE);
	assert_int_equal(qrt_mwcx_seed(&g, UINT32_MAX, QRT_MWCX_A - 1), QRT_EDEGENERATE);
	assert_memory_equal(&g, &before, sizeof g);
	assert_int_equal(qrt_mwcx_seed(&g, 1, 0), 0);
	assert_int_equal(qrt_mwcx_seed(&g, UINT32_MAX - 1, QRT_MWCX_A - 1), 0);
	assert_int_equal(qrt_mwcx_seed(&g, UINT32_MAX, QRT_MWCX_A - 2), 0);
	/* the largest valid state, z = P - 1, steps without overflow */
	assert_int_equal(qrt_mwcx_seed(&g, UINT32_MAX - 1, QRT_MWCX_A - 1), 0);
	qrt_mwcx_next_portable(&g);
	assert_true(g.c < QRT_MWCX_A);
	assert_true((((uint64_t)g.c << 32) | g.x) ==
		    qrt_mwcx_mulmod(QRT_MWCX_P - 1, QRT_MWCX_A));
}

static void fixed_points_are_fixed(void **state)
{
	qrt_mwcx g;
	(void)state;
	g.x = 0; g.c = 0;
	qrt_mwcx_next_portable(&g);
	assert_true(g.x == 0 && g.c == 0);
	g.x = UINT32_MAX; g.c = QRT_MWCX_A - 1;
	qrt_mwcx_next_portable(&g);
	assert_true(g.x == UINT32_MAX && g.c == QRT_MWCX_A - 1);
}

static void seed64_kat_and_valid(void **state)
{
	size_t i;
	qrt_mwcx g, probe;
	uint64_t s = 1;
	(void)state;
	for (i = 0; i < N_OF(katx_seed64); i++) {
		qrt_mwcx_seed64(&g, katx_seed64[i].s);
		assert_int_equal(g.x, katx_seed64[i].x);
		assert_int_equal(g.c, katx_seed64[i].c);
	}
	for (i = 0; i < 200000; i++) {
		s = s * UINT64_C(6364136223846793005) + UINT64_C(1442695040888963407);
		qrt_mwcx_seed64(&g, s);
		assert_true(g.c < QRT_MWCX_A);
		assert_int_equal(qrt_mwcx_seed(&probe, g.x, g.c), 0);
	}
}

static void double_float_bounds(void **state)
{
	qrt_mwcx g;
	int i;
	uint64_t zprev;
	(void)state;
	assert_int_equal(qrt_mwcx_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		assert_true(qrt_mwcx_double(&g) == katx_double[i]);
	assert_int_equal(qrt_mwcx_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		assert_true(qrt_mwcx_float(&g) == katx_float[i]);
	/* A state whose next output is all ones: z' = 5*2^32 + ~5 has
	 * x' ^ c' = 0xFFFFFFFF; step back with A^-1 = 2^32 mod P. */
	zprev = qrt_mwcx_mulmod(UINT64_C(1) << 32,
				(UINT64_C(5) << 32) | (UINT32_MAX ^ 5u));
	set_z(&g, zprev);
	assert_int_equal(qrt_mwcx_next_portable(&g), UINT32_MAX);
	set_z(&g, zprev);
	assert_true(qrt_mwcx_float(&g) == 1.0f - 1.0f / 16777216.0f);
	qrt_mwcx_seed64(&g, 99);
	for (i = 0; i < 100000; i++) {
		double v = qrt_mwcx_double(&g);
		float f = qrt_mwcx_float(&g);
		assert_true(v >= 0.0 && v < 1.0);
		assert_true(f >= 0.0f && f < 1.0f);
	}
}

static void bounded(void **state)
{
	size_t i;
	qrt_mwcx g, before;
	uint32_t v = 12345;
	unsigned counts[3] = { 0, 0, 0 };
	(void)state;
	for (i = 0; i < N_OF(katx_bounded); i++) {
		int j;
		qrt_mwcx_seed64(&g, 7);
		for (j = 0; j < 6; j++) {
			assert_int_equal(qrt_mwcx_bounded(&g, katx_bounded[i].n, &v), 0);
			assert_int_equal(v, katx_bounded[i].v[j]);
		}
	}
	qrt_mwcx_seed64(&g, 8);
	before = g;
	v = 12345;
	assert_int_equal(qrt_mwcx_bounded(&g, 0, &v), QRT_EINVAL);
	assert_int_equal(v, 12345);
	assert_memory_equal(&g, &before, sizeof g);
	for (i = 0; i < 300000; i++) {
		assert_int_equal(qrt_mwcx_bounded(&g, 3, &v), 0);
		assert_true(v < 3);
		counts[v]++;
	}
	/* each count ~ 100000 +- 258 (1 sigma); 8 sigma bounds */
	for (i = 0; i < 3; i++)
		assert_true(counts[i] > 97900 && counts[i] < 102100);
}

static void jump_kat_and_mulmod(void **state)
{
	size_t i;
	(void)state;
	for (i = 0; i < N_OF(katx_jump); i++) {
		qrt_mwcx g;
		assert_int_equal(qrt_mwcx_seed(&g, 123456789, 362436069), 0);
		qrt_mwcx_jump(&g, katx_jump[i].k);
		assert_int_equal(g.x, katx_jump[i].x);
		assert_int_equal(g.c, katx_jump[i].c);
	}
	for (i = 0; i < N_OF(katx_mulmod); i++)
		assert_true(qrt_mwcx_mulmod(katx_mulmod[i].u, katx_mulmod[i].v) ==
			    katx_mulmod[i].r);
}

static void jump_equals_stepping(void **state)
{
	qrt_mwcx stepped, jumped, start;
	uint64_t k;
	(void)state;
	qrt_mwcx_seed64(&start, 2024);
	stepped = start;
	for (k = 0; k <= 3000; k++) {
		jumped = start;
		qrt_mwcx_jump(&jumped, k);
		assert_memory_equal(&jumped, &stepped, sizeof jumped);
		qrt_mwcx_next_portable(&stepped);
	}
	/* jumps compose: 2^62 + 2^62 = 2^63 (mod the period) */
	jumped = start;
	qrt_mwcx_jump(&jumped, UINT64_C(1) << 62);
	qrt_mwcx_jump(&jumped, UINT64_C(1) << 62);
	stepped = start;
	qrt_mwcx_jump(&stepped, (UINT64_C(1) << 63) % QRT_MWCX_PERIOD);
	assert_memory_equal(&jumped, &stepped, sizeof start);
}

/* The period facts, with the library's own modular product: square and
 * multiply written here, not qrt's jump (which reduces k mod the period). */
static uint64_t pow_by_hand(uint64_t b, uint64_t e)
{
	uint64_t r = 1;
	for (; e; e >>= 1, b = qrt_mwcx_mulmod(b, b))
		if (e & 1)
			r = qrt_mwcx_mulmod(r, b);
	return r;
}

static void period_facts(void **state)
{
	(void)state;
	assert_true(KATX_PERIOD == QRT_MWCX_PERIOD);
	assert_true(QRT_MWCX_P == (uint64_t)QRT_MWCX_A * (UINT64_C(1) << 32) - 1);
	assert_true(QRT_MWCX_PERIOD == (QRT_MWCX_P - 1) / 2);
	assert_true(qrt_mwcx_mulmod(QRT_MWCX_A, UINT64_C(1) << 32) == 1);
	assert_true(pow_by_hand(QRT_MWCX_A, QRT_MWCX_PERIOD) == 1);
	assert_true(pow_by_hand(QRT_MWCX_A, 2) != 1);
	assert_true(qrt_mwcx_mulmod(QRT_MWCX_P - 1, QRT_MWCX_P - 1) == 1);
}

static void streams(void **state)
{
	qrt_mwcx base, s1, j;
	(void)state;
	qrt_mwcx_seed64(&base, 5);
	assert_int_equal(qrt_mwcx_stream(&s1, &base, QRT_MWCX_STREAMS), QRT_ERANGE);
	assert_int_equal(qrt_mwcx_stream(&s1, &base, 0), 0);
	assert_memory_equal(&s1, &base, sizeof base);
	assert_int_equal(qrt_mwcx_stream(&s1, &base, 3), 0);
	j = base;
	qrt_mwcx_jump(&j, UINT64_C(3) << 40);
	assert_memory_equal(&s1, &j, sizeof j);
	assert_int_equal(qrt_mwcx_stream(&s1, &base, QRT_MWCX_STREAMS - 1), 0);
	j = base;
	qrt_mwcx_jump(&j, (uint64_t)(QRT_MWCX_STREAMS - 1) << 40);
	assert_memory_equal(&s1, &j, sizeof j);
}

static const int kernels[] = { QRT_MWC_KERNEL_PORTABLE, QRT_MWC_KERNEL_SSE2,
			       QRT_MWC_KERNEL_AVX2, QRT_MWC_KERNEL_AVX512 };

static void lanes_kat_every_kernel(void **state)
{
	static uint32_t buf[1000 * QRT_MWC_LANES];
	size_t k;
	qrt_mwcx seed;
	int tested = 0;
	(void)state;
	qrt_mwcx_seed64(&seed, 42);
	for (k = 0; k < N_OF(kernels); k++) {
		qrt_mwcx_lanes L;
		int rc = qrt_mwcx_lanes_init(&L, &seed, kernels[k]);
		if (!qrt_mwc_kernel_supported(kernels[k])) {
			assert_int_equal(rc, QRT_ENOTSUP);
			continue;
		}
		assert_int_equal(rc, 0);
		qrt_mwcx_lanes_fill(&L, buf, 1000 * QRT_MWC_LANES);
		assert_memory_equal(buf, katx_lanes_row0, sizeof katx_lanes_row0);
		assert_memory_equal(buf + QRT_MWC_LANES, katx_lanes_row1, sizeof katx_lanes_row1);
		assert_memory_equal(buf + 999 * QRT_MWC_LANES, katx_lanes_row999,
				    sizeof katx_lanes_row999);
		tested++;
	}
	assert_true(tested >= 1);
	{
		qrt_mwcx_lanes L;
		assert_int_equal(qrt_mwcx_lanes_init(&L, &seed, 99), QRT_EINVAL);
		assert_int_equal(qrt_mwcx_lanes_init(&L, &seed, -1), QRT_EINVAL);
		assert_int_equal(qrt_mwcx_lanes_init(&L, &seed, QRT_MWC_KERNEL_AUTO), 0);
		assert_int_equal(qrt_mwcx_lanes_get(&L, QRT_MWC_LANES, &seed), QRT_EINVAL);
	}
}

/* Checks n words just written by one fill call against the scalar lanes
 * ref, and steps the lanes a partial last row skipped. */
static void check_call(const uint32_t *buf, size_t n, qrt_mwcx *ref, int kernel)
{
	size_t i;
	unsigned l;
	for (i = 0; i < n; i++)
		if (buf[i] != qrt_mwcx_next_portable(&ref[i % QRT_MWC_LANES]))
			fail_msg("kernel %s word %u of %u", qrt_mwc_kernel_name(kernel),
				 (unsigned)i, (unsigned)n);
	if (n % QRT_MWC_LANES)
		for (l = (unsigned)(n % QRT_MWC_LANES); l < QRT_MWC_LANES; l++)
			qrt_mwcx_next_portable(&ref[l]);
}

/* Every kernel against 32 scalar generators: one big call through the
 * streaming path (aligned, then unaligned), then many uneven calls with
 * partial rows. */
static void lanes_bit_identical(void **state)
{
	enum { WORDS = QRT_MWC_LANES_STREAM_BYTES / 4 + 3 * QRT_MWC_LANES + 5 };
	static uint32_t raw[WORDS + 16 + 1];
	static const size_t chunks[] = { 1, 31, 32, 33, 64, 1000, 4095, 100000 };
	uint32_t *buf = raw;
	size_t k;
	(void)state;
	while ((uintptr_t)(void *)buf & 63)
		buf++;
	for (k = 0; k < N_OF(kernels); k++) {
		qrt_mwcx seed, ref[QRT_MWC_LANES], got;
		qrt_mwcx_lanes L;
		size_t done = 0, ci = 0, off;
		unsigned l;
		qrt_mwcx_seed64(&seed, 500 + k);
		if (qrt_mwcx_lanes_init(&L, &seed, kernels[k]))
			continue;
		for (l = 0; l < QRT_MWC_LANES; l++) {
			qrt_mwcx j = seed;
			qrt_mwcx_jump(&j, (uint64_t)l << QRT_MWCX_LANE_LOG2_SPACING);
			assert_int_equal(qrt_mwcx_lanes_get(&L, l, &ref[l]), 0);
			assert_memory_equal(&j, &ref[l], sizeof j);
		}
		for (off = 0; off < 2; off++) {
			qrt_mwcx_lanes_fill(&L, buf + off, WORDS);
			check_call(buf + off, WORDS, ref, kernels[k]);
		}
		while (done < 300000) {
			size_t n = chunks[ci++ % N_OF(chunks)];
			qrt_mwcx_lanes_fill(&L, buf, n);
			check_call(buf, n, ref, kernels[k]);
			done += n;
		}
		for (l = 0; l < QRT_MWC_LANES; l++) {
			qrt_mwcx_lanes_get(&L, l, &got);
			assert_memory_equal(&got, &ref[l], sizeof got);
		}
	}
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
		cmocka_unit_test(jump_kat_and_mulmod),
		cmocka_unit_test(jump_equals_stepping),
		cmocka_unit_test(period_facts),
		cmocka_unit_test(streams),
		cmocka_unit_test(lanes_kat_every_kernel),
		cmocka_unit_test(lanes_bit_identical),
	};
	return cmocka_run_group_tests_name("mwcx", tests, NULL, NULL);
}
