/* SPDX-License-Identifier: MIT */
/* qrt-selftest without --file: every entropy source of this build. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "qrt/platform.h"
#include "qrt/source.h"
#include "common/tool.h"
#include "selftest.h"

#define MIN_SAMPLES 1000 /* fewer cannot be assessed */

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Samples of sample_bits bits as one bit string (most significant bit of
 * each sample first) cut into bytes: the stream ent and rngtest see, and
 * the 8-bit samples of the estimators when a sample is wider than 8 bits. */
struct packer {
	uint8_t *out;
	size_t n;
	uint64_t acc;
	unsigned have;
};

static void pack(struct packer *p, uint64_t v, unsigned bits)
{
	while (bits > 0) {
		unsigned take = bits < 8 ? bits : 8;
		bits -= take;
		p->acc = (p->acc << take) | ((v >> bits) & ((1u << take) - 1));
		p->have += take;
		if (p->have >= 8) {
			p->have -= 8;
			p->out[p->n++] = (uint8_t)(p->acc >> p->have);
		}
	}
}

/* A failure is one line on stderr and exit status 1 (common/tool.h). */
static void dump_samples(const char *path, const uint8_t *s, size_t n)
{
	FILE *f = fopen(path, "wb");
	if (!f) {
		tool_write_error(path, errno);
		return;
	}
	tool_fclose(f, path, fwrite(s, 1, n, f) != n ? errno : 0);
}

static void test_source(const struct selftest_opts *o, const qrt_source_backend *b,
			int asked, struct row *r, int nrows_total)
{
	struct assess_opts ao;
	qrt_source src;
	qrt_source_ctx_word *ctx = NULL;
	uint64_t chunk[256];
	uint8_t *samples = NULL, *bytes = NULL;
	struct packer pk;
	size_t got = 0, want = o->samples, per, ns;
	double t0, t1, claim_sample;
	unsigned bits;
	int rc;

	memset(&ao, 0, sizeof ao);
	ao.max_est_samples = o->samples;
	ao.mmc_scratch_cap = SELFTEST_TABLE_CAP;
	ao.progress = o->progress;
	r->name = b->name;
	r->startup = "-";
	r->claimed = -1;
	r->verdict = "ABSENT";
	r->status = "absent";
	rc = qrt_source_probe(b, NULL, r->reason, sizeof r->reason);
	if (rc) {
		if (asked) {
			r->verdict = "FAIL";
		}
		return;
	}
	ctx = calloc(qrt_source_ctx_size(b) / sizeof *ctx + 1, sizeof *ctx);
	if (!ctx) {
		snprintf(r->reason, sizeof r->reason, "out of memory");
		r->status = "failed";
		r->verdict = "FAIL";
		return;
	}
	rc = qrt_source_open(&src, b, NULL, ctx, qrt_source_ctx_size(b), 0);
	t0 = now_s(); /* --seconds and the throughput count from here: the jitter
		       * sources' open measures them first (several seconds) */
	if (rc) {
		r->status = "failed";
		r->verdict = "FAIL";
		r->startup = (rc == QRT_EHEALTH_PERMANENT || rc == QRT_EHEALTH_INTERMITTENT)
				     ? "fail" : "-";
		snprintf(r->reason, sizeof r->reason, "%s: %s", qrt_error_name(rc),
			 qrt_source_reason(&src)[0] ? qrt_source_reason(&src) : qrt_strerror(rc));
		if (rc == QRT_EHEALTH_PERMANENT || rc == QRT_EHEALTH_INTERMITTENT)
			qrt_source_close(&src);
		free(ctx);
		return;
	}
	r->startup = "pass";
	r->status = "ok";
	r->reason[0] = 0;
	r->info = src.info;
	r->has_info = 1;
	bits = src.info.sample_bits;
	r->sample_bits = bits;
	/* the estimators' samples: the raw samples up to 8 bits, else bytes */
	per = bits <= 8 ? 1 : (size_t)(bits + 7) / 8;
	samples = malloc(want);
	bytes = malloc(want * per + 16);
	r->a = calloc(1, sizeof *r->a);
	if (!samples || !bytes || !r->a) {
		snprintf(r->reason, sizeof r->reason, "out of memory");
		r->status = "failed";
		r->verdict = "FAIL";
		goto out;
	}
	memset(&pk, 0, sizeof pk);
	pk.out = bytes;
	while (got < want) {
		size_t n = want - got < 256 ? want - got : 256, i;
		if (bits > 8 && n > 32)
			n = 32; /* keep the byte stream within `want` samples' room */
		rc = qrt_source_read_raw(&src, chunk, n);
		if (rc == QRT_EHEALTH_INTERMITTENT) {
			r->health_failures++;
			continue;
		}
		if (rc == QRT_EAGAIN)
			continue;
		if (rc) {
			r->status = "failed";
			if (rc == QRT_EHEALTH_PERMANENT)
				r->health_failures++;
			snprintf(r->reason, sizeof r->reason, "%s after %zu samples: %s",
				 qrt_error_name(rc), got, qrt_source_reason(&src));
			break;
		}
		for (i = 0; i < n; i++) {
			if (bits <= 8)
				samples[got + i] = (uint8_t)chunk[i];
			pack(&pk, chunk[i], bits);
		}
		got += n;
		if (bits > 8 && pk.n >= want)
			break;
		if (now_s() - t0 > o->seconds)
			break;
		progress(&ao, b->name, (double)got / (double)want);
	}
	t1 = now_s();
	progress(&ao, NULL, 1.0);
	r->samples = got;
	r->seconds = t1 - t0;
	r->bytes_per_second = r->seconds > 0 ? (double)got * bits / 8.0 / r->seconds : 0;
	claim_sample = src.info.h_millibits / 1000.0;
	if (bits > 8) {
		/* wide samples are assessed as bytes of their bit string */
		claim_sample = claim_sample * 8.0 / bits;
		memcpy(samples, bytes, pk.n < want ? pk.n : want);
	}
	r->claimed = claim_sample;

	assess_bytes_init(r->a);
	assess_bytes_update(r->a, bytes, pk.n);
	assess_bytes_final(r->a);
	ns = bits <= 8 ? got : (pk.n < want ? pk.n : want);
	{
		unsigned eb = bits <= 8 ? bits : 8;
		if (o->dump) {
			char path[4096];
			if (nrows_total == 1)
				snprintf(path, sizeof path, "%s", o->dump);
			else
				snprintf(path, sizeof path, "%s.%s", o->dump, b->name);
			dump_samples(path, samples, ns);
		}
		const char *why = NULL;
		if (ns > 0 && (assess_estimators(r->a, samples, ns, eb, &ao, &why) ||
			       (o->iid && assess_iid(r->a, samples, ns, eb, SELFTEST_IID_SAMPLES)))) {
			snprintf(r->reason, sizeof r->reason, "%s",
				 why ? why : "out of memory for the estimators");
			r->status = "failed";
		}
	}
	if (!strcmp(r->status, "failed")) {
		r->verdict = "FAIL";
	} else if (ns < MIN_SAMPLES) {
		r->verdict = "FAIL";
		snprintf(r->reason, sizeof r->reason,
			 "only %zu samples in %.1f s (need %d: raise --seconds)", ns,
			 r->seconds, MIN_SAMPLES);
	} else if (r->a->h_min_est < 0) {
		r->verdict = "FAIL";
		snprintf(r->reason, sizeof r->reason, "no estimator could run on %zu samples", got);
	} else if (r->a->h_min < claim_sample) {
		r->verdict = "FAIL";
		snprintf(r->reason, sizeof r->reason,
			 "estimated %.4f < claimed %.4f bits per sample (%s%s)", r->a->h_min,
			 claim_sample, qrt_sp90b_name(r->a->h_min_est),
			 r->a->h_min_bits ? " on the bits" : "");
	} else if (claim_sample * 8.0 / (bits <= 8 ? bits : 8) >= 7.5 && !r->a->fips_ok) {
		/* a source claiming (nearly) full entropy must pass FIPS 140-2 */
		r->verdict = "FAIL";
		snprintf(r->reason, sizeof r->reason, "FIPS 140-2: %llu of %llu blocks failed",
			 (unsigned long long)r->a->fips.failures,
			 (unsigned long long)r->a->fips.blocks);
	} else {
		r->verdict = "PASS";
	}
out:
	free(samples);
	free(bytes);
	qrt_source_close(&src);
	free(ctx);
}

int selftest_sources(const struct selftest_opts *o)
{
	size_t nb = qrt_platform_backend_count(), i;
	struct row *rows;
	int n = 0, k, rc;

	if (o->list) {
		for (i = 0; i < nb; i++) {
			const qrt_source_backend *b = qrt_platform_backend(i);
			char reason[QRT_SOURCE_REASON_MAX];
			int prc = qrt_source_probe(b, NULL, reason, sizeof reason);
			printf("%-14s %-8s %s%s%s\n", b->name, prc ? "absent" : "present",
			       b->summary, prc ? ": " : "", prc ? reason : "");
		}
		return 0;
	}
	for (k = 0; k < o->nsources; k++)
		if (!qrt_platform_find(o->sources[k])) {
			fprintf(stderr, "qrt-selftest: no source '%s' in this build (see --list)\n",
				o->sources[k]);
			return 2;
		}
	rows = calloc(nb + 1, sizeof *rows);
	if (!rows)
		return 1;
	for (i = 0; i < nb; i++) {
		const qrt_source_backend *b = qrt_platform_backend(i);
		int asked = 0;
		if (o->nsources) {
			for (k = 0; k < o->nsources; k++)
				if (!strcmp(o->sources[k], b->name))
					asked = 1;
			if (!asked)
				continue;
		}
		test_source(o, b, asked, &rows[n], o->nsources ? o->nsources : (int)nb);
		n++;
	}
	rc = report(o, rows, n);
	for (k = 0; k < n; k++)
		free(rows[k].a);
	free(rows);
	return rc;
}
