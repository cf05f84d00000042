/* SPDX-License-Identifier: MIT */
/* qrt-selftest --file: a file's bytes as ent and rngtest see them, plus
 * the SP 800-90B estimators on its first --samples bytes. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "selftest.h"

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

int selftest_file(const struct selftest_opts *o)
{
	static struct assessment a;
	static uint8_t buf[1 << 16];
	struct assess_opts ao;
	struct row r;
	uint8_t *head = NULL;
	size_t nhead = 0, cap = 0, n;
	double t0, t1;
	FILE *f;

	f = fopen(o->file, "rb");
	if (!f) {
		fprintf(stderr, "qrt-selftest: %s: %s\n", o->file, strerror(errno));
		return 1;
	}
	memset(&ao, 0, sizeof ao);
	ao.max_est_samples = o->samples;
	ao.mmc_scratch_cap = SELFTEST_TABLE_CAP;
	ao.progress = o->progress;
	assess_bytes_init(&a);
	a.skip_ent = o->rngtest_only;
	a.skip_fips = o->ent_only;
	t0 = now_s();
	while ((n = fread(buf, 1, sizeof buf, f)) > 0) {
		size_t take = o->samples - nhead < n ? o->samples - nhead : n;
		assess_bytes_update(&a, buf, n);
		if (!a.skip_ent && !a.skip_fips && take) {
			/* the estimators' samples grow with what the file holds, up
			 * to --samples: a huge --samples allocates nothing extra */
			if (nhead + take > cap) {
				size_t nc = cap ? cap : sizeof buf;
				uint8_t *nh;
				while (nc < nhead + take)
					nc = nc > o->samples / 2 ? o->samples : 2 * nc;
				if (nc > o->samples)
					nc = o->samples;
				if (!(nh = realloc(head, nc))) {
					fprintf(stderr, "qrt-selftest: out of memory\n");
					fclose(f);
					free(head);
					return 1;
				}
				head = nh;
				cap = nc;
			}
			memcpy(head + nhead, buf, take);
			nhead += take;
		}
	}
	if (ferror(f)) {
		fprintf(stderr, "qrt-selftest: %s: read error\n", o->file);
		fclose(f);
		free(head);
		return 1;
	}
	fclose(f);
	assess_bytes_final(&a);
	t1 = now_s();
	if (a.ent_rc || (a.skip_ent && a.fips.bytes == 0)) {
		fprintf(stderr, "qrt-selftest: %s: empty file\n", o->file);
		free(head);
		return 1;
	}
	if (o->ent_only) {
		if (o->ent_only == 2)
			print_ent_csv(stdout, &a);
		else
			print_ent_report(stdout, &a);
		free(head);
		return 0;
	}
	if (o->rngtest_only) {
		print_rngtest_report(stdout, &a);
		free(head);
		return a.fips.failures ? 1 : 0; /* rngtest's convention */
	}
	{
		/* the width: --bits N, the low N bits of each byte as in NIST's
		 * ea_non_iid, where a wider byte is an error too; default 8 */
		unsigned used = 0, bits = o->bits ? o->bits : 8;
		const char *why;
		size_t i;
		uint8_t all = 0;
		for (i = 0; i < nhead; i++)
			all |= head[i];
		while (all >> used)
			used++;
		if (used > bits) {
			fprintf(stderr, "qrt-selftest: %s: the data do not fit in %u bits per "
					"sample (a byte uses bit %u)\n", o->file, bits, used - 1);
			free(head);
			return 1;
		}
		if (assess_estimators(&a, head, nhead, bits, &ao, &why) ||
		    (o->iid && assess_iid(&a, head, nhead, bits, SELFTEST_IID_SAMPLES))) {
			fprintf(stderr, "qrt-selftest: %s\n", why ? why : "out of memory for the estimators");
			free(head);
			return 1;
		}
	}
	free(head);

	memset(&r, 0, sizeof r);
	r.name = o->file;
	r.status = "ok";
	r.startup = "-";
	r.sample_bits = a.est_bits;
	r.claimed = -1;
	r.samples = a.ent.samples;
	r.seconds = t1 - t0;
	r.bytes_per_second = r.seconds > 0 ? (double)a.ent.samples / r.seconds : 0;
	r.a = &a;
	/* a file passes when FIPS failures are what an ideal source gives and
	 * ent's chi-square is not in a 0.01% tail */
	r.verdict = a.fips_ok && a.ent.chisq_p >= 0.0001 && a.ent.chisq_p <= 0.9999
			    ? "PASS" : "FAIL";
	if (a.fips.blocks == 0) {
		/* rngtest keeps the first 4 bytes for its continuous test, then
		 * cuts 2500-byte blocks: a shorter file is no evidence either way */
		r.verdict = "SHORT";
		snprintf(r.reason, sizeof r.reason,
			 "too short to assess: %llu bytes hold no FIPS 140-2 block (needs %u)",
			 (unsigned long long)a.ent.samples, 4u + QRT_FIPS_BLOCK_BYTES);
	} else if (!a.fips_ok)
		snprintf(r.reason, sizeof r.reason, "FIPS 140-2: %llu of %llu blocks failed",
			 (unsigned long long)a.fips.failures,
			 (unsigned long long)a.fips.blocks);
	else if (r.verdict[0] == 'F')
		snprintf(r.reason, sizeof r.reason, "chi-square probability %.4f%% is in a 0.01%% tail",
			 a.ent.chisq_p * 100);
	if (a.est_bits < 8 && strcmp(r.verdict, "SHORT") != 0) {
		/* FIPS 140-2 and ent judge bytes; samples of fewer bits are not
		 * uniform bytes, and a file has no claim to hold the estimate
		 * against: the estimates are the result */
		r.verdict = "ASSESSED";
		snprintf(r.reason, sizeof r.reason, "%u-bit samples: the byte batteries (FIPS 140-2, "
			 "ent) do not apply; no pass or fail", a.est_bits);
	}
	return report(o, &r, 1);
}
