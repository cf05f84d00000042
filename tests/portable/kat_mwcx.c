/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of qrt_mwcx (lib/rng/mwcx.c, lib/rng/mwc_lanes.c): the known
 * answers of tests/vectors/mwcx_kat.h (Python big integers) on every path
 * and kernel this build has, and bit identity against the portable step.
 * The cmocka twin is tests/test_mwcx.c. Registered in runner.c as X(mwcx).
 */
#include <stdio.h>
#include <string.h>

#include "qrt/mwcx.h"
#include "vectors/mwcx_kat.h"
#include "prt.h"

typedef uint32_t (*stepx_fn)(qrt_mwcx *);

static uint32_t stepx_portable(qrt_mwcx *g) { return qrt_mwcx_next_portable(g); }
static uint32_t stepx_inline(qrt_mwcx *g) { return qrt_mwcx_next(g); }
#ifdef QRT_MWCX_HAVE_ASM
static uint32_t stepx_asm(qrt_mwcx *g) { return qrt_mwcx_next_asm(g); }
#endif

static const struct {
	const char *name;
	stepx_fn f;
} xpaths[] = {
	{ "portable", stepx_portable },
#ifdef QRT_MWCX_HAVE_ASM
	{ "asm", stepx_asm },
#endif
	{ "next", stepx_inline },
	{ "u32", qrt_mwcx_u32 },
};

static const int xkernels[] = { QRT_MWC_KERNEL_AUTO, QRT_MWC_KERNEL_PORTABLE,
				QRT_MWC_KERNEL_SSE2, QRT_MWC_KERNEL_AVX2,
				QRT_MWC_KERNEL_AVX512 };

static void xgroup(const char *a, const char *b)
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

static void xcheck_seed(void)
{
	qrt_mwcx g, before;
	size_t i;
	prt_group("seed");
	qrt_mwcx_seed64(&g, 3);
	before = g;
	PRT_EQ(qrt_mwcx_seed(&g, 5, QRT_MWCX_A), QRT_ERANGE);
	PRT_EQ(qrt_mwcx_seed(&g, 0, 0), QRT_EDEGENERATE);
	PRT_EQ(qrt_mwcx_seed(&g, UINT32_MAX, QRT_MWCX_A - 1), QRT_EDEGENERATE);
	PRT_CHECK(g.x == before.x && g.c == before.c);
	PRT_EQ(qrt_mwcx_seed(&g, UINT32_MAX - 1, QRT_MWCX_A - 1), 0);
	for (i = 0; i < PRT_N_OF(katx_seed64); i++) {
		prt_where("seed64 vector", i);
		qrt_mwcx_seed64(&g, katx_seed64[i].s);
		PRT_EQ(g.x, katx_seed64[i].x);
		PRT_EQ(g.c, katx_seed64[i].c);
	}
	prt_where(NULL, 0);
}

static void xcheck_xc(size_t p)
{
	size_t s;
	xgroup("kat_xc", xpaths[p].name);
	for (s = 0; s < PRT_N_OF(katx_xc); s++) {
		qrt_mwcx g;
		long i;
		prt_where("vector", s);
		PRT_EQ(qrt_mwcx_seed(&g, katx_xc[s].x, katx_xc[s].c), 0);
		for (i = 0; i < 8; i++)
			PRT_EQ(xpaths[p].f(&g), katx_xc[s].first[i]);
		for (i = 8; i < 999; i++)
			xpaths[p].f(&g);
		PRT_EQ(xpaths[p].f(&g), katx_xc[s].at1000);
		for (i = 1000; i < 999999L; i++)
			xpaths[p].f(&g);
		PRT_EQ(xpaths[p].f(&g), katx_xc[s].at1000000);
	}
	prt_where(NULL, 0);
}

static void xcheck_derived(void)
{
	qrt_mwcx g, before;
	size_t i;
	uint32_t v;
	uint64_t zprev;
	prt_group("derived");
	PRT_EQ(qrt_mwcx_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		PRT_EQ_DOUBLE(qrt_mwcx_double(&g), katx_double[i]);
	PRT_EQ(qrt_mwcx_seed(&g, 1, 2), 0);
	for (i = 0; i < 4; i++)
		PRT_EQ_DOUBLE((double)qrt_mwcx_float(&g), (double)katx_float[i]);
	/* the state before z' = 5*2^32 + ~5 gives output 0xFFFFFFFF */
	zprev = qrt_mwcx_mulmod(UINT64_C(1) << 32, (UINT64_C(5) << 32) | (UINT32_MAX ^ 5u));
	g.x = (uint32_t)zprev;
	g.c = (uint32_t)(zprev >> 32);
	PRT_EQ(qrt_mwcx_float(&g), 1.0f - 1.0f / 16777216.0f);
	for (i = 0; i < PRT_N_OF(katx_bounded); i++) {
		int j;
		prt_where("n", katx_bounded[i].n);
		qrt_mwcx_seed64(&g, 7);
		for (j = 0; j < 6; j++) {
			PRT_EQ(qrt_mwcx_bounded(&g, katx_bounded[i].n, &v), 0);
			PRT_EQ(v, katx_bounded[i].v[j]);
		}
	}
	prt_where(NULL, 0);
	before = g;
	v = 12345;
	PRT_EQ(qrt_mwcx_bounded(&g, 0, &v), QRT_EINVAL);
	PRT_EQ(v, 12345);
	PRT_CHECK(g.x == before.x && g.c == before.c);
}

static void xcheck_jump(void)
{
	qrt_mwcx g, start, stepped;
	size_t i;
	uint64_t k;
	long bad = 0;
	prt_group("jump");
	for (i = 0; i < PRT_N_OF(katx_jump); i++) {
		prt_where("k", katx_jump[i].k);
		PRT_EQ(qrt_mwcx_seed(&g, 123456789, 362436069), 0);
		qrt_mwcx_jump(&g, katx_jump[i].k);
		PRT_EQ(g.x, katx_jump[i].x);
		PRT_EQ(g.c, katx_jump[i].c);
	}
	for (i = 0; i < PRT_N_OF(katx_mulmod); i++) {
		prt_where("mulmod vector", i);
		PRT_EQ(qrt_mwcx_mulmod(katx_mulmod[i].u, katx_mulmod[i].v), katx_mulmod[i].r);
	}
	prt_where(NULL, 0);
	PRT_CHECK(KATX_PERIOD == QRT_MWCX_PERIOD);
	PRT_EQ(qrt_mwcx_mulmod(QRT_MWCX_A, UINT64_C(1) << 32), 1);
	qrt_mwcx_seed64(&start, 2024);
	stepped = start;
	for (k = 0; k <= 1000; k++) {
		g = start;
		qrt_mwcx_jump(&g, k);
		if (g.x != stepped.x || g.c != stepped.c)
			bad++;
		qrt_mwcx_next_portable(&stepped);
	}
	PRT_EQ(bad, 0);
	PRT_EQ(qrt_mwcx_stream(&g, &start, QRT_MWCX_STREAMS), QRT_ERANGE);
}

static void xcheck_lanes(int kernel)
{
	static uint32_t buf[1000 * QRT_MWC_LANES];
	qrt_mwcx seed, ref[QRT_MWC_LANES];
	qrt_mwcx_lanes L;
	long bad = 0;
	unsigned l, r;
	int rc;
	xgroup("lanes", qrt_mwc_kernel_name(kernel));
	qrt_mwcx_seed64(&seed, 42);
	rc = qrt_mwcx_lanes_init(&L, &seed, kernel);
	if (!qrt_mwc_kernel_supported(kernel)) {
		PRT_EQ(rc, QRT_ENOTSUP);
		printf("     (kernel %s not supported here)\n", qrt_mwc_kernel_name(kernel));
		return;
	}
	PRT_EQ(rc, 0);
	for (l = 0; l < QRT_MWC_LANES; l++)
		qrt_mwcx_lanes_get(&L, l, &ref[l]);
	qrt_mwcx_lanes_fill(&L, buf, 1000 * QRT_MWC_LANES);
	PRT_CHECK(!memcmp(buf, katx_lanes_row0, sizeof katx_lanes_row0));
	PRT_CHECK(!memcmp(buf + QRT_MWC_LANES, katx_lanes_row1, sizeof katx_lanes_row1));
	PRT_CHECK(!memcmp(buf + 999 * QRT_MWC_LANES, katx_lanes_row999,
			  sizeof katx_lanes_row999));
	for (r = 0; r < 1000; r++)
		for (l = 0; l < QRT_MWC_LANES; l++)
			if (buf[r * QRT_MWC_LANES + l] != qrt_mwcx_next_portable(&ref[l]))
				bad++;
	PRT_EQ(bad, 0);
	/* a partial row of 5 still advances every lane */
	qrt_mwcx_lanes_fill(&L, buf, 5);
	for (l = 0; l < QRT_MWC_LANES; l++) {
		qrt_mwcx got;
		uint32_t v = qrt_mwcx_next_portable(&ref[l]);
		if (l < 5 && buf[l] != v)
			bad++;
		qrt_mwcx_lanes_get(&L, l, &got);
		if (got.x != ref[l].x || got.c != ref[l].c)
			bad++;
	}
	PRT_EQ(bad, 0);
}

static void xcheck_identity(void)
{
	size_t p;
	uint64_t s;
	prt_group("identity");
	for (p = 1; p < PRT_N_OF(xpaths); p++) {
		for (s = 0; s < 4; s++) {
			qrt_mwcx ref, g;
			long i, bad = 0;
			qrt_mwcx_seed64(&ref, s * UINT64_C(0x9e3779b97f4a7c15) + p);
			g = ref;
			for (i = 0; i < PRT_IDENTITY_N; i++)
				if (qrt_mwcx_next_portable(&ref) != xpaths[p].f(&g))
					bad++;
			prt_where(xpaths[p].name, s);
			PRT_EQ(bad, 0);
		}
	}
	prt_where(NULL, 0);
}

void prt_kat_mwcx(void)
{
	size_t p, k;
	xcheck_seed();
	for (p = 0; p < PRT_N_OF(xpaths); p++)
		xcheck_xc(p);
	xcheck_derived();
	xcheck_jump();
	for (k = 0; k < PRT_N_OF(xkernels); k++)
		xcheck_lanes(xkernels[k]);
	xcheck_identity();
}
