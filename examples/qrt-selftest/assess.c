/* SPDX-License-Identifier: MIT */
/* qrt-selftest: the batteries over a buffer (see assess.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assess.h"

void assess_bytes_init(struct assessment *a)
{
	memset(a, 0, sizeof *a);
	qrt_ent_init(&a->ent_state);
	qrt_fips_init(&a->fips, QRT_FIPS_RNGTEST);
	a->h_min_est = -1;
	a->ent_rc = QRT_ESTATE;
}

void assess_bytes_update(struct assessment *a, const uint8_t *p, size_t n)
{
	if (!a->skip_ent)
		qrt_ent_update(&a->ent_state, p, n);
	if (!a->skip_fips)
		qrt_fips_update(&a->fips, p, n);
}

void assess_bytes_final(struct assessment *a)
{
	double expect, limit;
	a->ent_rc = a->skip_ent ? QRT_OK : qrt_ent_final(&a->ent_state, &a->ent);
	/* An ideal source fails about 0.1% of FIPS blocks (40 of 39999 on
	 * 100 MB of MWC output, see docs/stats.md); more than that plus four
	 * standard deviations plus 3 is a failure. */
	expect = 0.001 * (double)a->fips.blocks;
	limit = expect + 4.0 * sqrt(expect) + 3.0;
	a->fips_ok = (double)a->fips.failures <= limit;
}

static void est_progress(void *user, int est, int on_bits)
{
	const struct assess_opts *o = (const struct assess_opts *)user;
	progress(o, qrt_sp90b_name(est), (double)(est + on_bits * QRT_SP90B_NEST) /
					     (2.0 * QRT_SP90B_NEST));
}

int assess_estimators(struct assessment *a, const uint8_t *s, size_t n,
		      unsigned bits, const struct assess_opts *o, const char **why)
{
	qrt_sp90b_assess_opts ao;
	size_t minimum, worst, size;
	void *scr;
	int rc;

	*why = NULL;
	if (n > o->max_est_samples)
		n = o->max_est_samples;
	a->est_samples = n;
	a->est_bits = bits;
	a->h_min = (double)bits;
	a->h_min_est = -1;
	memset(&ao, 0, sizeof ao);
	ao.original = ao.bitstring = QRT_SP90B_ALL;
	ao.progress = est_progress;
	ao.user = (void *)o;
	worst = qrt_sp90b_assess_scratch_size(n, bits, &ao, &minimum);
	if (worst == 0)
		return 0; /* fewer than 2 samples: nothing to assess */
	/* MultiMMC and LZ78Y take what there is up to the cap */
	size = worst < o->mmc_scratch_cap ? worst : o->mmc_scratch_cap;
	if (size < minimum)
		size = minimum;
	scr = malloc(size);
	if (!scr) {
		*why = "out of memory for the estimators";
		return -1;
	}
	rc = qrt_sp90b_assess(s, n, bits, &ao, scr, size, &a->sp);
	free(scr);
	progress(o, NULL, 1.0);
	if (rc == QRT_ENOSPC) {
		static char msg[96];
		snprintf(msg, sizeof msg, "MultiMMC/LZ78Y tables outgrew their %zu MiB of scratch",
			 size >> 20);
		*why = msg;
		return -1;
	}
	if (rc) { /* never hidden: a source or file then fails with the reason */
		static char msg[96];
		snprintf(msg, sizeof msg, "the SP 800-90B assessment refused %zu samples: %s", n,
			 qrt_strerror(rc));
		*why = msg;
		return -1;
	}
	a->est_run = 1;
	a->h_min = a->sp.h_assessed;
	a->h_min_est = a->sp.lowest;
	a->h_min_bits = a->sp.lowest_bitstring;
	return 0;
}

int assess_iid(struct assessment *a, const uint8_t *s, size_t n, unsigned bits,
	       size_t max_perm)
{
	uint32_t *table = malloc(QRT_IID_INDEP_TABLE * sizeof *table);
	uint8_t *scr;
	double T;
	int df;
	size_t np = n < max_perm ? n : max_perm;

	scr = malloc(np ? np : 1);
	if (!table || !scr) {
		free(table);
		free(scr);
		return -1;
	}
	a->iid_run = 1;
	a->iid_samples = np;
	a->iid_fit_rc = qrt_iid_chisq_fit(s, n, bits, &T, &df, &a->iid_fit_p);
	a->iid_indep_rc = qrt_iid_chisq_independence(s, n, bits, table, &T, &df,
						     &a->iid_indep_p);
	a->iid_perm_rc = qrt_iid_permutation(s, np, 10000, 0x5e1f7e57, scr, &a->iid_perm);
	free(table);
	free(scr);
	return 0;
}

void print_ent_report(FILE *f, const struct assessment *a)
{
	const qrt_ent_result *r = &a->ent;
	fprintf(f, "Entropy = %f bits per byte.\n", r->entropy);
	fprintf(f, "\nOptimum compression would reduce the size\n");
	fprintf(f, "of this %llu byte file by %d percent.\n\n",
		(unsigned long long)r->samples, r->compression);
	fprintf(f, "Chi square distribution for %llu samples is %1.2f, and randomly\n",
		(unsigned long long)r->samples, r->chisq);
	if (r->chisq_p < 0.0001)
		fprintf(f, "would exceed this value less than 0.01 percent of the times.\n\n");
	else if (r->chisq_p > 0.9999)
		fprintf(f, "would exceed this value more than than 99.99 percent of the times.\n\n");
	else
		fprintf(f, "would exceed this value %1.2f percent of the times.\n\n",
			r->chisq_p * 100);
	fprintf(f, "Arithmetic mean value of data bytes is %1.4f (127.5 = random).\n",
		r->mean);
	fprintf(f, "Monte Carlo value for Pi is %1.9f (error %1.2f percent).\n", r->pi,
		r->pi_error);
	if (r->scc_defined)
		fprintf(f, "Serial correlation coefficient is %1.6f (totally uncorrelated = 0.0).\n",
			r->scc);
	else
		fprintf(f, "Serial correlation coefficient is undefined (all values equal!).\n");
}

void print_ent_csv(FILE *f, const struct assessment *a)
{
	const qrt_ent_result *r = &a->ent;
	fprintf(f, "0,File-bytes,Entropy,Chi-square,Mean,Monte-Carlo-Pi,Serial-Correlation\n");
	fprintf(f, "1,%llu,%f,%f,%f,%f,%f\n", (unsigned long long)r->samples, r->entropy,
		r->chisq, r->mean, r->pi, r->scc);
}

void print_rngtest_report(FILE *f, const struct assessment *a)
{
	int i;
	if (a->fips.bytes < 4)
		return; /* rngtest gives up before its first word: no summary */
	fprintf(f, "rngtest: bits received from input: %llu\n",
		(unsigned long long)a->fips.bytes * 8);
	fprintf(f, "rngtest: FIPS 140-2 successes: %llu\n",
		(unsigned long long)a->fips.successes);
	fprintf(f, "rngtest: FIPS 140-2 failures: %llu\n",
		(unsigned long long)a->fips.failures);
	for (i = 0; i < QRT_FIPS_NTESTS; i++)
		fprintf(f, "rngtest: FIPS 140-2(2001-10-10) %s: %llu\n",
			qrt_fips_test_name(i), (unsigned long long)a->fips.fail[i]);
}

void progress(const struct assess_opts *o, const char *what, double frac)
{
	static const char *last_what;
	static int last_pct = -1;
	int i, w = 30, k = (int)(frac * w + 0.5), pct = (int)(frac * 100 + 0.5);
	if (!o->progress)
		return;
	if (!what) {
		fprintf(stderr, "\r%*s\r", 60, "");
		last_pct = -1;
		return;
	}
	if (what == last_what && pct == last_pct)
		return; /* redraw only when something shown changes */
	last_what = what;
	last_pct = pct;
	fprintf(stderr, "\r[");
	for (i = 0; i < w; i++)
		fputc(i < k ? '#' : '.', stderr);
	fprintf(stderr, "] %3d%% %-16s", pct, what);
	fflush(stderr);
}
