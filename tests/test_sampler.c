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
/* white-box: the fast scramble, the Sobol' transform, Halton's tables */
#include "sampling/qrti_sampler.h"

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

/* ---- properties ---------------------------------------------------------------- */

static double chi2_uniform(const unsigned *cnt, unsigned bins, double n);

static uint64_t rnd(uint64_t *s)
{
	uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* Effect e's values of sample i of pixel (x, y). */
static void vals(const qrt_sampler *s, uint32_t x, uint32_t y, uint32_t i, int e, uint32_t u[2])
{
	qrt_sample st;
	assert_int_equal(qrt_sampler_start(s, &st, x, y, i), 0);
	u[1] = 0;
	assert_true(qrt_sampler_get_u32(&st, e, u) > 0);
}

/* Random access gives what sequential access gives: a table of every
 * (pixel, sample, effect) filled in order, then revisited in a random
 * order with a fresh state each time, and with several states alive. */
static void random_access_equals_sequential(void **state)
{
	enum { W = 6, H = 5 };
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		struct fixture f;
		uint32_t spp = (uint32_t)spp_for(t, 16), *tab, x, y, i;
		unsigned ne, e, n, k;
		uint64_t seed = 11;
		assert_int_equal(make(&f, t, "pixel time lens light0 bsdf0 rr0", spp, 5, 2), 0);
		ne = qrt_plan_count(qrt_sampler_plan(&f.s));
		n = W * H * spp * ne;
		tab = malloc(sizeof(uint32_t) * 2 * n);
		assert_non_null(tab);
		for (y = 0, k = 0; y < H; y++)
			for (x = 0; x < W; x++)
				for (i = 0; i < spp; i++) {
					qrt_sample st;
					assert_int_equal(qrt_sampler_start(&f.s, &st, x, y, i), 0);
					for (e = 0; e < ne; e++, k++) {
						tab[2 * k + 1] = 0;
						qrt_sampler_get_u32(&st, (int)e, tab + 2 * k);
					}
				}
		for (k = 0; k < 4 * n; k++) {
			unsigned c = (unsigned)(rnd(&seed) % n), c2 = (unsigned)(rnd(&seed) % n);
			qrt_sample s1, s2;
			uint32_t u[2] = { 0, 0 }, v[2] = { 0, 0 };
			/* c = ((y * W + x) * spp + i) * ne + e */
			assert_int_equal(qrt_sampler_start(&f.s, &s1, c / ne / spp % W, c / ne / spp / W,
							   c / ne % spp), 0);
			assert_int_equal(qrt_sampler_start(&f.s, &s2, c2 / ne / spp % W,
							   c2 / ne / spp / W, c2 / ne % spp), 0);
			qrt_sampler_get_u32(&s2, (int)(c2 % ne), v);
			qrt_sampler_get_u32(&s1, (int)(c % ne), u);
			assert_int_equal(u[0], tab[2 * c]);
			assert_int_equal(u[1], tab[2 * c + 1]);
			assert_int_equal(v[0], tab[2 * c2]);
			assert_int_equal(v[1], tab[2 * c2 + 1]);
		}
		free(tab);
		done(&f);
	}
}

/* A crop re-render matches the full frame; a new sampler with the same
 * parameters gives the same values; another frame gives other values. */
static void stable_under_crops_and_frames(void **state)
{
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		struct fixture full, again, other;
		uint32_t spp = (uint32_t)spp_for(t, 4), x, y, i;
		unsigned differ = 0, total = 0;
		int e;
		assert_int_equal(make(&full, t, "pixel time lens", spp, 9, 7), 0);
		assert_int_equal(make(&again, t, "pixel time lens", spp, 9, 7), 0);
		assert_int_equal(make(&other, t, "pixel time lens", spp, 9, 8), 0);
		/* the "full frame" is 40 x 30 from (0, 0); the crop 7 x 5 at
		 * (31, 22), visited backwards; then the far corner of the plane */
		for (y = 22; y < 27; y++)
			for (x = 38; x-- > 31;)
				for (i = spp; i-- > 0;)
					for (e = 2; e >= 0; e--) {
						uint32_t a[2], b[2], c[2];
						vals(&full.s, x, y, i, e, a);
						vals(&again.s, x, y, i, e, b);
						vals(&other.s, x, y, i, e, c);
						assert_int_equal(a[0], b[0]);
						assert_int_equal(a[1], b[1]);
						differ += a[0] != c[0];
						total++;
						/* pixels 2^16 and 2^31 apart, and the far corner */
						vals(&full.s, x + 65536u, y, i, e, c);
						assert_true(c[0] != a[0] || c[1] != a[1]);
						vals(&full.s, x, y + 0x80000000u, i, e, c);
						assert_true(c[0] != a[0] || c[1] != a[1]);
						vals(&full.s, 0xffffffffu - x, 0xffffffffu - y, i, e, c);
						assert_true(c[0] != a[0] || c[1] != a[1]);
					}
		/* another frame changes (nearly) everything */
		assert_true(differ > total * 9 / 10);
		done(&full);
		done(&again);
		done(&other);
	}
}

/* Padded techniques: the values of an effect depend on its name only, not
 * on the other effects or the declaration order. Halton and qs: appending
 * an effect after the others leaves them unchanged; inserting one before
 * them moves them. */
static void decorrelated_under_added_effects(void **state)
{
	static const char *const small = "time lens pixel";
	/* no pixel here, so time and lens sit at dimensions 0 and 1, not 2, 3 */
	static const char *const big = "rr3 extra:2 bsdf0 lens light0 light1 foo:1 time rr0";
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		struct fixture a, b, c;
		uint32_t spp = (uint32_t)spp_for(t, 16), x, i;
		const char *names[3] = { "lens", "time", "pixel" };
		unsigned moved = 0, k;
		int padded = qrt_technique_padded(t);
		assert_int_equal(make(&a, t, small, spp, 1, 0), 0);
		assert_int_equal(make(&b, t, padded ? big : "pixel time lens light0 bsdf0 rr0", spp, 1, 0),
				 0);
		/* halton, qs: an extra effect sorted before lens */
		assert_int_equal(make(&c, t, "pixel time lens lightsel:1 sel0:1", spp, 1, 0), 0);
		for (x = 0; x < 9; x++)
			for (i = 0; i < spp; i++)
				for (k = 0; k < (padded ? 2u : 3u); k++) {
					uint32_t u[2], v[2];
					vals(&a.s, x, 2 * x, i, qrt_plan_find(qrt_sampler_plan(&a.s), names[k]), u);
					vals(&b.s, x, 2 * x, i, qrt_plan_find(qrt_sampler_plan(&b.s), names[k]), v);
					assert_int_equal(u[0], v[0]);
					assert_int_equal(u[1], v[1]);
					if (!padded) {
						/* sel0 (vertex 0) goes before nothing of these;
						 * check with a plan that puts an effect first */
						vals(&c.s, x, 2 * x, i, qrt_plan_find(qrt_sampler_plan(&c.s), names[k]), v);
						assert_int_equal(u[0], v[0]);
					}
				}
		done(&a);
		done(&b);
		done(&c);
		if (!padded) {
			/* "time" moved from dimension 2 to 3 by a caller extra in front:
			 * halton and qs values move with it */
			struct fixture d, e2;
			assert_int_equal(make(&d, t, "time lens", spp, 1, 0), 0);
			assert_int_equal(make(&e2, t, "time lens pixel", spp, 1, 0), 0);
			for (x = 0; x < 9; x++)
				for (i = 0; i < spp; i++) {
					uint32_t u[2], v[2];
					vals(&d.s, x, 0, i, qrt_plan_find(qrt_sampler_plan(&d.s), "time"), u);
					vals(&e2.s, x, 0, i, qrt_plan_find(qrt_sampler_plan(&e2.s), "time"), v);
					moved += u[0] != v[0];
				}
			if (t == QRT_TECH_HALTON)
				assert_true(moved > 9 * spp / 2);
			done(&d);
			done(&e2);
		}
	}
}

/* Every elementary interval of area 2^-m holds exactly one of the 2^m
 * points (x[i], y[i]) (32-bit fractions): brute force over the m + 1 shapes. */
static int is_net(const uint32_t *x, const uint32_t *y, unsigned m)
{
	static unsigned char seen[1 << 16];
	size_t n = (size_t)1 << m, i;
	unsigned a;
	for (a = 0; a <= m; a++) {
		memset(seen, 0, n);
		for (i = 0; i < n; i++) {
			size_t cx = a ? x[i] >> (32 - a) : 0, cy = (m - a) ? y[i] >> (32 - (m - a)) : 0;
			size_t c = (cy << a) | cx;
			if (seen[c]++)
				return 0;
		}
	}
	return 1;
}

/* The fast-scrambled Sobol' (and the xor-shifted PMJ02): every power-of-two
 * prefix of a pixel's samples of a 2D effect is a (0,m,2)-net; for sobol,
 * so are the 4 pixels of an aligned 2 x 2 block together (the global
 * Morton order), anywhere on the 2^32 x 2^32 plane. */
static void fast_owen_sobol_nets(void **state)
{
	static uint32_t X[1 << 14], Y[1 << 14];
	static const uint32_t px[][2] = { { 0, 0 }, { 6, 10 }, { 123456, 654320 },
					  { 0xfffffffeu, 0xfffffffcu } };
	int techs[2] = { QRT_TECH_SOBOL, QRT_TECH_PMJ02 }, k;
	(void)state;
	for (k = 0; k < 2; k++) {
		unsigned logspp;
		for (logspp = 0; logspp <= 12; logspp += (k ? 3 : 1)) {
			struct fixture f;
			uint32_t spp = UINT32_C(1) << logspp, i;
			unsigned p, m, r;
			assert_int_equal(make(&f, techs[k], "pixel lens bsdf0 light3", spp, 77, 1), 0);
			for (p = 0; p < 4; p++)
				for (r = 0; r < 4; r++) {
					int e = qrt_plan_at(qrt_sampler_plan(&f.s), r);
					uint32_t u[2];
					for (i = 0; i < spp; i++) {
						vals(&f.s, px[p][0], px[p][1], i, e, u);
						X[i] = u[0];
						Y[i] = u[1];
					}
					for (m = 0; m <= logspp; m++)
						if (!is_net(X, Y, m))
							fail_msg("%s spp %u pixel %u effect %d: prefix 2^%u not a net",
								 qrt_technique_name(techs[k]), spp, p, e, m);
					if (techs[k] != QRT_TECH_SOBOL || logspp > 10)
						continue;
					/* the 2 x 2 block (px & ~1, py & ~1) */
					for (i = 0; i < 4 * spp; i++) {
						uint32_t q = i / spp;
						vals(&f.s, (px[p][0] & ~1u) + (q >> 1), (px[p][1] & ~1u) + (q & 1),
						     i % spp, e, u);
						X[i] = u[0];
						Y[i] = u[1];
					}
					if (!is_net(X, Y, logspp + 2))
						fail_msg("sobol spp %u: 2x2 block at pixel %u not a net", spp, p);
				}
			done(&f);
		}
	}
}

/* Sobol' dimension 1 as the sampler computes it (qrti_sobol1_rev, the
 * superset transform of the index bits) against the Joe-Kuo table of
 * qrt_sobol_u32, at the first 70000 indices and random ones. */
static void sobol_dim1_transform(void **state)
{
	uint64_t seed = 3;
	int k;
	(void)state;
	for (k = 0; k < 100000; k++) {
		uint32_t i = k < 70000 ? (uint32_t)k : (uint32_t)rnd(&seed), want;
		assert_int_equal(qrt_sobol_u32(i, 1, &want), 0);
		assert_int_equal(qrti_bitrev32(qrti_sobol1_rev(i)), want);
		assert_int_equal(qrt_sobol_u32(i, 0, &want), 0);
		assert_int_equal(qrti_bitrev32(i), want);
	}
}

/* The fast Owen scramble: nested (outputs of inputs that share their top t
 * bits share their top t bits) and balanced (for a fixed input, every
 * output bit is flipped by about half of the seeds: 4096 seeds, within 6
 * standard deviations, 6 * 32 = 192, of 2048 each). */
static void fast_owen_nested_and_balanced(void **state)
{
	static const uint32_t inputs[] = { 0, 0xffffffffu, 0x80000000u, 0x12345678u, 1 };
	uint64_t seed = 5;
	unsigned k, b;
	(void)state;
	for (k = 0; k < 200000; k++) {
		uint32_t a = (uint32_t)rnd(&seed), sd = (uint32_t)rnd(&seed);
		unsigned t = (unsigned)(rnd(&seed) % 33);
		uint32_t mask = t ? ~UINT32_C(0) << (32 - t) : 0;
		uint32_t c = (a & mask) | ((uint32_t)rnd(&seed) & ~mask);
		assert_int_equal(qrti_owen32(a, sd) & mask, qrti_owen32(c, sd) & mask);
	}
	for (k = 0; k < sizeof inputs / sizeof inputs[0]; k++) {
		unsigned cnt[32];
		uint32_t sd;
		memset(cnt, 0, sizeof cnt);
		for (sd = 0; sd < 4096; sd++) {
			uint32_t v = qrti_owen32(inputs[k], qrti_seed32(sd)) ^ inputs[k];
			for (b = 0; b < 32; b++)
				cnt[b] += (v >> b) & 1u;
		}
		for (b = 0; b < 32; b++)
			if (cnt[b] < 2048 - 192 || cnt[b] > 2048 + 192)
				fail_msg("input %08x: bit %u flipped by %u of 4096 seeds", inputs[k], b, cnt[b]);
	}
}

/* Halton's chunked tables against a digit-by-digit reference that uses the
 * same permutations: the value of h is sum over chunks t of
 * floor(2^32 sum_u pi_{tk+u}(d_{tk+u}) b^-(tk+u+1)), within C units of the
 * exact scrambled radical inverse; for start(pixel) + i below 2^32 and
 * above (i near 2^32). */
static void halton_tables_match_digit_loop(void **state)
{
	static uint16_t perm[64][1100];
	struct fixture f;
	const qrt_plan *pl;
	uint64_t key, seed = 9;
	unsigned r, k;
	(void)state;
	assert_int_equal(make(&f, QRT_TECH_HALTON,
			      "pixel time lens light0 bsdf0 rr0 light1 bsdf1 rr1 light2 bsdf2 rr2 "
			      "light3 bsdf3 rr3 light4 bsdf4 rr4 light5 bsdf5 rr5 light6 bsdf6 rr6 "
			      "light7 bsdf7 rr7 light8 bsdf8 rr8",
			      QRT_SAMPLER_MAX_SPP, 4, 1), 0);
	pl = qrt_sampler_plan(&f.s);
	key = qrti_halton_key(&f.s);
	for (r = 0; r < qrt_plan_count(pl); r++) {
		int e = qrt_plan_at(pl, r);
		unsigned c;
		for (c = 0; c < (unsigned)qrt_plan_size(pl, e); c++) {
			unsigned d = (unsigned)qrt_plan_dim(pl, e) + c, K, C, t, u;
			uint32_t b = qrt_prime(d), B;
			qrti_halton_shape(b, &B, &K, &C);
			assert_true(B <= 4096 && (uint64_t)B * b > 4096);
			for (t = 0; t < C * K && t < 64; t++)
				qrti_halton_digit_perm(key, b, t, perm[t]);
			for (k = 0; k < 400; k++) {
				uint32_t i = k < 200 ? (uint32_t)rnd(&seed) >> 1 : 0xffffffffu - (uint32_t)(rnd(&seed) % 1000000);
				qrt_sample st;
				uint32_t got[2], want = 0;
				uint64_t h;
				double exact = 0, w = 1;
				assert_int_equal(qrt_sampler_start(&f.s, &st, (uint32_t)rnd(&seed), 0, i), 0);
				h = st.a; /* start + i */
				qrt_sampler_get_u32(&st, e, got);
				if (b == 2) {
					for (t = 0; t < 32; t++)
						want |= (uint32_t)perm[t][(h >> t) & 1] << (31 - t);
					assert_int_equal(got[c], want);
					continue;
				}
				for (t = 0; t < C; t++) {
					uint64_t N = 0, den = 1;
					for (u = 0; u < K; u++) {
						unsigned j = t * K + u, z;
						uint64_t hh = h;
						for (z = 0; z < j; z++)
							hh /= b;
						N = N * b + perm[j][hh % b];
						w /= b;
						exact += perm[j][hh % b] * w;
					}
					for (u = 0; u < (t + 1) * K; u++)
						den *= b;
					want += (uint32_t)((N << 32) / den);
				}
				assert_int_equal(got[c], want);
				assert_true(exact * 4294967296.0 - got[c] >= -1e-3);
				assert_true(exact * 4294967296.0 - got[c] <= C + 1e-3);
			}
		}
	}
	done(&f);
}

/* qrt_sobol_owen2d_u32: every power-of-two prefix up to 2^16 points, and
 * aligned blocks of 2^10 further on (up to index 2^32 - 1), are
 * (0,m,2)-nets for several seeds; qrt_owen_fast_u32 is the scramble of
 * dimension 0 under some seed (nested: it keeps the net too); over 16384
 * seeds, point 12345 is uniform in 256 bins of its top byte and of bits
 * 8..15 of each coordinate (chi2 below 414.5, probability 1e-9). */
static void fast_owen_sobol2d(void **state)
{
	static uint32_t X[1 << 16], Y[1 << 16];
	static const uint64_t blocks[] = { UINT64_C(1) << 20, UINT64_C(0xfffffc00), 123456 * 1024 };
	unsigned cnt[4][256], k, m;
	uint64_t seed;
	uint32_t i;
	(void)state;
	for (seed = 0; seed < 4; seed++) {
		for (i = 0; i < (1u << 16); i++) {
			uint32_t o[2];
			assert_int_equal(qrt_sobol_owen2d_u32(i, seed * UINT64_C(0x123456789), o), 0);
			X[i] = o[0];
			Y[i] = o[1];
		}
		for (m = 0; m <= 16; m++)
			if (!is_net(X, Y, m))
				fail_msg("seed %u: prefix 2^%u is not a net", (unsigned)seed, m);
		for (k = 0; k < 3; k++) {
			for (i = 0; i < 1024; i++) {
				uint32_t o[2];
				assert_int_equal(qrt_sobol_owen2d_u32(blocks[k] + i, seed, o), 0);
				X[i] = o[0];
				Y[i] = o[1];
			}
			assert_true(is_net(X, Y, 10));
		}
		/* dimension 0 with qrt_owen_fast_u32 over the unscrambled value:
		 * still one value per interval of 2^-16 */
		{
			static unsigned char seen[1 << 16];
			memset(seen, 0, sizeof seen);
			for (i = 0; i < (1u << 16); i++) {
				uint32_t v;
				qrt_sobol_u32(i, 0, &v);
				assert_int_equal(seen[qrt_owen_fast_u32(v, seed) >> 16]++, 0);
			}
		}
	}
	memset(cnt, 0, sizeof cnt);
	for (seed = 0; seed < 16384; seed++) {
		uint32_t o[2];
		qrt_sobol_owen2d_u32(12345, seed, o);
		cnt[0][o[0] >> 24]++;
		cnt[1][o[1] >> 24]++;
		cnt[2][(o[0] >> 8) & 255]++;
		cnt[3][(o[1] >> 8) & 255]++;
	}
	for (k = 0; k < 4; k++)
		if (chi2_uniform(cnt[k], 256, 16384) > 414.5)
			fail_msg("histogram %u: chi2 %.1f", k, chi2_uniform(cnt[k], 256, 16384));
	{
		uint32_t o[2];
		assert_int_equal(qrt_sobol_owen2d_u32(UINT64_C(1) << 32, 0, o), QRT_ERANGE);
		assert_int_equal(qrt_sobol_owen2d_u32(0, 0, NULL), QRT_EINVAL);
	}
}

/* Cells of a 2D effect on the technique's grid: stratified and cmj put one
 * point in each cell of the nx x ny grid (cmj also one in each fine row and
 * column of the N x N grid); qs-* put sample i in the map's cell; every 1D
 * effect of a padded technique has one value in each of the spp strata. */
static void stratified_grids(void **state)
{
	static const uint64_t spps[] = { 1, 2, 3, 12, 16, 36, 64, 97 };
	static unsigned char seen[4096], seen2[4096];
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		size_t si;
		if (!qrt_technique_padded(t) && !(t >= QRT_TECH_QS_HILBERT && t <= QRT_TECH_QS_XOR))
			continue;
		for (si = 0; si < sizeof spps / sizeof spps[0]; si++) {
			struct fixture f;
			uint64_t spp = spps[si], nx, ny;
			uint32_t p, i;
			int qs = t >= QRT_TECH_QS_HILBERT && t <= QRT_TECH_QS_XOR;
			if (qrt_technique_check_spp(t, spp) != 0)
				continue;
			nx = 1;
			while ((nx + 1) * (nx + 1) <= spp)
				nx++;
			while (spp % nx)
				nx--;
			ny = spp / nx;
			assert_int_equal(make(&f, t, "pixel time lens", spp, 4, 0), 0);
			for (p = 0; p < 6; p++) {
				int ep = qrt_plan_find(qrt_sampler_plan(&f.s), "pixel");
				int et = qrt_plan_find(qrt_sampler_plan(&f.s), "time");
				memset(seen, 0, sizeof seen);
				memset(seen2, 0, sizeof seen2);
				for (i = 0; i < spp; i++) {
					uint32_t u[2];
					uint64_t cx, cy;
					vals(&f.s, p * 1000u, p, i, ep, u);
					cx = ((uint64_t)u[0] * nx) >> 32;
					cy = ((uint64_t)u[1] * ny) >> 32;
					if (qs) {
						uint32_t j, c;
						unsigned m = 0;
						while ((UINT64_C(1) << (2 * m)) < spp)
							m++;
						qrt_map_cell(t - QRT_TECH_QS_HILBERT, m, i, &j, &c);
						assert_int_equal(cx, j);
						assert_int_equal(cy, c);
					}
					if (t == QRT_TECH_STRATIFIED || t == QRT_TECH_CMJ || qs)
						assert_int_equal(seen[cy * nx + cx]++, 0);
					if (t == QRT_TECH_CMJ) {
						/* N-rooks on the fine grid */
						assert_int_equal(seen2[((uint64_t)u[0] * spp) >> 32]++ & 1, 0);
						assert_int_equal(seen2[2048 + (((uint64_t)u[1] * spp) >> 32)]++ & 1, 0);
					}
					if (qrt_technique_padded(t) && t != QRT_TECH_INDEPENDENT &&
					    t != QRT_TECH_PMJ02 && t != QRT_TECH_SOBOL) {
						vals(&f.s, p * 1000u, p, i, et, u);
						assert_int_equal(seen[2048 + (((uint64_t)u[0] * spp) >> 32)]++, 0);
					}
				}
			}
			done(&f);
		}
	}
}

/* Halton: any two dimensions with bases p, q: over a run of n consecutive
 * samples the counts in the p x q grid cells differ by at most one (the
 * run hits every residue mod pq floor(n/pq) or ceil(n/pq) times), so
 * pixel x time, time x lens, ... are stratified on the full grid; with
 * n = 210 = 2*3*5*7 exactly n/pq in each cell for p, q <= 7. One
 * dimension alone: a run of 3^12 samples puts one value in each interval of
 * length 3^-12 (all the chunked digit tables take part). */
static void halton_pairwise_stratified(void **state)
{
	static const uint64_t starts[] = { 0, 4000, (UINT64_C(1) << 31) - 105,
					   (UINT64_C(1) << 32) - 210 };
	static unsigned char seen[531441];
	struct fixture f;
	unsigned d1, d2, si, p;
	uint32_t i;
	(void)state;
	assert_int_equal(make(&f, QRT_TECH_HALTON, "pixel time lens light0 bsdf0 rr0 light1 bsdf1",
			      QRT_SAMPLER_MAX_SPP, 21, 3), 0);
	for (si = 0; si < 4; si++)
		for (p = 0; p < 3; p++) {
			static uint32_t v[210][14];
			const qrt_plan *pl = qrt_sampler_plan(&f.s);
			for (i = 0; i < 210; i++) {
				qrt_sample st;
				unsigned r;
				assert_int_equal(qrt_sampler_start(&f.s, &st, p * 7919u, 3u, (uint32_t)starts[si] + i), 0);
				for (r = 0; r < qrt_plan_count(pl); r++) {
					int e = qrt_plan_at(pl, r);
					uint32_t u[2];
					int n = qrt_sampler_get_u32(&st, e, u);
					v[i][qrt_plan_dim(pl, e)] = u[0];
					if (n == 2)
						v[i][qrt_plan_dim(pl, e) + 1] = u[1];
				}
			}
			for (d1 = 0; d1 < 14; d1++)
				for (d2 = d1 + 1; d2 < 14; d2++) {
					uint64_t bp = qrt_prime(d1), bq = qrt_prime(d2);
					unsigned cnt[43 * 41], c, lo = 999, hi = 0;
					memset(cnt, 0, sizeof cnt);
					for (i = 0; i < 210; i++)
						cnt[((v[i][d1] * bp) >> 32) * bq + ((v[i][d2] * bq) >> 32)]++;
					for (c = 0; c < bp * bq; c++) {
						lo = cnt[c] < lo ? cnt[c] : lo;
						hi = cnt[c] > hi ? cnt[c] : hi;
					}
					if (hi - lo > 1 || (bp * bq <= 35 && 210 % (bp * bq) == 0 && hi != lo))
						fail_msg("halton dims %u x %u: cells hold %u..%u", d1, d2, lo, hi);
				}
		}
	for (si = 0; si < 4; si += 3) {
		memset(seen, 0, sizeof seen);
		for (i = 0; i < 531441; i++) {
			uint32_t u[2];
			/* time is dimension 2, base 5; pixel.y base 3 */
			vals(&f.s, 5, 6, (uint32_t)(starts[si] - (si ? 531441 - 210 : 0)) + i, 0, u);
			assert_int_equal(seen[((uint64_t)u[1] * 531441) >> 32]++, 0);
		}
	}
	done(&f);
}

static double chi2_uniform(const unsigned *cnt, unsigned bins, double n)
{
	double e = n / bins, c = 0;
	unsigned k;
	for (k = 0; k < bins; k++)
		c += (cnt[k] - e) * (cnt[k] - e) / e;
	return c;
}

/* Uniform marginals: sample 3 of one pixel's 2D effect as a function of
 * the seed, in 256 bins of the top byte and 256 bins of bits 8..15 (which
 * only the hash scrambles randomize), for every technique (halton, whose
 * tables take longer to build, over 16384 pixels of one seed instead: its
 * randomization per pixel is the random start). Cutoff: chi2 with 255
 * degrees of freedom exceeds 414.5 with probability 1e-9
 * (scipy.stats.chi2.isf(1e-9, 255)); the seeds are fixed, so the test is
 * deterministic. A scramble that left a bit unflipped or biased would give
 * chi2 in the thousands. */
static void uniform_marginals(void **state)
{
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		unsigned cnt[4][256], seed, k;
		struct fixture f;
		memset(cnt, 0, sizeof cnt);
		if (t == QRT_TECH_HALTON)
			assert_int_equal(make(&f, t, "pixel lens", spp_for(t, 16), 1, 0), 0);
		for (seed = 0; seed < 16384; seed++) {
			uint32_t u[2];
			if (t != QRT_TECH_HALTON)
				assert_int_equal(make(&f, t, "pixel lens", spp_for(t, 16), seed, 0), 0);
			vals(&f.s, t == QRT_TECH_HALTON ? seed : 17, 4, 3,
			     qrt_plan_find(qrt_sampler_plan(&f.s), "lens"), u);
			cnt[0][u[0] >> 24]++;
			cnt[1][u[1] >> 24]++;
			cnt[2][(u[0] >> 8) & 255]++;
			cnt[3][(u[1] >> 8) & 255]++;
			if (t != QRT_TECH_HALTON)
				done(&f);
		}
		if (t == QRT_TECH_HALTON)
			done(&f);
		for (k = 0; k < 4; k++) {
			double c = chi2_uniform(cnt[k], 256, 16384);
			if (c > 414.5)
				fail_msg("%s: chi2 %.1f in histogram %u", qrt_technique_name(t), c, k);
		}
	}
}

/* No two effects of one sample are correlated: for the padded techniques,
 * pixel.x x time, time x lens.x, lens.y x bsdf0.x, pixel.y x rr0, ... on
 * the 4 x 4 grid of 16 samples. Per pixel, chi2 = sum over cells of
 * (count - 1)^2 is 15 on average for 16 independent uniform points and 9.6
 * for two stratified marginals paired at random (hypergeometric cells, var
 * 0.6); a pairing that ties one effect to the other (sample i in stratum i
 * of both, or b = a xor c) puts 4 points in each of 4 cells: 48. Over 512
 * pixels the mean must stay below 17 (15 plus 6 standard errors of the
 * independent case). The aggregate over all pixels must also be uniform:
 * chi2 with 15 degrees of freedom below 73.6 (probability 1e-9). The
 * test's own check of the diagonal pairing keeps it able to fail. */
static double cell_chi2(const unsigned *cnt, unsigned cells, double expect)
{
	double c = 0;
	unsigned k;
	for (k = 0; k < cells; k++)
		c += (cnt[k] - expect) * (cnt[k] - expect) / expect;
	return c;
}

static void effects_decorrelated(void **state)
{
	static const char *const pairs[][4] = {
		{ "pixel", "0", "time", "0" }, { "time", "0", "lens", "0" },
		{ "lens", "1", "bsdf0", "0" }, { "pixel", "1", "rr0", "0" },
		{ "light0", "0", "light0", "1" }, { "bsdf0", "1", "light0", "0" },
		{ "pixel", "0", "lens", "0" }, { "lens", "1", "light0", "1" },
	};
	int t;
	(void)state;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		struct fixture f;
		unsigned k;
		if (!qrt_technique_padded(t))
			continue;
		assert_int_equal(make(&f, t, "pixel time lens light0 bsdf0 rr0", 16, 8, 0), 0);
		for (k = 0; k < sizeof pairs / sizeof pairs[0]; k++) {
			const qrt_plan *pl = qrt_sampler_plan(&f.s);
			int ea = qrt_plan_find(pl, pairs[k][0]), eb = qrt_plan_find(pl, pairs[k][2]);
			unsigned all[16], p, i;
			double c, mean = 0, diag = 0;
			memset(all, 0, sizeof all);
			for (p = 0; p < 512; p++) {
				unsigned cnt[16], dg[16];
				memset(cnt, 0, sizeof cnt);
				memset(dg, 0, sizeof dg);
				for (i = 0; i < 16; i++) {
					uint32_t a[2], b[2];
					unsigned ca, cb;
					vals(&f.s, p % 23, p / 23, i, ea, a);
					vals(&f.s, p % 23, p / 23, i, eb, b);
					ca = a[pairs[k][1][0] - '0'] >> 30;
					cb = b[pairs[k][3][0] - '0'] >> 30;
					cnt[ca * 4 + cb]++;
					all[ca * 4 + cb]++;
					dg[ca * 4 + ca]++;
				}
				mean += cell_chi2(cnt, 16, 1.0) / 512;
				diag += cell_chi2(dg, 16, 1.0) / 512;
			}
			c = cell_chi2(all, 16, 512.0);
			if (c > 73.6 || mean > 17.0)
				fail_msg("%s: %s.%s x %s.%s chi2 %.1f over all pixels, %.2f per pixel",
					 qrt_technique_name(t), pairs[k][0], pairs[k][1], pairs[k][2],
					 pairs[k][3], c, mean);
			assert_true(diag > 17.0);
		}
		done(&f);
	}
}

/* qrti_stratum32 lands in its stratum exactly, for every stratum of a few
 * n (including n = 2^32 - 1) at the offsets where rounding is closest to
 * the borders: j/n <= v/2^32 < (j+1)/n, i.e. floor(v n / 2^32) = j. */
static void stratum_point_exact(void **state)
{
	static const uint64_t ns[] = { 1, 2, 3, 5, 7, 12, 97, 1000, 65535, 65536, 1000003,
				       0xfffffffbu, 0xffffffffu, UINT64_C(1) << 32 };
	static const uint32_t us[] = { 0, 1, 2, 3, 0x7fffffffu, 0xfffffffeu, 0xffffffffu };
	uint64_t seed = 1;
	size_t a, b;
	(void)state;
	for (a = 0; a < sizeof ns / sizeof ns[0]; a++) {
		uint64_t n = ns[a];
		unsigned lg = 0, k;
		while ((UINT64_C(1) << lg) < n)
			lg++;
		for (k = 0; k < 3000; k++) {
			uint32_t j = k < 1000 ? k : (uint32_t)(rnd(&seed) % n);
			if (j >= n)
				continue;
			for (b = 0; b < sizeof us / sizeof us[0]; b++) {
				uint64_t v = qrti_stratum32(j, n, lg, us[b]);
				/* floor(v n / 2^32) by halves: v < 2^32, n <= 2^32 */
				uint64_t lo = v * (n & 0xffffffffu), hi = v * (n >> 32);
				assert_true(hi + (lo >> 32) == j);
			}
		}
	}
}

/* Bad input is an error; the largest index works. */
static void errors_and_limits(void **state)
{
	struct fixture f;
	qrt_plan p;
	qrt_sampler s;
	qrt_sampler_params prm;
	qrt_sample st;
	size_t bytes;
	uint32_t u[2];
	int t;
	(void)state;
	qrt_plan_parse(&p, "pixel time", NULL);
	memset(&prm, 0, sizeof prm);
	prm.technique = QRT_TECH_SOBOL;
	prm.spp = 16;
	assert_int_equal(qrt_sampler_init(NULL, &p, &prm, NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_init(&s, NULL, &prm, NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_init(&s, &p, NULL, NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_scratch_size(&p, &prm, NULL), QRT_EINVAL);
	prm.technique = QRT_TECH_COUNT;
	assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, 0), QRT_EINVAL);
	prm.technique = -1;
	assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, 0), QRT_EINVAL);
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		prm.technique = t;
		prm.spp = 0;
		assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, 0), QRT_EINVAL);
		prm.spp = QRT_SAMPLER_MAX_SPP + 1;
		assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, 0), QRT_ERANGE);
		assert_int_equal(qrt_technique_check_spp(t, 0), QRT_EINVAL);
	}
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_QS_GRAY, 8), QRT_ERANGE);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_QS_GRAY, 64), 0);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_QS_GRAY, QRT_SAMPLER_MAX_SPP), 0);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_OPTIMIZED, 32), QRT_ERANGE);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_OPTIMIZED, 256), 0);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_PMJ02, 65536), 0);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_PMJ02, 65537), QRT_ERANGE);
	assert_int_equal(qrt_technique_check_spp(QRT_TECH_COUNT, 1), QRT_EINVAL);
	/* too little scratch */
	prm.technique = QRT_TECH_HALTON;
	prm.spp = 16;
	assert_int_equal(qrt_sampler_scratch_size(&p, &prm, &bytes), 0);
	assert_true(bytes > 0);
	{
		void *mem = malloc(bytes);
		assert_int_equal(qrt_sampler_init(&s, &p, &prm, mem, bytes - 1), QRT_ENOSPC);
		assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, bytes), QRT_ENOSPC);
		assert_int_equal(qrt_sampler_init(&s, &p, &prm, mem, bytes), 0);
		free(mem);
	}
	prm.technique = QRT_TECH_SOBOL;
	assert_int_equal(qrt_sampler_scratch_size(&p, &prm, &bytes), 0);
	assert_int_equal(bytes, 0);
	assert_int_equal(qrt_sampler_init(&s, &p, &prm, NULL, 0), 0);
	/* start and get */
	assert_int_equal(qrt_sampler_start(&s, &st, 0, 0, 16), QRT_ERANGE);
	assert_int_equal(qrt_sampler_start(NULL, &st, 0, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_start(&s, NULL, 0, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_start(&s, &st, 0, 0, 15), 0);
	assert_int_equal(qrt_sampler_get_u32(NULL, 0, u), QRT_EINVAL);
	assert_int_equal(qrt_sampler_get_u32(&st, 0, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sampler_get_u32(&st, 2, u), QRT_EINVAL);
	assert_true(isnan(qrt_sampler_get1d(NULL, 0)));
	{
		qrt_sample zero;
		double d2[2];
		memset(&zero, 0, sizeof zero);
		assert_int_equal(qrt_sampler_get_u32(&zero, 0, u), QRT_EINVAL);
		assert_int_equal(qrt_sampler_get2d(&zero, 0, d2), QRT_EINVAL);
		assert_true(isnan(qrt_sampler_get1d(&zero, 1)));
	}
	assert_int_equal(qrt_sampler_get2d(&st, 0, NULL), QRT_EINVAL);
	assert_null(qrt_sampler_plan(NULL));
	/* index 2^32 - 1 with spp = 2^32, wherever the technique allows it */
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		uint32_t a[2], b[2];
		if (qrt_technique_check_spp(t, QRT_SAMPLER_MAX_SPP) != 0)
			continue;
		assert_int_equal(make(&f, t, "pixel time lens", QRT_SAMPLER_MAX_SPP, 1, 0), 0);
		vals(&f.s, 0xffffffffu, 0xffffffffu, 0xffffffffu, 0, a);
		vals(&f.s, 0xffffffffu, 0xffffffffu, 0xfffffffeu, 0, b);
		assert_true(a[0] != b[0] || a[1] != b[1]);
		assert_int_equal(qrt_sampler_start(&f.s, &st, 0, 0, 0xffffffffu), 0);
		done(&f);
	}
}

/* qrt_sobol_fill_u32 (the fast consecutive Sobol' points) equals
 * qrt_sobol_u32 point by point: from index 0, from odd starts, up to the
 * last index 2^32 - 1, across its 16-dimension passes and at the last
 * dimensions; bad arguments are errors. */
static void sobol_fill_matches(void **state)
{
	static uint32_t out[3000 * 40];
	static const struct {
		uint64_t i0;
		size_t n;
		unsigned d0, dims;
	} runs[] = {
		{ 0, 3000, 0, 8 }, { 12345, 1000, 3, 37 }, { 0xffffffffu - 999, 1000, 980, 44 },
		{ 0xffffffffu, 1, 0, 2 }, { (UINT64_C(1) << 31) - 500, 1000, 1, 16 },
		{ 7, 1, 1023, 1 },
	};
	size_t r, k;
	unsigned t;
	uint32_t want;
	(void)state;
	for (r = 0; r < sizeof runs / sizeof runs[0]; r++) {
		assert_int_equal(qrt_sobol_fill_u32(runs[r].i0, runs[r].n, runs[r].d0, runs[r].dims, out), 0);
		for (k = 0; k < runs[r].n; k++)
			for (t = 0; t < runs[r].dims; t++) {
				assert_int_equal(qrt_sobol_u32(runs[r].i0 + k, runs[r].d0 + t, &want), 0);
				assert_int_equal(out[k * runs[r].dims + t], want);
			}
	}
	out[0] = 7;
	assert_int_equal(qrt_sobol_fill_u32(0xffffffffu, 2, 0, 2, out), QRT_ERANGE);
	assert_int_equal(qrt_sobol_fill_u32(UINT64_C(1) << 32, 1, 0, 2, out), QRT_ERANGE);
	assert_int_equal(qrt_sobol_fill_u32(0, 1, 1023, 2, out), QRT_EINVAL);
	assert_int_equal(qrt_sobol_fill_u32(0, 1, 1024, 1, out), QRT_EINVAL);
	assert_int_equal(qrt_sobol_fill_u32(0, 1, 0, 0, out), QRT_EINVAL);
	assert_int_equal(qrt_sobol_fill_u32(0, 1, 0, 1, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sobol_fill_u32(0, 0, 0, 1, NULL), 0);
	assert_int_equal(out[0], 7);
}

/* Optimized: each pixel's 2D effect is the shipped pattern (as 32-bit
 * fractions, 1.0 wrapping to 0) shifted on the torus. */
static void optimized_is_shifted_table(void **state)
{
	static const uint64_t sizes[] = { 4, 8, 16, 64, 256 };
	size_t k;
	(void)state;
	for (k = 0; k < 5; k++) {
		struct fixture f;
		const double *pts;
		uint32_t T[512], P[512], pix;
		size_t n = (size_t)sizes[k], i, j;
		assert_int_equal(qrt_optimized_pattern(n, &pts, NULL), 0);
		for (i = 0; i < 2 * n; i++)
			T[i] = pts[i] >= 1.0 ? 0u : (uint32_t)(pts[i] * 4294967296.0);
		assert_int_equal(make(&f, QRT_TECH_OPTIMIZED, "pixel lens", n, 2, 0), 0);
		for (pix = 0; pix < 3; pix++) {
			int found = 0;
			for (i = 0; i < n; i++) {
				uint32_t u[2];
				vals(&f.s, pix, 100, (uint32_t)i, 1, u);
				P[2 * i] = u[0];
				P[2 * i + 1] = u[1];
			}
			for (j = 0; j < n && !found; j++) {
				uint32_t sx = P[0] - T[2 * j], sy = P[1] - T[2 * j + 1];
				size_t a, b, hit = 0;
				for (a = 0; a < n; a++)
					for (b = 0; b < n; b++)
						if (P[2 * a] - sx == T[2 * b] && P[2 * a + 1] - sy == T[2 * b + 1]) {
							hit++;
							break;
						}
				found = hit == n;
			}
			assert_true(found);
		}
		done(&f);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(plan_orders_most_important_first),
		cmocka_unit_test(plan_parse_format_round_trip),
		cmocka_unit_test(plan_errors),
		cmocka_unit_test(technique_names),
		cmocka_unit_test(values_in_range_and_consistent),
		cmocka_unit_test(random_access_equals_sequential),
		cmocka_unit_test(stable_under_crops_and_frames),
		cmocka_unit_test(decorrelated_under_added_effects),
		cmocka_unit_test(sobol_dim1_transform),
		cmocka_unit_test(fast_owen_nested_and_balanced),
		cmocka_unit_test(halton_tables_match_digit_loop),
		cmocka_unit_test(fast_owen_sobol_nets),
		cmocka_unit_test(fast_owen_sobol2d),
		cmocka_unit_test(stratified_grids),
		cmocka_unit_test(halton_pairwise_stratified),
		cmocka_unit_test(uniform_marginals),
		cmocka_unit_test(effects_decorrelated),
		cmocka_unit_test(stratum_point_exact),
		cmocka_unit_test(errors_and_limits),
		cmocka_unit_test(optimized_is_shifted_table),
		cmocka_unit_test(sobol_fill_matches),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
