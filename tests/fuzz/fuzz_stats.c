/* SPDX-License-Identifier: MIT */
/*
 * The statistics batteries on arbitrary bytes: FIPS 140-2 (both counting
 * modes), ent, every SP 800-90B estimator at the sample width the first
 * byte picks, the IID statistics and chi-square tests. Checks: no
 * sanitizer report; feeding in two pieces (split chosen by the input) gives
 * the same counters and results as one piece; every probability in [0, 1],
 * entropy in [0, 8] bits per byte, min-entropy in [0, bits]; block counts
 * add up.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/stats.h"

/* field by field (the struct has padding), doubles by their bits (NaN) */
static int same_d(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

static int same_ent(const qrt_ent_result *a, const qrt_ent_result *b)
{
	return a->samples == b->samples && same_d(a->entropy, b->entropy) &&
	       a->compression == b->compression && same_d(a->chisq, b->chisq) &&
	       same_d(a->chisq_p, b->chisq_p) && same_d(a->mean, b->mean) &&
	       same_d(a->pi, b->pi) && same_d(a->pi_error, b->pi_error) &&
	       same_d(a->scc, b->scc) && a->scc_defined == b->scc_defined;
}

static void prob(double p, const char *what)
{
	if (!(p >= 0 && p <= 1)) {
		fprintf(stderr, "%s = %.17g\n", what, p);
		abort();
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static uint8_t s[8192 * 8];
	static uint64_t scratch[1 << 18];
	static uint32_t table[QRT_IID_INDEP_TABLE];
	qrt_fips f1, f2;
	qrt_ent e1, e2;
	qrt_ent_result r1, r2;
	unsigned bits, flags;
	size_t split, n, i;
	int est;
	if (size < 3)
		return 0;
	bits = 1 + data[0] % 8;
	flags = data[1] & 1 ? QRT_FIPS_RNGTEST : 0;
	split = (size_t)data[2] * size / 256;
	/* FIPS: one piece vs two */
	qrt_fips_init(&f1, flags);
	qrt_fips_init(&f2, flags);
	(void)qrt_fips_update(&f1, data, size);
	(void)qrt_fips_update(&f2, data, split);
	(void)qrt_fips_update(&f2, data + split, size - split);
	if (f1.blocks != f2.blocks || f1.failures != f2.failures || f1.successes != f2.successes ||
	    memcmp(f1.fail, f2.fail, sizeof f1.fail) || f1.successes + f1.failures != f1.blocks ||
	    f1.bytes != size)
		abort();
	/* ent: one piece vs two */
	qrt_ent_init(&e1);
	qrt_ent_init(&e2);
	qrt_ent_update(&e1, data, size);
	qrt_ent_update(&e2, data, split);
	qrt_ent_update(&e2, data + split, size - split);
	if (qrt_ent_final(&e1, &r1) || qrt_ent_final(&e2, &r2) || !same_ent(&r1, &r2))
		abort();
	if (!(r1.entropy >= 0 && r1.entropy <= 8) || !(r1.mean >= 0 && r1.mean <= 255))
		abort();
	prob(r1.chisq_p, "ent chisq_p");
	/* SP 800-90B and IID on samples of `bits` bits */
	n = size < sizeof s ? size : sizeof s;
	for (i = 0; i < n; i++)
		s[i] = (uint8_t)(data[i] & ((1u << bits) - 1));
	for (est = 0; est < QRT_SP90B_NEST; est++) {
		unsigned b = qrt_sp90b_binary_only(est) ? 1 : bits;
		size_t need = qrt_sp90b_scratch_size(est, n, b);
		double h = -1;
		int rc;
		/* MultiMMC and LZ78Y take less than their full size (smaller
		 * tables, the same estimate while they do not fill up): 64 KiB
		 * keeps a run fast and reaches their table-full paths */
		int small = est == QRT_SP90B_MULTI_MMC || est == QRT_SP90B_LZ78Y;
		if (small && need > 65536)
			need = 65536;
		if (need > sizeof scratch)
			continue;
		if (b != bits) /* binary estimators on the low bit */
			for (i = 0; i < n; i++)
				s[i] &= 1;
		/* exactly the size asked for: the hash-table estimators use (and
		 * clear) all they are given */
		rc = qrt_sp90b_estimate(est, s, n, b, scratch, need, &h);
		if (rc == 0 && !(h >= 0 && h <= b)) {
			fprintf(stderr, "estimator %d: h = %.17g for %u bits\n", est, h, b);
			abort();
		}
		if (rc != 0 && rc != QRT_ERANGE && !(small && rc == QRT_ENOSPC))
			abort();
		if (b != bits)
			for (i = 0; i < n; i++)
				s[i] = (uint8_t)(data[i] & ((1u << bits) - 1));
	}
	if (n >= 2) {
		double t[QRT_IID_NSTAT], stat = 0, p = 0;
		int df = 0, rc;
		if (qrt_iid_statistics(s, n, t))
			abort();
		rc = qrt_iid_chisq_fit(s, n, bits, &stat, &df, &p);
		if (rc == 0)
			prob(p, "chisq fit p");
		else if (rc != QRT_ERANGE)
			abort();
		rc = qrt_iid_chisq_independence(s, n, bits, table, &stat, &df, &p);
		if (rc == 0)
			prob(p, "chisq independence p");
		else if (rc != QRT_ERANGE)
			abort();
	}
	return 0;
}
