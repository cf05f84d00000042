/* SPDX-License-Identifier: MIT */
/*
 * The SP 800-90B assessment (qrt_sp90b_assess, lib/stats/assess.c) against
 * its definition: every number is recomputed here from single estimator runs
 * on data mapped and expanded by hand, for each case of NIST's tool (one
 * value, two values, more; narrow widths). Also the fast paths under it:
 * binary MultiMMC/LZ78Y (direct tables) against the hashed tables, and the
 * shared t-tuple/LRS analysis against the separate runs.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "qrt/mwc.h"
#include "qrt/stats.h"

static void fill_random(uint8_t *p, size_t n, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < n; i++)
		p[i] = (uint8_t)(qrt_mwc_u32(&g) >> 24);
}

/* One estimator with the worst-case scratch; rc and *h as it returned. */
static int est(int e, const uint8_t *s, size_t n, unsigned bits, double *h)
{
	size_t need = qrt_sp90b_scratch_size(e, n, bits);
	void *scr = need ? malloc(need) : NULL;
	int rc;
	if (need)
		assert_non_null(scr);
	rc = qrt_sp90b_estimate(e, s, n, bits, scr, need, h);
	free(scr);
	return rc;
}

static void assess(const uint8_t *s, size_t n, unsigned bits, qrt_sp90b_assessment *a)
{
	size_t min, worst = qrt_sp90b_assess_scratch_size(n, bits, NULL, &min);
	void *scr;
	assert_true(min > 0 && min <= worst);
	scr = malloc(worst);
	assert_non_null(scr);
	assert_int_equal(qrt_sp90b_assess(s, n, bits, NULL, scr, worst, a), QRT_OK);
	free(scr);
}

/* The expected assessment of samples with k > 2 values, from single runs:
 * the non-binary estimators on the mapped samples (a predictor's bound 1/k
 * applied here by hand), all ten on the unmapped bits. */
static void check_general(const uint8_t *s, size_t n, unsigned bits, int mcw_is_log2k)
{
	qrt_sp90b_assessment a;
	uint8_t *t = malloc(n), *b = malloc(n * bits), map[256];
	unsigned char present[256] = { 0 };
	double horig = bits, hbit = 1.0, h, want;
	unsigned k = 0, v;
	size_t i;
	int e, rc;
	assert_true(t && b);
	for (i = 0; i < n; i++)
		present[s[i]] = 1;
	for (v = 0; v < 256; v++)
		if (present[v])
			map[v] = (uint8_t)k++;
	for (i = 0; i < n; i++)
		t[i] = map[s[i]];
	assert_true(k > 2);
	assert_int_equal(qrt_sp90b_expand_bits(s, n, bits, b), QRT_OK);
	assess(s, n, bits, &a);
	assert_int_equal(a.alphabet, k);
	assert_int_equal(a.bitstring, 1);
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		if (qrt_sp90b_binary_only(e)) {
			assert_int_equal(a.rc[0][e], 1); /* not run on wide samples */
		} else {
			rc = est(e, t, n, bits, &h);
			assert_int_equal(a.rc[0][e], rc);
			if (rc == QRT_OK) {
				/* the predictors' bound is 1/k, not 1/2^bits */
				if (e >= QRT_SP90B_MULTI_MCW && h > log2((double)k))
					h = log2((double)k);
				if (e == QRT_SP90B_MULTI_MCW && mcw_is_log2k)
					assert_true(fabs(h - log2((double)k)) < 1e-12);
				assert_true(fabs(a.h[0][e] - h) < 1e-12);
				if (h < horig)
					horig = h;
			}
		}
		rc = est(e, b, n * bits, 1, &h);
		assert_int_equal(a.rc[1][e], rc);
		if (rc == QRT_OK) {
			assert_true(fabs(a.h[1][e] - h) < 1e-12);
			if (h < hbit)
				hbit = h;
		}
	}
	want = horig < bits * hbit ? horig : bits * hbit;
	assert_true(fabs(a.h_original - horig) < 1e-12);
	assert_true(fabs(a.h_bitstring - hbit) < 1e-12);
	assert_true(fabs(a.h_assessed - want) < 1e-12);
	assert_true(a.lowest >= 0);
	assert_true(fabs(a.h[a.lowest_bitstring][a.lowest] *
			 (a.lowest_bitstring ? bits : 1) - want) < 1e-12);
	free(t);
	free(b);
}

static void general_bytes_and_narrow(void **state)
{
	enum { N = 12000 };
	uint8_t *s = malloc(N);
	size_t i;
	(void)state;
	assert_non_null(s);
	/* random bytes */
	fill_random(s, N, 1);
	check_general(s, N, 8, 0);
	/* 4-bit symbols: the bitstring has 4 bits per sample, not 8 */
	for (i = 0; i < N; i++)
		s[i] &= 0x0F;
	check_general(s, N, 4, 0);
	/* a sparse alphabet {3, 70, 200} of bytes, biased: mapped to 0..2,
	 * whose predictor bound is 1/3 */
	fill_random(s, N, 2);
	for (i = 0; i < N; i++)
		s[i] = s[i] < 128 ? 3 : s[i] < 224 ? 70 : 200;
	check_general(s, N, 8, 0);
	/* the same alphabet in a cycle: MultiMCW always predicts the last
	 * value and misses, so its bound 1/k = 1/3 decides (log2 3, not 8) */
	for (i = 0; i < N; i++)
		s[i] = i % 3 == 0 ? 3 : i % 3 == 1 ? 70 : 200;
	check_general(s, N, 8, 1);
	/* 3-bit samples with structure (a noisy period 5) */
	fill_random(s, N, 3);
	for (i = 0; i < N; i++)
		s[i] = s[i] < 200 ? (uint8_t)(i % 5) : (uint8_t)(s[i] & 7);
	check_general(s, N, 3, 0);
	free(s);
}

/* Two values (0x00 and 0xFF, any width): mapped to 0/1, every estimator on
 * the mapped samples, no bitstring, as NIST's tool does it. */
static void two_values_are_binary(void **state)
{
	enum { N = 20000 };
	uint8_t *s = malloc(N), *t = malloc(N);
	qrt_sp90b_assessment a;
	double h, hmin = 8;
	size_t i;
	int e, rc;
	(void)state;
	assert_true(s && t);
	fill_random(s, N, 4);
	for (i = 0; i < N; i++) {
		t[i] = s[i] < 90;
		s[i] = t[i] ? 0xFF : 0x00;
	}
	assess(s, N, 8, &a);
	assert_int_equal(a.alphabet, 2);
	assert_int_equal(a.bitstring, 0);
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		rc = est(e, t, N, 1, &h);
		assert_int_equal(a.rc[0][e], rc);
		assert_int_equal(a.rc[1][e], 1);
		if (rc == QRT_OK) {
			assert_true(fabs(a.h[0][e] - h) < 1e-12);
			if (h < hmin)
				hmin = h;
		}
	}
	assert_true(fabs(a.h_assessed - hmin) < 1e-12);
	assert_true(a.h_assessed <= 1.0);
	free(s);
	free(t);
}

static void one_value_and_errors(void **state)
{
	uint8_t s[3000];
	qrt_sp90b_assessment a;
	uint64_t scr[1024];
	size_t min;
	(void)state;
	memset(s, 0x42, sizeof s);
	assess(s, sizeof s, 8, &a);
	assert_int_equal(a.alphabet, 1);
	assert_true(a.h_assessed == 0.0);
	assert_int_equal(a.lowest, -1);
	assert_int_equal(a.rc[0][QRT_SP90B_MCV], 1);
	/* a sample wider than declared, bad widths, too few samples */
	s[10] = 0x10;
	assert_int_equal(qrt_sp90b_assess(s, sizeof s, 4, NULL, scr, sizeof scr, &a), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_assess(s, sizeof s, 0, NULL, scr, sizeof scr, &a), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_assess(s, sizeof s, 9, NULL, scr, sizeof scr, &a), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_assess(s, sizeof s, 8, NULL, scr, sizeof scr, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_assess(s, 1, 8, NULL, scr, sizeof scr, &a), QRT_ERANGE);
	assert_int_equal(qrt_sp90b_assess_scratch_size(1, 8, NULL, &min), 0);
	assert_int_equal(min, 0);
	/* scratch below the minimum */
	qrt_sp90b_assess_scratch_size(sizeof s, 8, NULL, &min);
	assert_true(min > sizeof scr);
	assert_int_equal(qrt_sp90b_assess(s, sizeof s, 8, NULL, scr, sizeof scr, &a), QRT_ENOSPC);
}

/* A subset of estimators: the others are "not run" and take no part. */
static struct { int e, bits; unsigned calls; } seen[64];
static unsigned nseen;
static void note(void *user, int e, int on_bits)
{
	(void)user;
	if (nseen < 64) {
		seen[nseen].e = e;
		seen[nseen].bits = on_bits;
	}
	nseen++;
}

static void subset_and_progress(void **state)
{
	enum { N = 10000 };
	uint8_t *s = malloc(N);
	qrt_sp90b_assess_opts o;
	qrt_sp90b_assessment a;
	size_t worst, min;
	void *scr;
	double h;
	(void)state;
	assert_non_null(s);
	fill_random(s, N, 5);
	memset(&o, 0, sizeof o);
	o.original = 1u << QRT_SP90B_MCV;
	o.bitstring = 1u << QRT_SP90B_MARKOV;
	o.progress = note;
	worst = qrt_sp90b_assess_scratch_size(N, 8, &o, &min);
	scr = malloc(worst);
	assert_non_null(scr);
	nseen = 0;
	assert_int_equal(qrt_sp90b_assess(s, N, 8, &o, scr, worst, &a), QRT_OK);
	assert_int_equal(nseen, 2);
	assert_int_equal(seen[0].e, QRT_SP90B_MCV);
	assert_int_equal(seen[0].bits, 0);
	assert_int_equal(seen[1].e, QRT_SP90B_MARKOV);
	assert_int_equal(seen[1].bits, 1);
	assert_int_equal(a.rc[0][QRT_SP90B_TTUPLE], 1);
	assert_int_equal(est(QRT_SP90B_MCV, s, N, 8, &h), QRT_OK);
	assert_true(fabs(a.h_original - h) < 1e-12);
	free(scr);
	free(s);
}

/* Direct-indexed references for binary MultiMMC (with its limit of 100000
 * counts per context length) and LZ78Y (with its 65536-context dictionary),
 * written from 6.3.9 / 6.3.10; ties go to the larger value. */
struct tally {
	double N, C, run, longest;
};
static void tally_hit(struct tally *t, int hit)
{
	t->N++;
	if (hit) {
		t->C++;
		if (++t->run > t->longest)
			t->longest = t->run;
	} else {
		t->run = 0;
	}
}
static double tally_h(const struct tally *t)
{
	double pg = t->C / t->N, pl, p;
	pg = t->C == 0 ? 1 - pow(0.01, 1 / t->N) : pg + 2.576 * sqrt(pg * (1 - pg) / (t->N - 1));
	if (pg > 1)
		pg = 1;
	pl = qrt_sp90b_plocal((uint64_t)t->N, (uint64_t)t->longest + 1);
	p = pg > pl ? pg : pl;
	if (p < 0.5)
		p = 0.5;
	return -log2(p);
}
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
	uint32_t *cnt[17], used[17] = { 0 };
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
		for (d = 1; d <= 16 && d < i; d++) {
			uint32_t *c = &cnt[d][ctxv(s, i - 2, d) * 2 + s[i - 1]];
			if (*c == 0 && used[d] >= 100000)
				continue; /* a new count, but the table is full */
			used[d] += *c == 0;
			++*c;
		}
		for (d = 1; d <= 16; d++) {
			pred[d] = -1;
			if (d <= i) {
				uint32_t c = ctxv(s, i - 1, d);
				uint32_t a = cnt[d][2 * c], b = cnt[d][2 * c + 1];
				if (a + b > 0)
					pred[d] = b >= a ? 1 : 0;
			}
		}
		tally_hit(&t, pred[winner] == s[i]);
		for (d = 1; d <= 16; d++)
			if (pred[d] == s[i] && ++score[d] >= score[winner])
				winner = d;
	}
	for (d = 1; d <= 16; d++)
		free(cnt[d]);
	return tally_h(&t);
}
static double ref_lz(const uint8_t *s, size_t n)
{
	uint32_t *cnt[17];
	struct tally t = { 0, 0, 0, 0 };
	size_t i, dict = 0;
	unsigned j;
	for (j = 1; j <= 16; j++) {
		cnt[j] = calloc((size_t)2 << j, sizeof(uint32_t));
		assert_non_null(cnt[j]);
	}
	for (i = 17; i < n; i++) {
		int pred = -1;
		uint32_t maxc = 0;
		for (j = 16; j >= 1; j--) {
			uint32_t *c = &cnt[j][2 * ctxv(s, i - 2, j)];
			if (c[0] + c[1] == 0) {
				if (dict >= 65536)
					continue;
				dict++;
			}
			c[s[i - 1]]++;
		}
		for (j = 16; j >= 1; j--) {
			const uint32_t *c = &cnt[j][2 * ctxv(s, i - 1, j)];
			uint32_t m = c[1] >= c[0] ? c[1] : c[0];
			if (c[0] + c[1] > 0 && m > maxc) {
				maxc = m;
				pred = c[1] >= c[0] ? 1 : 0;
			}
		}
		tally_hit(&t, pred == s[i]);
	}
	for (j = 1; j <= 16; j++)
		free(cnt[j]);
	return tally_h(&t);
}

/* Binary MultiMMC and LZ78Y take direct tables when the scratch holds them
 * (the size query's amount) and the hashed tables otherwise: both agree,
 * and agree with the references above, also at 250000 random bits where
 * MultiMMC's limit and LZ78Y's dictionary size bind. */
static void binary_tables_agree(void **state)
{
	size_t sizes[2] = { 3000, 250000 };
	int k, e;
	(void)state;
	for (k = 0; k < 2; k++) {
		size_t n = sizes[k], i;
		uint8_t *s = malloc(n);
		assert_non_null(s);
		fill_random(s, n, 6 + (uint64_t)k);
		for (i = 0; i < n; i++)
			s[i] = k ? s[i] & 1 : (uint8_t)(s[i] < 60); /* fair; biased */
		for (e = QRT_SP90B_MULTI_MMC; e <= QRT_SP90B_LZ78Y; e++) {
			size_t direct = qrt_sp90b_scratch_size(e, n, 1);
			void *scr = malloc(direct);
			double h1, h2, r;
			assert_non_null(scr);
			assert_int_equal(qrt_sp90b_estimate(e, s, n, 1, scr, direct, &h1), QRT_OK);
			r = e == QRT_SP90B_MULTI_MMC ? ref_mmc(s, n) : ref_lz(s, n);
			assert_true(fabs(h1 - r) < 1e-12);
			if (k == 0) {
				/* one byte short of the direct tables: hashed */
				assert_int_equal(qrt_sp90b_estimate(e, s, n, 1, scr, direct - 1, &h2),
						 QRT_OK);
				assert_true(fabs(h1 - h2) < 1e-15);
			}
			free(scr);
		}
		free(s);
	}
}

/* t-tuple and LRS from one analysis equal the separate runs, also on a
 * structured sequence (a repeated block). */
static void shared_tuples_agree(void **state)
{
	enum { N = 30000 };
	uint8_t *s = malloc(N);
	qrt_sp90b_assessment a;
	double h;
	int k;
	(void)state;
	assert_non_null(s);
	for (k = 0; k < 2; k++) {
		fill_random(s, N, 10 + (uint64_t)k);
		if (k)
			memcpy(s + 20000, s + 100, 5000);
		assess(s, N, 8, &a);
		assert_int_equal(est(QRT_SP90B_TTUPLE, s, N, 8, &h), a.rc[0][QRT_SP90B_TTUPLE]);
		assert_true(fabs(a.h[0][QRT_SP90B_TTUPLE] - h) < 1e-12);
		assert_int_equal(est(QRT_SP90B_LRS, s, N, 8, &h), a.rc[0][QRT_SP90B_LRS]);
		assert_true(fabs(a.h[0][QRT_SP90B_LRS] - h) < 1e-12);
	}
	free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(general_bytes_and_narrow),
		cmocka_unit_test(two_values_are_binary),
		cmocka_unit_test(one_value_and_errors),
		cmocka_unit_test(subset_and_progress),
		cmocka_unit_test(binary_tables_agree),
		cmocka_unit_test(shared_tuples_agree),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
