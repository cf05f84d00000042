/* SPDX-License-Identifier: MIT */
/* qrt-selftest: running the batteries over a buffer of samples. */
#ifndef QRT_SELFTEST_ASSESS_H
#define QRT_SELFTEST_ASSESS_H

#include <stdint.h>
#include <stdio.h>

#include "qrt/stats.h"

/* The batteries' results for one byte stream plus its samples. */
struct assessment {
	/* ent and rngtest views of the byte stream */
	qrt_ent ent_state;
	qrt_ent_result ent;
	int ent_rc;
	qrt_fips fips; /* large: keep assessments static or on the heap */
	int fips_ok;   /* failures within what an ideal source gives */
	int skip_ent, skip_fips; /* set after init to run only one battery */
	/* SP 800-90B estimators on the samples and their bits, as NIST's
	 * ea_non_iid runs them (qrt_sp90b_assess) */
	size_t est_samples;
	unsigned est_bits;
	int est_run;                  /* 1 when the assessment ran */
	qrt_sp90b_assessment sp;
	double h_min;                 /* h_assessed */
	int h_min_est;                /* its estimator, -1 if none ran */
	int h_min_bits;               /* 1 when that was on the bitstring */
	/* SP 800-90B section 5 IID tests (only with --iid) */
	int iid_run;
	size_t iid_samples;
	qrt_iid_result iid_perm;
	int iid_perm_rc, iid_fit_rc, iid_indep_rc;
	double iid_fit_p, iid_indep_p;
};

/* Options shared by the assessments. */
struct assess_opts {
	size_t max_est_samples; /* samples given to the estimators */
	size_t mmc_scratch_cap; /* bytes for MultiMMC/LZ78Y tables */
	int progress;           /* draw a progress bar on stderr */
};

/* Feeds a byte stream to ent and rngtest's FIPS view (streaming). */
void assess_bytes_init(struct assessment *a);
void assess_bytes_update(struct assessment *a, const uint8_t *p, size_t n);
void assess_bytes_final(struct assessment *a);

/* Runs the SP 800-90B assessment on samples s[0..n-1] of the given width
 * (1..8): H_original, H_bitstring and min(H_original, bits x H_bitstring),
 * as NIST's tool computes them (qrt_sp90b_assess). 0, or -1 when memory
 * ran out (*why says for what). */
int assess_estimators(struct assessment *a, const uint8_t *s, size_t n,
		      unsigned bits, const struct assess_opts *o, const char **why);

/* The IID tests: chi-square fit and independence on the samples, and the
 * permutation tests (10,000 shuffles) on the first max_perm of them. */
int assess_iid(struct assessment *a, const uint8_t *s, size_t n, unsigned bits,
	       size_t max_perm);

/* ent's own report, byte for byte. */
void print_ent_report(FILE *f, const struct assessment *a);
/* ent -t's CSV, byte for byte. */
void print_ent_csv(FILE *f, const struct assessment *a);
/* rngtest's summary lines (the counters), byte for byte. */
void print_rngtest_report(FILE *f, const struct assessment *a);

/* Progress bar on stderr (only when o->progress). */
void progress(const struct assess_opts *o, const char *what, double frac);

#endif
