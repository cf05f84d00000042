/* SPDX-License-Identifier: MIT */
/* Tests for the renderer sampler (lib/sampling/plan.c, sampler.c,
 * sampler_tables.c): the plan, every technique's contracts. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"

/* ---- the plan ------------------------------------------------------------------ */

static void plan_orders_most_important_first(void **state)
{
	qrt_plan p;
	char buf[QRT_PLAN_TEXT_MAX];
	int n, h_rr1, h_bsdf0, h_pixel, h_extra, h_light1, h_time, h_wl, h_lobe0;
	(void)state;
	assert_int_equal(qrt_plan_init(&p), 0);
	/* declared in a scrambled order */
	h_rr1 = qrt_plan_add(&p, "rr1", 1);
	h_bsdf0 = qrt_plan_add(&p, "bsdf0", 2);
	h_wl = qrt_plan_add(&p, "wavelength", 1);
	h_light1 = qrt_plan_add(&p, "light1", 2);
	h_lobe0 = qrt_plan_add(&p, "lobe0", 1);
	h_pixel = qrt_plan_add(&p, "pixel", 2);
	h_extra = qrt_plan_add(&p, "light0", 2);
	h_time = qrt_plan_add(&p, "time", 1);
	assert_int_equal(h_rr1, 0);
	assert_int_equal(h_bsdf0, 1);
	assert_int_equal(h_wl, 2);
	assert_int_equal(h_light1, 3);
	assert_int_equal(h_lobe0, 4);
	assert_int_equal(h_pixel, 5);
	assert_int_equal(h_extra, 6);
	assert_int_equal(h_time, 7);
	assert_int_equal(qrt_plan_count(&p), 8);
	assert_int_equal(qrt_plan_dims(&p), 12);
	n = qrt_plan_format(&p, buf, sizeof buf);
	assert_int_equal(n, (int)strlen(buf));
	assert_string_equal(buf, "pixel:2 time:1 light0:2 bsdf0:2 lobe0:1 light1:2 rr1:1 wavelength:1");
	/* dimensions in plan order */
	assert_int_equal(qrt_plan_dim(&p, h_pixel), 0);
	assert_int_equal(qrt_plan_dim(&p, h_time), 2);
	assert_int_equal(qrt_plan_dim(&p, h_extra), 3);
	assert_int_equal(qrt_plan_dim(&p, h_bsdf0), 5);
	assert_int_equal(qrt_plan_dim(&p, h_lobe0), 7);
	assert_int_equal(qrt_plan_dim(&p, h_light1), 8);
	assert_int_equal(qrt_plan_dim(&p, h_rr1), 10);
	assert_int_equal(qrt_plan_dim(&p, h_wl), 11);
	assert_int_equal(qrt_plan_at(&p, 0), h_pixel);
	assert_int_equal(qrt_plan_at(&p, 7), h_wl);
	assert_int_equal(qrt_plan_at(&p, 8), QRT_EINVAL);
	assert_int_equal(qrt_plan_find(&p, "light1"), h_light1);
	assert_int_equal(qrt_plan_find(&p, "light2"), QRT_EINVAL);
	assert_int_equal(qrt_plan_find(&p, "lens"), QRT_EINVAL);
	assert_string_equal(qrt_plan_name(&p, h_lobe0), "lobe0");
	assert_int_equal(qrt_plan_size(&p, h_lobe0), 1);
	assert_null(qrt_plan_name(&p, 8));
	assert_null(qrt_plan_name(&p, -1));
	assert_int_equal(qrt_plan_size(&p, 8), QRT_EINVAL);
	assert_int_equal(qrt_plan_dim(&p, -1), QRT_EINVAL);
	/* vertex 10 sorts after vertex 2, numerically */
	assert_int_equal(qrt_plan_parse(&p, "bsdf10 bsdf2 lens", NULL), 0);
	assert_int_equal(qrt_plan_format(&p, buf, sizeof buf), 23);
	assert_string_equal(buf, "lens:2 bsdf2:2 bsdf10:2");
}

/* A plan with n effects drawn from every name class. */
static void random_plan_text(uint64_t *seed, char *text, size_t cap)
{
	static const char *const names[] = { "pixel", "time", "lens", "light", "bsdf", "rr",
					     "lobe", "sel", "wavelength", "x_y" };
	size_t n = 0;
	int k;
	char taken[512] = " ";
	text[0] = '\0';
	for (k = 0; k < 12; k++) {
		uint64_t r;
		unsigned w;
		char tok[32];
		*seed = *seed * UINT64_C(6364136223846793005) + 1442695040888963407u;
		r = *seed >> 33;
		w = (unsigned)(r % 10);
		if (w < 3)
			snprintf(tok, sizeof tok, "%s ", names[w]);
		else if (w < 6)
			snprintf(tok, sizeof tok, "%s%u ", names[w], (unsigned)(r >> 8) % 12);
		else if (w < 8)
			snprintf(tok, sizeof tok, "%s%u:%u ", names[w], (unsigned)(r >> 8) % 12,
				 1 + (unsigned)(r >> 20) % 2);
		else
			snprintf(tok, sizeof tok, "%s:%u ", names[w], 1 + (unsigned)(r >> 20) % 2);
		{
			/* no duplicate names */
			char nm[32], *c;
			strcpy(nm, " ");
			strcat(nm, tok);
			if ((c = strchr(nm, ':')) != NULL)
				strcpy(c, " ");
			if (strstr(taken, nm))
				continue;
			strcat(taken, nm + 1);
			strcat(taken, " ");
		}
		if (n + strlen(tok) + 1 > cap)
			continue; /* no duplicates */
		strcpy(text + n, tok);
		n += strlen(tok);
	}
}

static void plan_parse_format_round_trip(void **state)
{
	uint64_t seed = 7;
	int trial;
	(void)state;
	for (trial = 0; trial < 200; trial++) {
		char text[512], out1[QRT_PLAN_TEXT_MAX], out2[QRT_PLAN_TEXT_MAX];
		qrt_plan a, b;
		unsigned r, d = 0;
		size_t at = 99;
		random_plan_text(&seed, text, sizeof text);
		if (qrt_plan_parse(&a, text, &at) != 0)
			fail_msg("'%s' fails at %u", text, (unsigned)at);
		assert_true(qrt_plan_format(&a, out1, sizeof out1) >= 0);
		assert_int_equal(qrt_plan_parse(&b, out1, NULL), 0);
		assert_true(qrt_plan_format(&b, out2, sizeof out2) >= 0);
		assert_string_equal(out1, out2);
		assert_int_equal(qrt_plan_count(&a), qrt_plan_count(&b));
		/* dims are the running sum of sizes in plan order */
		for (r = 0; r < qrt_plan_count(&b); r++) {
			int h = qrt_plan_at(&b, r);
			assert_int_equal(qrt_plan_dim(&b, h), (int)d);
			d += (unsigned)qrt_plan_size(&b, h);
			/* every effect of a is in b with the same size and dim */
			assert_int_equal(qrt_plan_size(&a, qrt_plan_find(&a, qrt_plan_name(&b, h))),
					 qrt_plan_size(&b, h));
			assert_int_equal(qrt_plan_dim(&a, qrt_plan_find(&a, qrt_plan_name(&b, h))),
					 qrt_plan_dim(&b, h));
		}
		assert_int_equal(d, qrt_plan_dims(&a));
	}
}

static void plan_errors(void **state)
{
	static const struct {
		const char *text;
		size_t at;
	} bad[] = {
		{ "pixel:3", 0 },            /* wrong size for a known name */
		{ "time:2", 0 },
		{ "pixel lens:1", 6 },
		{ "light", 0 },              /* light needs a vertex number */
		{ "pixel0", 0 },             /* pixel takes none */
		{ "light01", 0 },            /* leading zero */
		{ "light1000000", 0 },       /* vertex too large */
		{ "foo", 0 },                /* an extra needs its size */
		{ "foo:0", 0 },
		{ "foo:3", 0 },
		{ "foo:", 0 },
		{ "foo:1x", 0 },
		{ "foo:1 foo:1", 6 },        /* duplicate */
		{ "time time", 5 },
		{ "Pixel", 0 },              /* upper case */
		{ "1abc:1", 0 },             /* starts with a digit */
		{ "a-b:1", 0 },
		{ "abcdefghijklmnop:1", 0 }, /* 16 characters */
		{ ":1", 0 },
		{ "pixel,time", 0 },
	};
	qrt_plan p;
	char buf[QRT_PLAN_TEXT_MAX];
	size_t i, at;
	unsigned k;
	(void)state;
	for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		at = 99;
		assert_int_equal(qrt_plan_parse(&p, bad[i].text, &at), QRT_EINVAL);
		assert_int_equal(at, bad[i].at);
		assert_int_equal(qrt_plan_count(&p), 0);
	}
	/* 15 characters is fine; empty text is the empty plan */
	assert_int_equal(qrt_plan_parse(&p, "abcdefghijklmno:1", NULL), 0);
	assert_int_equal(qrt_plan_parse(&p, "  \t ", NULL), 0);
	assert_int_equal(qrt_plan_count(&p), 0);
	assert_int_equal(qrt_plan_format(&p, buf, 1), 0);
	assert_string_equal(buf, "");
	/* overflow */
	qrt_plan_init(&p);
	for (k = 0; k < QRT_PLAN_MAX_EFFECTS; k++) {
		char name[16];
		snprintf(name, sizeof name, "light%u", k);
		assert_int_equal(qrt_plan_add(&p, name, 2), (int)k);
	}
	assert_int_equal(qrt_plan_add(&p, "rr0", 1), QRT_ENOSPC);
	assert_int_equal(qrt_plan_count(&p), QRT_PLAN_MAX_EFFECTS);
	assert_int_equal(qrt_plan_dims(&p), QRT_PLAN_MAX_DIMS);
	assert_true(qrt_plan_format(&p, buf, sizeof buf) > 0);
	assert_true(strlen(buf) < QRT_PLAN_TEXT_MAX);
	/* the longest names fill QRT_PLAN_TEXT_MAX exactly */
	qrt_plan_init(&p);
	for (k = 0; k < QRT_PLAN_MAX_EFFECTS; k++) {
		char name[16];
		snprintf(name, sizeof name, "abcdefghijklm%c%c", 'a' + k / 26, 'a' + k % 26);
		assert_int_equal(qrt_plan_add(&p, name, 1), (int)k);
	}
	assert_int_equal(qrt_plan_format(&p, buf, sizeof buf), QRT_PLAN_TEXT_MAX - 1);
	assert_int_equal(qrt_plan_format(&p, buf, sizeof buf - 1), QRT_ENOSPC);
	assert_string_equal(buf, "");
	/* NULLs */
	assert_int_equal(qrt_plan_init(NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_add(NULL, "time", 1), QRT_EINVAL);
	assert_int_equal(qrt_plan_add(&p, NULL, 1), QRT_EINVAL);
	assert_int_equal(qrt_plan_parse(&p, NULL, NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_parse(NULL, "time", NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_format(NULL, buf, sizeof buf), QRT_EINVAL);
	assert_int_equal(qrt_plan_format(&p, NULL, 4), QRT_EINVAL);
	assert_int_equal(qrt_plan_find(NULL, "x"), QRT_EINVAL);
	assert_int_equal(qrt_plan_find(&p, NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_count(NULL), 0);
}

/* ---- samplers ------------------------------------------------------------------- */

/* A sampler of technique t with its scratch (free with done()). */
struct fixture {
	qrt_sampler s;
	void *scratch;
};

static int make(struct fixture *f, int t, const char *plan, uint64_t spp, uint64_t seed,
		uint32_t frame)
{
	qrt_plan p;
	qrt_sampler_params prm;
	size_t bytes = 0;
	int rc;
	memset(&prm, 0, sizeof prm);
	prm.technique = t;
	prm.spp = spp;
	prm.seed = seed;
	prm.frame = frame;
	f->scratch = NULL;
	if ((rc = qrt_plan_parse(&p, plan, NULL)) != 0)
		return rc;
	if ((rc = qrt_sampler_scratch_size(&p, &prm, &bytes)) != 0)
		return rc;
	if (bytes && !(f->scratch = malloc(bytes)))
		return QRT_ENOSPC;
	return qrt_sampler_init(&f->s, &p, &prm, f->scratch, bytes);
}

static void done(struct fixture *f)
{
	free(f->scratch);
	f->scratch = NULL;
}

/* A usable spp for technique t near want. */
static uint64_t spp_for(int t, uint64_t want)
{
	if (t >= QRT_TECH_QS_HILBERT && t <= QRT_TECH_QS_XOR) {
		uint64_t s = 1;
		while (s * 4 <= want)
			s *= 4;
		return s;
	}
	if (t == QRT_TECH_OPTIMIZED)
		return want >= 256 ? 256 : want >= 64 ? 64 : want >= 16 ? 16 : want >= 8 ? 8 : 4;
	return want;
}

/* Every value u/2^32 in range and the double equal to it; get1d/get2d agree
 * with get_u32; the same sample computed twice is the same. */
static void values_in_range_and_consistent(void **state)
{
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		struct fixture f;
		const qrt_plan *p;
		uint64_t spp = spp_for(t, 16);
		uint32_t i, x;
		assert_int_equal(make(&f, t, "pixel time lens light0 bsdf0 rr0 extra:2", spp, 3, 0), 0);
		p = qrt_sampler_plan(&f.s);
		for (x = 0; x < 5; x++)
			for (i = 0; i < spp; i++) {
				qrt_sample st;
				unsigned r;
				assert_int_equal(qrt_sampler_start(&f.s, &st, x * 977u, 4000000000u - x, i), 0);
				for (r = 0; r < qrt_plan_count(p); r++) {
					int e = qrt_plan_at(p, r);
					uint32_t u[2] = { 0, 0 }, v[2] = { 1, 1 };
					double d2[2];
					int n = qrt_sampler_get_u32(&st, e, u);
					assert_int_equal(n, qrt_plan_size(p, e));
					assert_int_equal(qrt_sampler_get_u32(&st, e, v), n);
					assert_int_equal(u[0], v[0]);
					if (n == 1) {
						double d = qrt_sampler_get1d(&st, e);
						assert_true(d == (double)u[0] * 0x1p-32);
						assert_true(d >= 0.0 && d < 1.0);
						assert_int_equal(qrt_sampler_get2d(&st, e, d2), QRT_EINVAL);
						assert_true(isnan(d2[0]) && isnan(d2[1]));
					} else {
						assert_int_equal(u[1], v[1]);
						assert_int_equal(qrt_sampler_get2d(&st, e, d2), 0);
						assert_true(d2[0] == (double)u[0] * 0x1p-32);
						assert_true(d2[1] == (double)u[1] * 0x1p-32);
						assert_true(d2[1] < 1.0);
						assert_true(isnan(qrt_sampler_get1d(&st, e)));
					}
				}
				assert_int_equal(qrt_sampler_get_u32(&st, 7, (uint32_t[2]){ 0, 0 }), QRT_EINVAL);
				assert_int_equal(qrt_sampler_get_u32(&st, -1, (uint32_t[2]){ 0, 0 }), QRT_EINVAL);
			}
		done(&f);
	}
}

static void technique_names(void **state)
{
	static const char *const want[QRT_TECH_COUNT] = {
		"independent", "stratified", "halton", "sobol", "pmj02", "cmj",
		"qs-hilbert", "qs-morton", "qs-gray", "qs-xor", "optimized",
	};
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		assert_string_equal(qrt_technique_name(t), want[t]);
		assert_int_equal(qrt_technique_from_name(want[t]), t);
	}
	assert_null(qrt_technique_name(QRT_TECH_COUNT));
	assert_null(qrt_technique_name(-1));
	assert_int_equal(qrt_technique_from_name("Sobol"), QRT_EINVAL);
	assert_int_equal(qrt_technique_from_name("sobol "), QRT_EINVAL);
	assert_int_equal(qrt_technique_from_name("qs"), QRT_EINVAL);
	assert_int_equal(qrt_technique_from_name(""), QRT_EINVAL);
	assert_int_equal(qrt_technique_from_name(NULL), QRT_EINVAL);
	assert_int_equal(qrt_technique_padded(QRT_TECH_HALTON), 0);
	assert_int_equal(qrt_technique_padded(QRT_TECH_QS_XOR), 0);
	assert_int_equal(qrt_technique_padded(QRT_TECH_SOBOL), 1);
	assert_int_equal(qrt_technique_padded(QRT_TECH_COUNT), QRT_EINVAL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(plan_orders_most_important_first),
		cmocka_unit_test(plan_parse_format_round_trip),
		cmocka_unit_test(plan_errors),
		cmocka_unit_test(technique_names),
		cmocka_unit_test(values_in_range_and_consistent),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
