/* SPDX-License-Identifier: MIT */
/*
 * Tests of the files in lib/stats/ against brute-force references written here
 * (bit-by-bit FIPS counting, rngtest's bookkeeping simulated bit by bit,
 * ent's per-byte double arithmetic, tuple counting by sorting, predictors
 * with direct-indexed tables), SciPy values, and synthetic sources whose
 * min-entropy is known.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <float.h>

#include "qrt/mwc.h"
#include "qrt/stats.h"
#include "scipy/stats_kat.h"

#define BLK QRT_FIPS_BLOCK_BYTES

static void fill_random(uint8_t *p, size_t n, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < n; i++)
		p[i] = (uint8_t)(qrt_mwc_u32(&g) >> 24);
}

static int getbit(const uint8_t *b, int p)
{
	return (b[p >> 3] >> (7 - (p & 7))) & 1;
}

static void setbits(uint8_t *b, int start, int len, int v)
{
	int p;
	for (p = start; p < start + len; p++) {
		if (v)
			b[p >> 3] |= (uint8_t)(0x80 >> (p & 7));
		else
			b[p >> 3] &= (uint8_t)~(0x80 >> (p & 7));
	}
}

/* ---- FIPS: the standard's counts, bit by bit --------------------------- */
static void ref_counts(const uint8_t *b, qrt_fips_counts *c)
{
	int p = 0, i;
	memset(c, 0, sizeof *c);
	for (i = 0; i < BLK; i++) {
		c->poker[b[i] >> 4]++;
		c->poker[b[i] & 15]++;
	}
	while (p < 20000) {
		int v = getbit(b, p), len = 0;
		while (p < 20000 && getbit(b, p) == v) {
			len++;
			p++;
		}
		if (v)
			c->ones += (uint32_t)len;
		c->runs[v][len < 6 ? len - 1 : 5]++;
		if (len >= 26)
			c->longrun[v] = 1;
		if (p == 20000) {
			c->last_bit = (uint8_t)v;
			c->last_run = (uint8_t)(len < 6 ? len : 6);
		}
	}
	c->first_bit = (uint8_t)getbit(b, 0);
}

/* Interesting blocks: random, constant, alternating, long runs around the
 * 64-bit word boundaries and the final half word, short final runs. */
static int make_block(int k, uint8_t *b)
{
	static const int starts[] = { 0, 1, 38, 39, 40, 63, 64, 100, 19936, 19968,
				      19974, 19975, 19976, 9999 };
	int ns = (int)(sizeof starts / sizeof starts[0]);
	if (k < 40) {
		fill_random(b, BLK, 1000 + (uint64_t)k);
		return 1;
	}
	k -= 40;
	switch (k) {
	case 0: memset(b, 0, BLK); return 1;
	case 1: memset(b, 0xFF, BLK); return 1;
	case 2: memset(b, 0xAA, BLK); return 1;
	case 3: memset(b, 0x55, BLK); return 1;
	case 4: memset(b, 0xF0, BLK); return 1;
	default: break;
	}
	k -= 5;
	if (k < ns * 3 * 2) {
		int start = starts[k / 6], len = 25 + (k / 2) % 3, v = k & 1;
		fill_random(b, BLK, 77 + (uint64_t)k);
		if (start + len > 20000)
			start = 20000 - len;
		setbits(b, start, len, v);
		if (start > 0)
			setbits(b, start - 1, 1, !v);
		if (start + len < 20000)
			setbits(b, start + len, 1, !v);
		return 1;
	}
	k -= ns * 3 * 2;
	if (k < 14) {
		/* final run of length 1..7 of either colour */
		fill_random(b, BLK, 555 + (uint64_t)k);
		setbits(b, 20000 - (k / 2 + 1), k / 2 + 1, k & 1);
		setbits(b, 20000 - (k / 2 + 2), 1, !(k & 1));
		return 1;
	}
	return 0;
}

static void test_fips_counts(void **state)
{
	uint8_t b[BLK];
	int k;
	(void)state;
	for (k = 0; make_block(k, b); k++) {
		qrt_fips_counts got, want;
		qrt_fips_count(b, &got);
		ref_counts(b, &want);
		assert_int_equal(got.ones, want.ones);
		assert_memory_equal(got.poker, want.poker, sizeof got.poker);
		assert_memory_equal(got.runs, want.runs, sizeof got.runs);
		assert_memory_equal(got.longrun, want.longrun, sizeof got.longrun);
		assert_int_equal(got.first_bit, want.first_bit);
		assert_int_equal(got.last_bit, want.last_bit);
		assert_int_equal(got.last_run, want.last_run);
	}
}

/* ---- rngtest's bookkeeping simulated bit by bit ------------------------- */
static const int lo6[6] = { 2315, 1114, 527, 240, 103, 103 };
static const int hi6[6] = { 2685, 1386, 723, 384, 209, 209 };

static unsigned ref_rngtest_block(const uint8_t *b, int *last_bit, uint32_t *last32,
				  int *have)
{
	int poker[16] = { 0 }, runs[12] = { 0 }, ones = 0, rl = -1, cur = 0, lr = 0;
	int i, j, sq = 0;
	unsigned fail = 0;
	for (i = 0; i < BLK; i += 4) {
		uint32_t w = (uint32_t)b[i] | (uint32_t)b[i + 1] << 8 |
			     (uint32_t)b[i + 2] << 16 | (uint32_t)b[i + 3] << 24;
		if (*have && w == *last32)
			fail |= QRT_FIPS_CONTINUOUS;
		*last32 = w;
		*have = 1;
	}
	for (i = 0; i < BLK; i++) {
		poker[b[i] >> 4]++;
		poker[b[i] & 15]++;
		for (j = 7; j >= 0; j--) {
			cur = (b[i] >> j) & 1;
			ones += cur;
			if (cur != *last_bit) {
				int idx = (rl < 5 ? rl : 5) + 6 * cur;
				if (idx < 0)
					poker[15]++; /* rngtest's runs[-1] */
				else
					runs[idx]++;
				if (rl >= 25)
					lr = 1;
				rl = 0;
				*last_bit = cur;
			} else {
				rl++;
			}
		}
	}
	runs[(rl < 5 ? rl : 5) + 6 * cur]++;
	if (rl >= 25)
		lr = 1;
	if (ones <= 9725 || ones >= 10275)
		fail |= QRT_FIPS_MONOBIT;
	for (i = 0; i < 16; i++)
		sq += poker[i] * poker[i];
	if (sq > 1576928 || sq < 1563176)
		fail |= QRT_FIPS_POKER;
	for (i = 0; i < 12; i++)
		if (runs[i] < lo6[i % 6] || runs[i] > hi6[i % 6])
			fail |= QRT_FIPS_RUNS;
	if (lr)
		fail |= QRT_FIPS_LONGRUN;
	return fail;
}

static void test_fips_rngtest_stream(void **state)
{
	enum { NB = 120 };
	uint8_t *data = malloc(4 + (size_t)NB * BLK);
	uint64_t fail[QRT_FIPS_NTESTS] = { 0 }, failures = 0;
	static qrt_fips f, g;
	int k, last_bit = 0, have = 1, i;
	uint32_t last32;
	size_t off;
	qrt_mwc r;
	(void)state;

	assert_non_null(data);
	fill_random(data, 4, 9);
	for (k = 0; k < NB; k++) {
		uint8_t *b = data + 4 + (size_t)k * BLK;
		if (!make_block(k % 111, b))
			fill_random(b, BLK, (uint64_t)k);
		if (k % 7 == 3) /* a block with a phantom run of either kind */
			b[0] ^= 0x80;
		if (k % 13 == 5)
			memcpy(b + 1000, b + 996, 4); /* repeated word */
	}
	memcpy(data + 4 + 5 * BLK, data + 4 + 5 * BLK - 4, 4); /* across blocks */
	last32 = (uint32_t)data[0] | (uint32_t)data[1] << 8 |
		 (uint32_t)data[2] << 16 | (uint32_t)data[3] << 24;
	for (k = 0; k < NB; k++) {
		unsigned m = ref_rngtest_block(data + 4 + (size_t)k * BLK, &last_bit,
					       &last32, &have);
		failures += m != 0;
		for (i = 0; i < QRT_FIPS_NTESTS; i++)
			fail[i] += (m >> i) & 1;
	}
	/* one call, and random chunks, must give the same counters */
	qrt_fips_init(&f, QRT_FIPS_RNGTEST);
	qrt_fips_update(&f, data, 4 + (size_t)NB * BLK);
	qrt_fips_init(&g, QRT_FIPS_RNGTEST);
	qrt_mwc_seed64(&r, 3);
	for (off = 0; off < 4 + (size_t)NB * BLK;) {
		size_t n = 1 + qrt_mwc_u32(&r) % 6000;
		if (n > 4 + (size_t)NB * BLK - off)
			n = 4 + (size_t)NB * BLK - off;
		qrt_fips_update(&g, data + off, n);
		off += n;
	}
	assert_int_equal(f.blocks, NB);
	assert_int_equal(f.failures, failures);
	assert_int_equal(f.successes, NB - failures);
	assert_memory_equal(f.fail, fail, sizeof fail);
	assert_memory_equal(g.fail, f.fail, sizeof fail);
	assert_int_equal(g.blocks, f.blocks);
	assert_true(failures > 10 && failures < NB); /* the test has teeth */
	assert_true(fail[4] >= 2);
	free(data);
}

static void test_fips_standard_mode(void **state)
{
	uint8_t b[2 * BLK];
	static qrt_fips f;
	(void)state;
	fill_random(b, sizeof b, 4);
	memcpy(b + BLK, b + BLK - 4, 4); /* word repeated across the blocks */
	qrt_fips_init(&f, 0);
	/* no seed word: the first block's first word has no predecessor */
	assert_int_equal(qrt_fips_update(&f, b, BLK) & QRT_FIPS_CONTINUOUS, 0);
	assert_int_not_equal(qrt_fips_update(&f, b + BLK, BLK) & QRT_FIPS_CONTINUOUS, 0);
	assert_int_equal(f.blocks, 2);
	assert_int_equal(f.fail[4], 1);
	assert_int_equal(f.bytes, 2 * BLK);
	assert_string_equal(qrt_fips_test_name(3), "Long run");
	assert_null(qrt_fips_test_name(5));
	assert_null(qrt_fips_test_name(-1));
}

static void test_fips_bounds(void **state)
{
	qrt_fips_counts c;
	static const uint32_t base[6] = { 2500, 1250, 625, 312, 156, 156 };
	int k, b;
	(void)state;
	memset(&c, 0, sizeof c);
	c.ones = 10000;
	for (k = 0; k < 16; k++)
		c.poker[k] = 5000 / 16;
	c.poker[0] += 5000 - 16 * (5000 / 16);
	for (b = 0; b < 2; b++)
		memcpy(c.runs[b], base, sizeof base);
	c.last_run = 1;
	/* a flat poker distribution is too good: X < 2.16 */
	assert_true(qrt_fips_judge(&c) & QRT_FIPS_POKER);
	/* monobit edges */
	c.ones = 9725;
	assert_true(qrt_fips_judge(&c) & QRT_FIPS_MONOBIT);
	c.ones = 9726;
	assert_false(qrt_fips_judge(&c) & QRT_FIPS_MONOBIT);
	c.ones = 10274;
	assert_false(qrt_fips_judge(&c) & QRT_FIPS_MONOBIT);
	c.ones = 10275;
	assert_true(qrt_fips_judge(&c) & QRT_FIPS_MONOBIT);
	/* every run interval, both colours, both edges */
	for (b = 0; b < 2; b++)
		for (k = 0; k < 6; k++) {
			c.runs[b][k] = (uint32_t)lo6[k];
			assert_false(qrt_fips_judge(&c) & QRT_FIPS_RUNS);
			c.runs[b][k] = (uint32_t)lo6[k] - 1;
			assert_true(qrt_fips_judge(&c) & QRT_FIPS_RUNS);
			c.runs[b][k] = (uint32_t)hi6[k];
			assert_false(qrt_fips_judge(&c) & QRT_FIPS_RUNS);
			c.runs[b][k] = (uint32_t)hi6[k] + 1;
			assert_true(qrt_fips_judge(&c) & QRT_FIPS_RUNS);
			c.runs[b][k] = base[k];
		}
	c.longrun[1] = 1;
	assert_true(qrt_fips_judge(&c) & QRT_FIPS_LONGRUN);
}

static void test_fips_poker_edges(void **state)
{
	/* poker sums of squares 1563175/1563176 and 1576928/1576929 */
	qrt_fips_counts c;
	uint32_t sq;
	int k, guard;
	(void)state;
	memset(&c, 0, sizeof c);
	c.ones = 10000;
	for (k = 0; k < 6; k++)
		c.runs[0][k] = c.runs[1][k] = (uint32_t)(lo6[k] + 10);
	c.last_run = 1;
	/* walk a distribution until its sum of squares crosses each edge */
	for (k = 0; k < 16; k++)
		c.poker[k] = 312;
	c.poker[0] += 8;
	for (guard = 0; guard < 100000; guard++) {
		sq = 0;
		for (k = 0; k < 16; k++)
			sq += c.poker[k] * c.poker[k];
		if (sq >= 1563176)
			break;
		/* move one count from the smallest to the largest bin */
		{
			int mn = 0, mx = 0;
			for (k = 1; k < 16; k++) {
				if (c.poker[k] < c.poker[mn])
					mn = k;
				if (c.poker[k] >= c.poker[mx])
					mx = k;
			}
			c.poker[mn]--;
			c.poker[mx]++;
		}
	}
	assert_true(sq >= 1563176);
	assert_int_equal(!!(qrt_fips_judge(&c) & QRT_FIPS_POKER), sq > 1576928);
}

/* ---- ent: per-byte double arithmetic as ent does it --------------------- */
struct ref_ent {
	double ent, chisq, mean, pi, scc;
};

static void ref_ent(const uint8_t *p, size_t n, struct ref_ent *r)
{
	double cnt[256] = { 0 }, t1 = 0, t2 = 0, t3 = 0, last = 0, u0 = 0;
	double incirc = pow(pow(256.0, 3.0) - 1, 2.0), inmont = 0, mcount = 0;
	double cexp, prob, a, datasum = 0, scc;
	unsigned m[6];
	size_t i;
	int mp = 0, k;
	r->ent = r->chisq = 0;
	for (i = 0; i < n; i++) {
		double c = p[i];
		cnt[p[i]] += 1;
		m[mp++] = p[i];
		if (mp >= 6) {
			double x = 0, y = 0;
			mp = 0;
			mcount++;
			for (k = 0; k < 3; k++) {
				x = x * 256.0 + m[k];
				y = y * 256.0 + m[3 + k];
			}
			if (x * x + y * y <= incirc)
				inmont++;
		}
		if (i == 0) {
			last = 0;
			u0 = c;
		} else {
			t1 = t1 + last * c;
		}
		t2 += c;
		t3 += c * c;
		last = c;
	}
	t1 = t1 + last * u0;
	t2 = t2 * t2;
	scc = (double)n * t3 - t2;
	scc = scc == 0.0 ? -100000 : ((double)n * t1 - t2) / scc;
	cexp = (double)n / 256.0;
	for (k = 0; k < 256; k++) {
		a = cnt[k] - cexp;
		prob = cnt[k] / (double)n;
		r->chisq += a * a / cexp;
		datasum += k * cnt[k];
		if (prob > 0)
			r->ent += prob * (3.32192809488736234787 * log10(1 / prob));
	}
	r->mean = datasum / (double)n;
	r->pi = 4.0 * (inmont / mcount);
	r->scc = scc;
}

/* Equal as doubles; where the compiler keeps wider intermediates (x87,
 * FLT_EVAL_METHOD 2) the reference above is not rounded like ent's SSE
 * arithmetic, so only closeness is required there (tests/stats/compare.sh
 * still checks ent's printed digits on every build). */
static int same(double a, double b)
{
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
	return a == b || fabs(a - b) <= 1e-12 * fabs(b);
#else
	return a == b;
#endif
}

static void check_ent(const uint8_t *p, size_t n, size_t chunk)
{
	static qrt_ent e;
	qrt_ent_result r;
	struct ref_ent w;
	size_t off;
	qrt_ent_init(&e);
	for (off = 0; off < n; off += chunk)
		qrt_ent_update(&e, p + off, n - off < chunk ? n - off : chunk);
	assert_int_equal(qrt_ent_final(&e, &r), QRT_OK);
	ref_ent(p, n, &w);
	assert_int_equal(r.samples, n);
	assert_true(same(r.entropy, w.ent));
	assert_true(same(r.chisq, w.chisq));
	assert_true(same(r.mean, w.mean));
	if (n >= 6)
		assert_true(same(r.pi, w.pi));
	else
		assert_true(r.pi != r.pi); /* NaN, as ent's 0/0 */
	assert_true(same(r.scc, w.scc));
	assert_int_equal(r.scc_defined, w.scc != -100000);
}

static void test_ent(void **state)
{
	enum { N = 300007 };
	uint8_t *p = malloc(N);
	size_t n;
	qrt_ent e;
	qrt_ent_result r;
	(void)state;
	assert_non_null(p);
	fill_random(p, N, 11);
	check_ent(p, N, N);
	check_ent(p, N, 7);
	check_ent(p, N, 65537);
	for (n = 1; n <= 13; n++)
		check_ent(p, n, 1);
	memset(p, 42, 1000);
	check_ent(p, 1000, 100);
	for (n = 0; n < 100000; n++)
		p[n] = (uint8_t)(n * 7 + (n >> 3));
	check_ent(p, 100000, 4096);
	qrt_ent_init(&e);
	assert_int_equal(qrt_ent_final(&e, &r), QRT_ESTATE);
	free(p);
}

static void test_chisq(void **state)
{
	size_t i;
	double worst = 0, worst_ent = 0;
	(void)state;
	for (i = 0; i < sizeof chisq_kat / sizeof chisq_kat[0]; i++) {
		double x = chisq_kat[i][0], df = chisq_kat[i][1], want = chisq_kat[i][2];
		double mp = chisq_kat[i][3], tol = chisq_kat[i][4];
		double got = qrt_chisq_upper(x, df);
		double err = fabs(got - want) / (want > 1e-300 ? want : 1e-300);
		double err_mp = fabs(got - mp) / (mp > 1e-300 ? mp : 1e-300);
		if (!(err <= 1e-10 && err_mp <= tol))
			fail_msg("chisq_upper(%.17g, %.17g) = %.17g, SciPy %.17g, mpmath %.17g", x,
				 df, got, want, mp);
		if (err_mp > worst)
			worst = err_mp;
		if (df == floor(df) && df <= 70000) {
			/* ent's approximation: good to 1e-6 absolute, and a probability */
			double e = qrt_chisq_upper_ent(x, (int)df);
			if (!(fabs(e - want) < 2e-6 && e >= 0 && e <= 1))
				fail_msg("chisq_upper_ent(%.17g, %d) = %.17g, SciPy %.17g", x,
					 (int)df, e, want);
			if (fabs(e - want) > worst_ent)
				worst_ent = fabs(e - want);
		}
	}
	print_message("chisq: worst relative error (mpmath) %.3g, ent form's worst absolute %.3g\n",
		      worst, worst_ent);
	assert_true(qrt_chisq_upper(0.0, 5.0) == 1.0);
	assert_true(qrt_chisq_upper(-1.0, 5.0) == 1.0);
	assert_true(qrt_chisq_upper(INFINITY, 3.0) == 0.0);
	assert_true(qrt_chisq_upper(1.0, INFINITY) == 1.0);
	assert_true(isnan(qrt_chisq_upper(INFINITY, INFINITY)));
	assert_true(isnan(qrt_chisq_upper(NAN, 3.0)));
	assert_true(isnan(qrt_chisq_upper(1.0, NAN)));
	assert_true(isnan(qrt_chisq_upper(1.0, 0.0)));
	assert_true(isnan(qrt_chisq_upper(1.0, -2.0)));
	assert_true(qrt_chisq_upper_ent(0.0, 255) == 1.0);
	assert_true(qrt_chisq_upper_ent(INFINITY, 3) == 0.0);
	assert_true(qrt_chisq_upper_ent(4.87, 1017) == 1.0);
	for (i = 1; i <= 9; i++)
		assert_true(qrt_chisq_upper_ent(0x1p-1074, (int)i) == 1.0);
}

/* ---- SP 800-90B --------------------------------------------------------- */
static double run_est(int e, const uint8_t *s, size_t n, unsigned bits)
{
	size_t need = qrt_sp90b_scratch_size(e, n, bits);
	void *scr = need ? malloc(need) : NULL;
	double h = -1;
	int rc;
	if (need)
		assert_non_null(scr);
	rc = qrt_sp90b_estimate(e, s, n, bits, scr, need, &h);
	free(scr);
	assert_int_equal(rc, QRT_OK);
	assert_true(h >= 0.0 && h <= bits);
	return h;
}

static void gen_coin(uint8_t *s, size_t n, double p1, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < n; i++)
		s[i] = qrt_mwc_double(&g) < p1;
}

static void test_sp90b_synthetic(void **state)
{
	enum { N = 200000 };
	uint8_t *s = malloc(N);
	qrt_mwc g;
	size_t i;
	int e;
	(void)state;
	assert_non_null(s);

	/* biased coin P(1) = 0.2: min-entropy -log2(0.8) = 0.3219 */
	gen_coin(s, N, 0.2, 1);
	assert_true(fabs(run_est(QRT_SP90B_MCV, s, N, 1) - 0.3219) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_MARKOV, s, N, 1) - 0.3219) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_TTUPLE, s, N, 1) - 0.3219) < 0.02);
	assert_true(fabs(run_est(QRT_SP90B_MULTI_MCW, s, N, 1) - 0.3219) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_LZ78Y, s, N, 1) - 0.3219) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_MULTI_MMC, s, N, 1) - 0.3219) < 0.01);
	/* LRS measures collision entropy -log2(p^2 + q^2) = 0.5564 */
	assert_true(fabs(run_est(QRT_SP90B_LRS, s, N, 1) - 0.5564) < 0.03);
	/* the compression estimator is conservative but not zero */
	{
		double h = run_est(QRT_SP90B_COMPRESSION, s, N, 1);
		assert_true(h > 0.1 && h < 0.3219);
	}

	/* fair coin: every estimator near 1 */
	gen_coin(s, N, 0.5, 2);
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		double h = run_est(e, s, N, 1);
		assert_true(h > 0.75);
	}

	/* Markov chain staying with probability 0.9: rate -log2(0.9) = 0.152 */
	qrt_mwc_seed64(&g, 3);
	s[0] = 0;
	for (i = 1; i < N; i++)
		s[i] = qrt_mwc_double(&g) < 0.9 ? s[i - 1] : !s[i - 1];
	assert_true(fabs(run_est(QRT_SP90B_MARKOV, s, N, 1) - 0.152) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_MULTI_MMC, s, N, 1) - 0.152) < 0.01);
	assert_true(fabs(run_est(QRT_SP90B_LZ78Y, s, N, 1) - 0.152) < 0.01);
	assert_true(run_est(QRT_SP90B_MCV, s, N, 1) > 0.9); /* MCV cannot see it */

	/* constant: zero everywhere */
	memset(s, 0, N);
	for (e = 0; e < QRT_SP90B_NEST; e++)
		assert_true(run_est(e, s, 20000, 1) < 1e-6);
	memset(s, 5, N);
	assert_true(run_est(QRT_SP90B_MCV, s, 20000, 8) < 1e-9);
	assert_true(run_est(QRT_SP90B_LRS, s, 20000, 8) < 1e-9);

	/* period 7 of 8-bit values: the predictors see through it */
	for (i = 0; i < N; i++)
		s[i] = (uint8_t)((i % 7) * 31);
	assert_true(fabs(run_est(QRT_SP90B_MCV, s, N, 8) - log2(7.0)) < 0.05);
	assert_true(run_est(QRT_SP90B_TTUPLE, s, 50000, 8) < 0.01);
	assert_true(run_est(QRT_SP90B_LAG, s, 50000, 8) < 0.01);
	assert_true(run_est(QRT_SP90B_MULTI_MMC, s, 50000, 8) < 0.01);
	assert_true(run_est(QRT_SP90B_LZ78Y, s, 50000, 8) < 0.01);

	/* uniform bytes: close to 8 for the non-binary estimators */
	fill_random(s, N, 5);
	assert_true(run_est(QRT_SP90B_MCV, s, N, 8) > 7.5);
	assert_true(run_est(QRT_SP90B_LAG, s, N, 8) > 7.5);
	assert_true(run_est(QRT_SP90B_MULTI_MCW, s, N, 8) > 7.5);
	free(s);
}

/* Collision: the bisection must solve the standard's equation; for binary
 * samples the expected collision time is also 2 + 2p(1-p) in closed form. */
static void test_sp90b_collision(void **state)
{
	enum { N = 100000 };
	uint8_t *s = malloc(N);
	double sum = 0, sum2 = 0, v = 0, mean, sd, xp, h, p;
	size_t i = 0;
	(void)state;
	assert_non_null(s);
	gen_coin(s, N, 0.3, 8);
	while (i + 1 < N) {
		double t;
		if (s[i] == s[i + 1]) {
			t = 2;
			i += 2;
		} else if (i + 2 < N) {
			t = 3;
			i += 3;
		} else {
			break;
		}
		sum += t;
		sum2 += t * t;
		v++;
	}
	mean = sum / v;
	sd = sqrt((sum2 - v * mean * mean) / (v - 1));
	xp = mean - 2.576 * sd / sqrt(v);
	h = run_est(QRT_SP90B_COLLISION, s, N, 1);
	p = pow(2.0, -h);
	assert_true(fabs(2 + 2 * p * (1 - p) - xp) < 1e-9);
	/* alternating data never collides in two steps: the maximum, 1 */
	for (i = 0; i < N; i++)
		s[i] = (uint8_t)(i & 1);
	assert_true(run_est(QRT_SP90B_COLLISION, s, N, 1) == 1.0);
	free(s);
}

/* Markov: the formula evaluated here from the counts, independently. */
static void test_sp90b_markov(void **state)
{
	enum { N = 50000 };
	uint8_t *s = malloc(N);
	double c[2][2] = { { 0, 0 }, { 0, 0 } }, p0, p1, P[2][2], best = 0, cand[6];
	size_t i;
	int k;
	qrt_mwc g;
	(void)state;
	assert_non_null(s);
	qrt_mwc_seed64(&g, 12);
	s[0] = 1;
	for (i = 1; i < N; i++)
		s[i] = qrt_mwc_double(&g) < (s[i - 1] ? 0.7 : 0.4);
	for (i = 0; i + 1 < N; i++)
		c[s[i]][s[i + 1]]++;
	p1 = 0;
	for (i = 0; i < N; i++)
		p1 += s[i];
	p1 /= N;
	p0 = 1 - p1;
	for (k = 0; k < 2; k++) {
		P[k][0] = c[k][0] / (c[k][0] + c[k][1]);
		P[k][1] = c[k][1] / (c[k][0] + c[k][1]);
	}
	cand[0] = p0 * pow(P[0][0], 127);
	cand[1] = p0 * pow(P[0][1], 64) * pow(P[1][0], 63);
	cand[2] = p0 * P[0][1] * pow(P[1][1], 126);
	cand[3] = p1 * P[1][0] * pow(P[0][0], 126);
	cand[4] = p1 * pow(P[1][0], 64) * pow(P[0][1], 63);
	cand[5] = p1 * pow(P[1][1], 127);
	for (k = 0; k < 6; k++)
		if (cand[k] > best)
			best = cand[k];
	assert_true(fabs(run_est(QRT_SP90B_MARKOV, s, N, 1) - (-log2(best) / 128)) < 1e-12);
	free(s);
}

/* t-tuple and LRS by sorting the tuples, O(n log n) per length. */
static const uint8_t *sort_base;
static size_t sort_len;
static int cmp_tuple(const void *a, const void *b)
{
	return memcmp(sort_base + *(const size_t *)a, sort_base + *(const size_t *)b, sort_len);
}

static void tuple_stats(const uint8_t *s, size_t n, size_t W, size_t *maxc, double *pairs)
{
	size_t *idx = malloc((n - W + 1) * sizeof *idx), i, run = 1;
	assert_non_null(idx);
	for (i = 0; i + W <= n; i++)
		idx[i] = i;
	sort_base = s;
	sort_len = W;
	qsort(idx, n - W + 1, sizeof *idx, cmp_tuple);
	*maxc = 1;
	*pairs = 0;
	for (i = 1; i <= n - W + 1; i++) {
		if (i < n - W + 1 && !memcmp(s + idx[i], s + idx[i - 1], W)) {
			run++;
		} else {
			if (run > *maxc)
				*maxc = run;
			*pairs += (double)run * (run - 1) / 2;
			run = 1;
		}
	}
	free(idx);
}

static void ref_tuple(const uint8_t *s, size_t n, double *ht, double *hl)
{
	size_t W, t = 0, maxc, nu = 0;
	double pairs, pt = 0, pl = 0, u;
	for (W = 1; W < n; W++) {
		tuple_stats(s, n, W, &maxc, &pairs);
		if (maxc >= 35) {
			double p = pow((double)maxc / (double)(n - W + 1), 1.0 / W);
			t = W;
			if (p > pt)
				pt = p;
		}
		if (pairs == 0)
			break;
		nu = W;
	}
	for (W = t + 1; W <= nu; W++) {
		double m = (double)(n - W + 1);
		tuple_stats(s, n, W, &maxc, &pairs);
		pairs = pow(pairs / (m * (m - 1) / 2), 1.0 / W);
		if (pairs > pl)
			pl = pairs;
	}
	u = pt + 2.576 * sqrt(pt * (1 - pt) / (n - 1));
	*ht = -log2(u < 1 ? u : 1);
	u = pl + 2.576 * sqrt(pl * (1 - pl) / (n - 1));
	*hl = -log2(u < 1 ? u : 1);
}

static void test_sp90b_tuples(void **state)
{
	enum { N = 6000 };
	uint8_t *s = malloc(N);
	double ht, hl;
	size_t i;
	int k;
	(void)state;
	assert_non_null(s);
	for (k = 0; k < 4; k++) {
		unsigned bits = k == 0 ? 1 : k == 1 ? 2 : 4;
		qrt_mwc g;
		qrt_mwc_seed64(&g, 40 + (uint64_t)k);
		for (i = 0; i < N; i++)
			s[i] = (uint8_t)(qrt_mwc_u32(&g) >> (32 - bits));
		if (k == 3) {
			/* a repeated stretch makes a long repeated substring */
			memcpy(s + 3000, s + 100, 500);
		}
		ref_tuple(s, N, &ht, &hl);
		assert_true(fabs(run_est(QRT_SP90B_TTUPLE, s, N, bits) - ht) < 1e-12);
		assert_true(fabs(run_est(QRT_SP90B_LRS, s, N, bits) - hl) < 1e-12);
	}
	free(s);
}

/* Predictors with direct-indexed tables for binary data. */
struct tally {
	double N, C, run, longest;
};
static void tally_hit(struct tally *t, int hit)
{
	t->N++;
	if (hit) {
		t->C++;
		t->run++;
		if (t->run > t->longest)
			t->longest = t->run;
	} else {
		t->run = 0;
	}
}
static double tally_h(const struct tally *t, unsigned bits)
{
	double pg = t->C / t->N, pl, p;
	pg = t->C == 0 ? 1 - pow(0.01, 1 / t->N) : pg + 2.576 * sqrt(pg * (1 - pg) / (t->N - 1));
	if (pg > 1)
		pg = 1;
	pl = qrt_sp90b_plocal((uint64_t)t->N, (uint64_t)t->longest + 1);
	p = pg > pl ? pg : pl;
	if (p < 1.0 / (1 << bits))
		p = 1.0 / (1 << bits);
	return -log2(p);
}

static double ref_mcw(const uint8_t *s, size_t n, unsigned bits)
{
	static const size_t w[4] = { 63, 255, 1023, 4095 };
	double score[4] = { 0 };
	struct tally t = { 0, 0, 0, 0 };
	size_t i, j, winner = 0;
	for (i = 63; i < n; i++) {
		int f[4];
		for (j = 0; j < 4; j++) {
			size_t cnt[256] = { 0 }, q, best = 0;
			int bv = -1;
			if (i < w[j]) {
				f[j] = -1;
				continue;
			}
			for (q = i - w[j]; q < i; q++)
				cnt[s[q]]++;
			/* most frequent, ties to the most recent: scan backwards */
			for (q = i; q-- > i - w[j];)
				if (cnt[s[q]] > best) {
					best = cnt[s[q]];
					bv = s[q];
				}
			f[j] = bv;
		}
		tally_hit(&t, f[winner] == s[i]);
		for (j = 0; j < 4; j++)
			if (f[j] == s[i] && ++score[j] >= score[winner])
				winner = j;
	}
	return tally_h(&t, bits);
}

static double ref_lag(const uint8_t *s, size_t n, unsigned bits)
{
	double score[129] = { 0 };
	struct tally t = { 0, 0, 0, 0 };
	size_t i, d, winner = 1;
	for (i = 1; i < n; i++) {
		tally_hit(&t, winner <= i && s[i - winner] == s[i]);
		for (d = 1; d <= 128 && d <= i; d++)
			if (s[i - d] == s[i] && ++score[d] >= score[winner])
				winner = d;
	}
	return tally_h(&t, bits);
}

/* binary contexts as integers: ctx of length d ending at e */
static uint32_t ctxv(const uint8_t *s, size_t e, unsigned d)
{
	uint32_t v = 0;
	unsigned k;
	for (k = 0; k < d; k++)
		v = v * 2 + s[e + 1 - d + k];
	return v;
}

static double ref_mmc(const uint8_t *s, size_t n)
{
	/* cnt[d][ctx][y], d <= 16: 2^17 * 2 entries for d = 16 */
	uint32_t *cnt[17];
	double score[17] = { 0 };
	struct tally t = { 0, 0, 0, 0 };
	size_t i;
	unsigned d, winner = 1;
	for (d = 1; d <= 16; d++) {
		cnt[d] = calloc((size_t)2 << d, sizeof(uint32_t));
		assert_non_null(cnt[d]);
	}
	for (i = 2; i < n; i++) {
		int pred[17];
		for (d = 1; d <= 16 && d < i; d++)
			cnt[d][ctxv(s, i - 2, d) * 2 + s[i - 1]]++;
		for (d = 1; d <= 16; d++) {
			pred[d] = -1;
			if (d <= i) {
				uint32_t c = ctxv(s, i - 1, d);
				uint32_t a = cnt[d][2 * c], b = cnt[d][2 * c + 1];
				if (a + b > 0)
					pred[d] = b >= a ? 1 : 0; /* ties: the larger value */
			}
		}
		tally_hit(&t, pred[winner] == s[i]);
		for (d = 1; d <= 16; d++)
			if (pred[d] == s[i] && ++score[d] >= score[winner])
				winner = d;
	}
	for (d = 1; d <= 16; d++)
		free(cnt[d]);
	return tally_h(&t, 1);
}

static double ref_lz(const uint8_t *s, size_t n)
{
	uint32_t *cnt[17];
	uint8_t *in[17];
	struct tally t = { 0, 0, 0, 0 };
	size_t i, dict = 0;
	unsigned j;
	for (j = 1; j <= 16; j++) {
		cnt[j] = calloc((size_t)2 << j, sizeof(uint32_t));
		in[j] = calloc((size_t)1 << j, 1);
		assert_true(cnt[j] && in[j]);
	}
	for (i = 17; i < n; i++) {
		int pred = -1;
		uint32_t maxc = 0;
		for (j = 16; j >= 1; j--) {
			uint32_t c = ctxv(s, i - 2, j);
			if (!in[j][c] && dict < 65536) {
				in[j][c] = 1;
				dict++;
			}
			if (in[j][c])
				cnt[j][2 * c + s[i - 1]]++;
		}
		for (j = 16; j >= 1; j--) {
			uint32_t c = ctxv(s, i - 1, j), a, b, m;
			if (!in[j][c])
				continue;
			a = cnt[j][2 * c];
			b = cnt[j][2 * c + 1];
			m = b >= a ? b : a;
			if (m > maxc) {
				maxc = m;
				pred = b >= a ? 1 : 0;
			}
		}
		tally_hit(&t, pred == s[i]);
	}
	for (j = 1; j <= 16; j++) {
		free(cnt[j]);
		free(in[j]);
	}
	return tally_h(&t, 1);
}

static void test_sp90b_predictors(void **state)
{
	enum { N = 20000 };
	uint8_t *s = malloc(N);
	size_t i;
	int k;
	(void)state;
	assert_non_null(s);
	for (k = 0; k < 3; k++) {
		qrt_mwc g;
		qrt_mwc_seed64(&g, 60 + (uint64_t)k);
		s[0] = 0;
		for (i = 1; i < N; i++) {
			double u = qrt_mwc_double(&g);
			if (k == 0)
				s[i] = u < 0.5;
			else if (k == 1)
				s[i] = u < 0.8 ? s[i - 1] : !s[i - 1];
			else /* period 13 with noise */
				s[i] = u < 0.9 ? (uint8_t)((0x1B35 >> (i % 13)) & 1) : (uint8_t)(u < 0.95);
		}
		assert_true(fabs(run_est(QRT_SP90B_MULTI_MCW, s, N, 1) - ref_mcw(s, N, 1)) < 1e-12);
		assert_true(fabs(run_est(QRT_SP90B_LAG, s, N, 1) - ref_lag(s, N, 1)) < 1e-12);
		assert_true(fabs(run_est(QRT_SP90B_MULTI_MMC, s, N, 1) - ref_mmc(s, N)) < 1e-12);
		assert_true(fabs(run_est(QRT_SP90B_LZ78Y, s, N, 1) - ref_lz(s, N)) < 1e-12);
	}
	/* 4-bit samples against the window and lag references */
	fill_random(s, N, 61);
	for (i = 0; i < N; i++)
		s[i] = (uint8_t)(s[i] >> 4 & (i % 5 ? 0xF : 0x3));
	assert_true(fabs(run_est(QRT_SP90B_MULTI_MCW, s, N, 4) - ref_mcw(s, N, 4)) < 1e-12);
	assert_true(fabs(run_est(QRT_SP90B_LAG, s, N, 4) - ref_lag(s, N, 4)) < 1e-12);
	free(s);
}

/* The local bound against the exact probability of the longest run, by
 * dynamic programming over the current run length. */
static double exact_norun(double p, int N, int r)
{
	double st[64] = { 0 }, nx[64], tot = 0;
	int i, j;
	st[0] = 1;
	for (i = 0; i < N; i++) {
		memset(nx, 0, sizeof nx);
		for (j = 0; j < r; j++) {
			nx[0] += st[j] * (1 - p);
			if (j + 1 < r)
				nx[j + 1] += st[j] * p;
		}
		memcpy(st, nx, sizeof nx);
	}
	for (j = 0; j < r; j++)
		tot += st[j];
	return tot;
}

static void test_sp90b_plocal(void **state)
{
	static const int cases[][2] = { { 1000, 5 }, { 10000, 12 }, { 5000, 3 }, { 20000, 30 } };
	size_t k;
	(void)state;
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		double p = qrt_sp90b_plocal((uint64_t)cases[k][0], (uint64_t)cases[k][1]);
		double q = exact_norun(p, cases[k][0], cases[k][1]);
		assert_true(p > 0 && p < 1);
		assert_true(fabs(q - 0.99) < 0.002);
	}
}

static void test_sp90b_errors(void **state)
{
	uint8_t s[100] = { 0 }, scr[256];
	double h;
	(void)state;
	assert_int_equal(qrt_sp90b_estimate(-1, s, 100, 1, NULL, 0, &h), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_NEST, s, 100, 1, NULL, 0, &h), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, s, 100, 0, NULL, 0, &h), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, s, 100, 9, NULL, 0, &h), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MARKOV, s, 100, 8, NULL, 0, &h), QRT_EINVAL);
	s[7] = 2;
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, s, 100, 1, NULL, 0, &h), QRT_EINVAL);
	s[7] = 0;
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, s, 1, 1, NULL, 0, &h), QRT_ERANGE);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_COMPRESSION, s, 100, 1, scr, sizeof scr, &h),
			 QRT_ERANGE);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_TTUPLE, s, 100, 1, scr, sizeof scr, &h),
			 QRT_ENOSPC);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_LAG, s, 50, 1, scr, 0, &h), QRT_ENOSPC);
	assert_int_equal(qrt_sp90b_scratch_size(QRT_SP90B_MCV, 100, 9), 0);
	assert_string_equal(qrt_sp90b_name(QRT_SP90B_LZ78Y), "LZ78Y");
	assert_null(qrt_sp90b_name(QRT_SP90B_NEST));
	assert_int_equal(qrt_sp90b_expand_bits(s, 1, 0, scr), QRT_EINVAL);
	s[0] = 5;
	assert_int_equal(qrt_sp90b_expand_bits(s, 1, 3, scr), QRT_OK);
	assert_int_equal(scr[0], 1);
	assert_int_equal(scr[1], 0);
	assert_int_equal(scr[2], 1);
	{
		/* a tiny MultiMMC table that the data outgrow */
		enum { M = 50000 };
		uint8_t *d = malloc(M);
		void *t = malloc(16384);
		assert_true(d && t);
		fill_random(d, M, 99);
		assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MULTI_MMC, d, M, 8, t, 16384, &h),
				 QRT_ENOSPC);
		assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MULTI_MMC, d, M, 8, t, 1000, &h),
				 QRT_ENOSPC);
		free(d);
		free(t);
	}
}

/* ---- IID ---------------------------------------------------------------- */
static void test_iid_statistics(void **state)
{
	static const uint8_t s[] = { 2, 15, 4, 10, 11 };
	double t[QRT_IID_NSTAT];
	(void)state;
	assert_int_equal(qrt_iid_statistics(s, 5, t), QRT_OK);
	/* mean 8.4; partial sums 2, 17, 21, 31, 42 minus i*8.4 */
	assert_true(fabs(t[QRT_IID_EXCURSION] - 6.4) < 1e-12);
	/* directions +, -, +, +: 3 runs, longest 2, 3 increases */
	assert_true(t[QRT_IID_DIR_RUNS] == 3);
	assert_true(t[QRT_IID_DIR_RUN_LEN] == 2);
	assert_true(t[QRT_IID_INC_DEC] == 3);
	/* median 10: -, +, -, +, +: 4 runs, longest 2 */
	assert_true(t[QRT_IID_MEDIAN_RUNS] == 4);
	assert_true(t[QRT_IID_MEDIAN_RUN_LEN] == 2);
	assert_true(t[QRT_IID_PERIODICITY_1] == 0);
	assert_true(t[QRT_IID_COVARIANCE_1] == 2 * 15 + 15 * 4 + 4 * 10 + 10 * 11);
	assert_true(t[QRT_IID_COVARIANCE_2] == 2 * 4 + 15 * 10 + 4 * 11);
	assert_true(t[QRT_IID_AVG_COLLISION] == 0); /* no repeat at all */
	assert_int_equal(qrt_iid_statistics(s, 1, t), QRT_ERANGE);
	assert_string_equal(qrt_iid_stat_name(QRT_IID_COVARIANCE_32), "covariance 32");
}

static void test_iid_permutation(void **state)
{
	enum { N = 1000 };
	uint8_t s[N], scr[N];
	qrt_iid_result r;
	size_t i;
	(void)state;
	fill_random(s, N, 70);
	assert_int_equal(qrt_iid_permutation(s, N, 2000, 1, scr, &r), QRT_OK);
	assert_int_equal(r.rejected, 0);
	assert_int_equal(r.permutations, 2000);
	/* a slow ramp is not IID: excursion and runs reject */
	for (i = 0; i < N; i++)
		s[i] = (uint8_t)(i / 4 + (s[i] & 3));
	assert_int_equal(qrt_iid_permutation(s, N, 2000, 1, scr, &r), QRT_OK);
	assert_int_equal(r.rejected, 1);
	assert_true(r.c0[QRT_IID_EXCURSION] + r.c1[QRT_IID_EXCURSION] <= 1);
}

static void test_iid_chisq(void **state)
{
	enum { N = 100000 };
	uint8_t *s = malloc(N);
	uint32_t *tab = malloc(QRT_IID_INDEP_TABLE * sizeof *tab);
	double T, p;
	int df;
	size_t i;
	qrt_mwc g;
	(void)state;
	assert_true(s && tab);
	fill_random(s, N, 80);
	assert_int_equal(qrt_iid_chisq_fit(s, N, 8, &T, &df, &p), QRT_OK);
	assert_int_equal(df, 9 * 255);
	assert_true(p > 0.001);
	assert_int_equal(qrt_iid_chisq_independence(s, N, 8, tab, &T, &df, &p), QRT_OK);
	assert_true(p > 0.001);
	/* drifting distribution: fails goodness of fit */
	qrt_mwc_seed64(&g, 81);
	for (i = 0; i < N; i++)
		s[i] = qrt_mwc_double(&g) < 0.3 + 0.4 * (double)i / N;
	assert_int_equal(qrt_iid_chisq_fit(s, N, 1, &T, &df, &p), QRT_OK);
	assert_int_equal(df, 9);
	assert_true(p < 1e-6);
	/* Markov dependence: fails independence */
	s[0] = 0;
	for (i = 1; i < N; i++)
		s[i] = qrt_mwc_double(&g) < 0.6 ? s[i - 1] : !s[i - 1];
	assert_int_equal(qrt_iid_chisq_independence(s, N, 1, tab, &T, &df, &p), QRT_OK);
	assert_int_equal(df, 1);
	assert_true(p < 1e-6);
	assert_int_equal(qrt_iid_chisq_fit(s, 5, 1, &T, &df, &p), QRT_ERANGE);
	s[0] = 3;
	assert_int_equal(qrt_iid_chisq_fit(s, N, 1, &T, &df, &p), QRT_EINVAL);
	free(s);
	free(tab);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fips_counts),
		cmocka_unit_test(test_fips_rngtest_stream),
		cmocka_unit_test(test_fips_standard_mode),
		cmocka_unit_test(test_fips_bounds),
		cmocka_unit_test(test_fips_poker_edges),
		cmocka_unit_test(test_ent),
		cmocka_unit_test(test_chisq),
		cmocka_unit_test(test_sp90b_synthetic),
		cmocka_unit_test(test_sp90b_collision),
		cmocka_unit_test(test_sp90b_markov),
		cmocka_unit_test(test_sp90b_tuples),
		cmocka_unit_test(test_sp90b_predictors),
		cmocka_unit_test(test_sp90b_plocal),
		cmocka_unit_test(test_sp90b_errors),
		cmocka_unit_test(test_iid_statistics),
		cmocka_unit_test(test_iid_permutation),
		cmocka_unit_test(test_iid_chisq),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
