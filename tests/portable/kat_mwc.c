/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the MWC generator (lib/rng/mwc.c, lib/rng/mwc_lanes.c): every
 * known answer of tests/vectors/mwc_kat.h (Python big integers) on every
 * path this build has, and a bit-identity run of each path against the
 * portable reference. The cmocka twin is tests/test_mwc.c.
 */
#include <stdio.h>
#include <string.h>

#include "qrt/mwc.h"
#include "vectors/mwc_kat.h"
#include "prt.h"

typedef uint32_t (*step_fn)(qrt_mwc *);

static uint32_t step_portable(qrt_mwc *g) { return qrt_mwc_next_portable(g); }
static uint32_t step_inline(qrt_mwc *g) { return qrt_mwc_next(g); }
#ifdef QRT_MWC_HAVE_ASM
static uint32_t step_asm(qrt_mwc *g) { return qrt_mwc_next_asm(g); }
#endif

static const struct {
	const char *name;
	step_fn f;
} paths[] = {
	{ "portable", step_portable },
#ifdef QRT_MWC_HAVE_ASM
	{ "asm", step_asm },
#endif
	{ "next", step_inline },
	{ "u32", qrt_mwc_u32 },
};

static const int kernels[] = { QRT_MWC_KERNEL_PORTABLE, QRT_MWC_KERNEL_SSE2,
			       QRT_MWC_KERNEL_AVX2, QRT_MWC_KERNEL_AVX512 };

static void group2(const char *a, const char *b)
{
	char name[64];
	size_t n = strlen(a), m = strlen(b);
	if (n + 1 + m >= sizeof name)
		m = sizeof name - n - 2;
	memcpy(name, a, n);
	name[n] = '.';
	memcpy(name + n + 1, b, m);
	name[n + 1 + m] = '\0';
	prt_group(name);
}

static void check_seed(void)
{
	qrt_mwc g = QRT_MWC_INITIALIZER, before = QRT_MWC_INITIALIZER;
	prt_group("seed");
	PRT_EQ(qrt_mwc_seed(&g, 5, QRT_MWC_A), QRT_ERANGE);
	PRT_EQ(qrt_mwc_seed(&g, 5, UINT32_MAX), QRT_ERANGE);
	PRT_EQ(qrt_mwc_seed(&g, 0, 0), QRT_EDEGENERATE);
	PRT_EQ(qrt_mwc_seed(&g, UINT32_MAX, QRT_MWC_A - 1), QRT_EDEGENERATE);
	PRT_CHECK(g.x == before.x && g.c == before.c);
	PRT_EQ(qrt_mwc_seed(&g, 1, 0), 0);
	PRT_EQ(qrt_mwc_seed(&g, UINT32_MAX - 1, QRT_MWC_A - 1), 0);
	PRT_EQ(qrt_mwc_seed(&g, UINT32_MAX, QRT_MWC_A - 2), 0);
	PRT_EQ(qrt_mwc_seed(&g, 0, QRT_MWC_A - 1), 0);
	PRT_EQ(g.x, 0);
	PRT_EQ(g.c, QRT_MWC_A - 1);
	/* the fixed points really are fixed, so rejecting them matters */
	g.x = 0;
	g.c = 0;
	qrt_mwc_next_portable(&g);
	PRT_CHECK(g.x == 0 && g.c == 0);
	g.x = UINT32_MAX;
	g.c = QRT_MWC_A - 1;
	qrt_mwc_next_portable(&g);
	PRT_CHECK(g.x == UINT32_MAX && g.c == QRT_MWC_A - 1);
}

/* outputs 1..8, 1000 and 1000000 of each (x, c) vector, on one path */
static void check_xc(size_t p)
{
	size_t s;
	group2("kat_xc", paths[p].name);
	for (s = 0; s < PRT_N_OF(kat_xc); s++) {
		qrt_mwc g;
		long i;
		prt_where("vector", s);
		PRT_EQ(qrt_mwc_seed(&g, kat_xc[s].x, kat_xc[s].c), 0);
		for (i = 0; i < 8; i++)
			PRT_EQ(paths[p].f(&g), kat_xc[s].first[i]);
		for (i = 8; i < 999; i++)
			paths[p].f(&g);
		PRT_EQ(paths[p].f(&g), kat_xc[s].at1000);
		for (i = 1000; i < 999999L; i++)
			paths[p].f(&g);
		PRT_EQ(paths[p].f(&g), kat_xc[s].at1000000);
		PRT_CHECK(g.c < QRT_MWC_A);
	}
}

static void check_seed64(void)
{
	size_t i;
	qrt_mwc g, init = QRT_MWC_INITIALIZER;
	prt_group("kat_seed64");
	for (i = 0; i < PRT_N_OF(kat_seed64); i++) {
		prt_where("vector", i);
		qrt_mwc_seed64(&g, kat_seed64[i].s);
		PRT_EQ(g.x, kat_seed64[i].x);
		PRT_EQ(g.c, kat_seed64[i].c);
	}
	prt_where(NULL, 0);
	qrt_mwc_seed64(&g, 0);
	PRT_CHECK(g.x == init.x && g.c == init.c);
}

static void check_real(void)
{
	qrt_mwc g;
	int i;
	uint64_t zmax, zprev;
	prt_group("kat_double_float");
	PRT_EQ(qrt_mwc_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		PRT_EQ_DOUBLE(qrt_mwc_double(&g), kat_double[i]);
	PRT_EQ(qrt_mwc_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		PRT_EQ_DOUBLE((double)qrt_mwc_float(&g), (double)kat_float[i]);
	/* The state before z' = 5*2^32 + 0xFFFFFFFF (a^-1 = 2^32 mod p) gives
	 * the largest float, which must stay below 1 (soft-float included). */
	zmax = (UINT64_C(5) << 32) | UINT32_MAX;
	zprev = qrt_mwc_mulmod(UINT64_C(1) << 32, zmax);
	g.x = (uint32_t)zprev;
	g.c = (uint32_t)(zprev >> 32);
	PRT_EQ(qrt_mwc_float(&g), 1.0f - 1.0f / 16777216.0f);
	PRT_EQ(g.x, UINT32_MAX);
}

static void check_bounded(void)
{
	size_t i;
	qrt_mwc g, before;
	uint32_t v;
	prt_group("kat_bounded");
	for (i = 0; i < PRT_N_OF(kat_bounded); i++) {
		int j;
		prt_where("n", kat_bounded[i].n);
		qrt_mwc_seed64(&g, 7);
		for (j = 0; j < 6; j++) {
			v = UINT32_MAX;
			PRT_EQ(qrt_mwc_bounded(&g, kat_bounded[i].n, &v), 0);
			PRT_EQ(v, kat_bounded[i].v[j]);
		}
	}
	prt_where(NULL, 0);
	qrt_mwc_seed64(&g, 8);
	before = g;
	v = 12345;
	PRT_EQ(qrt_mwc_bounded(&g, 0, &v), QRT_EINVAL);
	PRT_EQ(v, 12345);
	PRT_CHECK(g.x == before.x && g.c == before.c);
}

static void check_jump(void)
{
	size_t i;
	qrt_mwc g, start, stepped;
	uint64_t k;
	long bad = 0;
	prt_group("kat_jump");
	for (i = 0; i < PRT_N_OF(kat_jump); i++) {
		prt_where("k", kat_jump[i].k);
		PRT_EQ(qrt_mwc_seed(&g, 123456789, 362436069), 0);
		qrt_mwc_jump(&g, kat_jump[i].k);
		PRT_EQ(g.x, kat_jump[i].x);
		PRT_EQ(g.c, kat_jump[i].c);
	}
	prt_where(NULL, 0);
	PRT_CHECK(KAT_PERIOD == QRT_MWC_PERIOD);
	PRT_EQ(qrt_mwc_powmod(QRT_MWC_A, QRT_MWC_PERIOD), 1);
	PRT_EQ(qrt_mwc_mulmod(QRT_MWC_A, UINT64_C(1) << 32), 1);

	/* jump(k) against k single steps */
	prt_group("jump_vs_steps");
	qrt_mwc_seed64(&start, 2024);
	stepped = start;
	for (k = 0; k <= 1000; k++) {
		g = start;
		qrt_mwc_jump(&g, k);
		if (g.x != stepped.x || g.c != stepped.c) {
			if (!bad)
				prt_where("first bad k", k);
			bad++;
		}
		qrt_mwc_next_portable(&stepped);
	}
	PRT_EQ(bad, 0);
	prt_where(NULL, 0);
	PRT_EQ(qrt_mwc_stream(&g, &start, QRT_MWC_STREAMS), QRT_ERANGE);
	PRT_EQ(qrt_mwc_stream(&g, &start, 3), 0);
	stepped = start;
	qrt_mwc_jump(&stepped, UINT64_C(3) << 40);
	PRT_CHECK(g.x == stepped.x && g.c == stepped.c);
}

/* Row-major KAT of the 32 lanes on one kernel: one big fill of 1000 rows,
 * then again row by row in uneven pieces (partial rows included). */
static void check_lanes(int kernel)
{
	static uint32_t buf[1000 * QRT_MWC_LANES];
	static const size_t pieces[] = { 1, 31, 32, 33, 5, 64, 27, 1000 };
	qrt_mwc seed, lane, j;
	qrt_mwc_lanes L;
	size_t done = 0, pi = 0;
	unsigned l;
	long bad = 0;
	int rc;
	group2("lanes", qrt_mwc_kernel_name(kernel));
	qrt_mwc_seed64(&seed, 42);
	rc = qrt_mwc_lanes_init(&L, &seed, kernel);
	if (!qrt_mwc_kernel_supported(kernel)) {
		/* not this CPU or build: it must say so, not fall back */
		PRT_EQ(rc, QRT_ENOTSUP);
		printf("     (kernel %s not supported here)\n", qrt_mwc_kernel_name(kernel));
		return;
	}
	PRT_EQ(rc, 0);
	if (kernel != QRT_MWC_KERNEL_AUTO)
		PRT_EQ(L.kernel, kernel);
	else
		PRT_CHECK(qrt_mwc_kernel_supported(L.kernel) && L.kernel != QRT_MWC_KERNEL_AUTO);
	for (l = 0; l < QRT_MWC_LANES; l++) {
		j = seed;
		qrt_mwc_jump(&j, (uint64_t)l << QRT_MWC_LANE_LOG2_SPACING);
		PRT_EQ(qrt_mwc_lanes_get(&L, l, &lane), 0);
		if (lane.x != j.x || lane.c != j.c)
			bad++;
	}
	PRT_EQ(bad, 0);
	qrt_mwc_lanes_fill(&L, buf, 1000 * QRT_MWC_LANES);
	PRT_CHECK(!memcmp(buf, kat_lanes_row0, sizeof kat_lanes_row0));
	PRT_CHECK(!memcmp(buf + QRT_MWC_LANES, kat_lanes_row1, sizeof kat_lanes_row1));
	PRT_CHECK(!memcmp(buf + 999 * QRT_MWC_LANES, kat_lanes_row999,
			  sizeof kat_lanes_row999));

	memset(buf, 0, sizeof buf);
	PRT_EQ(qrt_mwc_lanes_init(&L, &seed, kernel), 0);
	while (done < 1000 * QRT_MWC_LANES) {
		size_t n = pieces[pi++ % PRT_N_OF(pieces)] * QRT_MWC_LANES;
		if (n > 1000 * QRT_MWC_LANES - done)
			n = 1000 * QRT_MWC_LANES - done;
		qrt_mwc_lanes_fill(&L, buf + done, n);
		done += n;
	}
	PRT_CHECK(!memcmp(buf, kat_lanes_row0, sizeof kat_lanes_row0));
	PRT_CHECK(!memcmp(buf + 999 * QRT_MWC_LANES, kat_lanes_row999,
			  sizeof kat_lanes_row999));
	/* a partial row of 3 is row 1000 cut short, and every lane advanced */
	qrt_mwc_lanes_fill(&L, buf, 3);
	PRT_EQ(qrt_mwc_lanes_get(&L, 31, &lane), 0);
	j = seed;
	qrt_mwc_jump(&j, (UINT64_C(31) << QRT_MWC_LANE_LOG2_SPACING) + 1001);
	PRT_CHECK(lane.x == j.x && lane.c == j.c);
	PRT_EQ(qrt_mwc_lanes_get(&L, 0, &lane), 0);
	PRT_EQ(buf[0], lane.x);
}

static void check_lanes_args(void)
{
	qrt_mwc seed = QRT_MWC_INITIALIZER, g;
	qrt_mwc_lanes L;
	prt_group("lanes.args");
	PRT_EQ(qrt_mwc_lanes_init(&L, &seed, 99), QRT_EINVAL);
	PRT_EQ(qrt_mwc_lanes_init(&L, &seed, -1), QRT_EINVAL);
	PRT_EQ(qrt_mwc_lanes_init(&L, &seed, QRT_MWC_KERNEL_PORTABLE), 0);
	PRT_EQ(qrt_mwc_lanes_get(&L, QRT_MWC_LANES, &g), QRT_EINVAL);
	PRT_CHECK(qrt_mwc_kernel_supported(QRT_MWC_KERNEL_PORTABLE));
}

/* PRT_IDENTITY_N outputs of each path against the portable step, 4 seeds. */
static void check_identity(void)
{
	uint64_t s;
	size_t p;
	prt_group("identity.scalar");
	for (p = 1; p < PRT_N_OF(paths); p++) {
		for (s = 0; s < 4; s++) {
			qrt_mwc ref, g;
			long i, bad = 0;
			qrt_mwc_seed64(&ref, s * UINT64_C(0x9e3779b97f4a7c15) + p);
			g = ref;
			for (i = 0; i < PRT_IDENTITY_N; i++)
				if (qrt_mwc_next_portable(&ref) != paths[p].f(&g))
					bad++;
			prt_where(paths[p].name, s);
			PRT_EQ(bad, 0);
			PRT_CHECK(g.x == ref.x && g.c == ref.c);
		}
	}
}

/* Each supported kernel against 32 scalar generators, PRT_IDENTITY_N
 * outputs in all, filled 64 rows at a time. */
static void check_identity_lanes(int kernel)
{
	enum { ROWS = 64 };
	static uint32_t buf[ROWS * QRT_MWC_LANES];
	qrt_mwc seed, ref[QRT_MWC_LANES];
	qrt_mwc_lanes L;
	long done, bad = 0;
	unsigned l, r;
	if (!qrt_mwc_kernel_supported(kernel))
		return;
	group2("identity.lanes", qrt_mwc_kernel_name(kernel));
	qrt_mwc_seed64(&seed, 1000 + (uint64_t)kernel);
	PRT_EQ(qrt_mwc_lanes_init(&L, &seed, kernel), 0);
	for (l = 0; l < QRT_MWC_LANES; l++)
		qrt_mwc_lanes_get(&L, l, &ref[l]);
	for (done = 0; done < PRT_IDENTITY_N; done += ROWS * QRT_MWC_LANES) {
		qrt_mwc_lanes_fill(&L, buf, ROWS * QRT_MWC_LANES);
		for (r = 0; r < ROWS; r++)
			for (l = 0; l < QRT_MWC_LANES; l++)
				if (buf[r * QRT_MWC_LANES + l] != qrt_mwc_next_portable(&ref[l]))
					bad++;
	}
	PRT_EQ(bad, 0);
	for (l = 0; l < QRT_MWC_LANES; l++) {
		qrt_mwc got;
		qrt_mwc_lanes_get(&L, l, &got);
		if (got.x != ref[l].x || got.c != ref[l].c)
			bad++;
	}
	PRT_EQ(bad, 0);
}

void prt_kat_mwc(void)
{
	size_t p, k;
	check_seed();
	for (p = 0; p < PRT_N_OF(paths); p++)
		check_xc(p);
	check_seed64();
	check_real();
	check_bounded();
	check_jump();
	check_lanes_args();
	check_lanes(QRT_MWC_KERNEL_AUTO);
	for (k = 0; k < PRT_N_OF(kernels); k++)
		check_lanes(kernels[k]);
	check_identity();
	for (k = 0; k < PRT_N_OF(kernels); k++)
		check_identity_lanes(kernels[k]);
}
