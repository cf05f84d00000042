/* SPDX-License-Identifier: MIT */
/* qrt-selftest: options and the two modes. */
#ifndef QRT_SELFTEST_H
#define QRT_SELFTEST_H

#include <stddef.h>
#include <stdio.h>

#include "assess.h"
#include "qrt/source.h"

#define SELFTEST_MAX_SOURCES 32
/* Exit status when there was too little data to assess (verdict SHORT). */
#define SELFTEST_EXIT_SHORT 3
/* SP 800-90B assesses 10^6 samples; fewer is a "short" assessment (a mark,
 * not the verdict SHORT). */
#define SELFTEST_DEFAULT_SAMPLES 1000000u
#define SELFTEST_FULL_SAMPLES 1000000u
#define SELFTEST_DEFAULT_SECONDS 10.0
/* MultiMMC and LZ78Y tables are capped at this (they report QRT_ENOSPC if
 * the data would need more). */
#define SELFTEST_TABLE_CAP ((size_t)128 << 20)
/* Samples given to the permutation tests (10,000 shuffles each). */
#define SELFTEST_IID_SAMPLES 10000u

struct selftest_opts {
	const char *sources[SELFTEST_MAX_SOURCES];
	int nsources;
	size_t samples;
	double seconds;
	unsigned bits; /* --file: bits per sample, 1..8; 0: 8 */
	const char *file;
	const char *dump;
	int json, quiet, progress, ent_only, rngtest_only, list, iid;
};

/* One row of the report. */
struct row {
	const char *name;
	const char *status;   /* "ok", "absent", "failed" */
	char reason[256];
	const char *startup;  /* "pass", "fail", "-" */
	unsigned sample_bits;
	double claimed;       /* claimed min-entropy per estimator sample, <0 unknown */
	qrt_source_info info; /* the source's claim and how it was set */
	int has_info;
	unsigned long long health_failures;
	unsigned long long samples;
	double seconds;
	double bytes_per_second;
	const char *verdict;  /* "PASS", "FAIL", "ABSENT", "SHORT" (too little data),
			       * "ASSESSED" (narrow file samples) */
	struct assessment *a; /* NULL when nothing was collected */
};

/* Writes one JSON string literal. */
void json_string(FILE *f, const char *s);
/* Prints the rows as a table or JSON; returns the exit status. */
int report(const struct selftest_opts *o, struct row *rows, int n);

int selftest_file(const struct selftest_opts *o);
int selftest_sources(const struct selftest_opts *o);

#endif
