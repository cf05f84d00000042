/* SPDX-License-Identifier: MIT */
/* The entropy source wrapper (health tests, conditioning): see qrt/source.h. */
#include "qrt/source.h"
#include "qrt/sha256.h"
#include "qrti_text.h"

#include <string.h>

/* Samples fetched per backend call inside the core (stack buffer). */
#define CHUNK 64u

/* The required fields of a backend table (qrt/source.h). */
static int complete(const qrt_source_backend *b)
{
	return b && b->name && b->summary && b->ctx_size > 0 && b->probe &&
	       b->open && b->read;
}

int qrt_source_probe(const qrt_source_backend *b, const void *config,
		     char *reason, size_t reason_len)
{
	if (!complete(b) || !reason || reason_len == 0)
		return QRT_EINVAL;
	reason[0] = '\0';
	return b->probe(config, reason, reason_len);
}

size_t qrt_source_ctx_size(const qrt_source_backend *b)
{
	return b ? b->ctx_size : 0;
}

unsigned qrt_source_sample_bytes(uint32_t sample_bits)
{
	if (sample_bits <= 8)
		return 1;
	if (sample_bits <= 16)
		return 2;
	if (sample_bits <= 32)
		return 4;
	return 8;
}

int qrt_source_pack(const uint64_t *samples, size_t n, uint32_t sample_bits,
		    uint8_t *out, size_t out_len)
{
	unsigned w = qrt_source_sample_bytes(sample_bits), j;
	size_t i;
	if (sample_bits == 0 || sample_bits > 64 || (!samples && n) ||
	    (!out && n))
		return QRT_EINVAL;
	if (out_len / w < n)
		return QRT_ENOSPC;
	for (i = 0; i < n; i++)
		for (j = 0; j < w; j++)
			out[i * w + j] = (uint8_t)(samples[i] >> (8 * j));
	return 0;
}

static void set_reason(qrt_source *s, const char *what)
{
	qrti_text_set(s->reason, sizeof s->reason, s->backend->name);
	qrti_text_cat(s->reason, sizeof s->reason, ": ");
	qrti_text_cat(s->reason, sizeof s->reason, what);
}

static int fail(qrt_source *s, int code)
{
	s->state = QRT_SOURCE_FAILED;
	s->fail_code = code;
	return code;
}

/* One backend read of n <= CHUNK samples, checked against the width. */
static int fetch(qrt_source *s, uint64_t *buf, size_t n)
{
	char why[QRT_SOURCE_REASON_MAX];
	uint64_t mask = s->info.sample_bits == 64
				? ~(uint64_t)0
				: (((uint64_t)1 << s->info.sample_bits) - 1u);
	size_t i;
	int rc;
	why[0] = '\0';
	rc = s->backend->read(s->ctx, buf, n, why, sizeof why);
	if (rc == 0) {
		for (i = 0; i < n; i++)
			if (buf[i] & ~mask)
				break;
		if (i < n) {
			set_reason(s, "backend returned a sample wider than its "
				      "declared width (driver bug)");
			rc = QRT_EIO;
		}
	} else {
		set_reason(s, why[0] ? why : qrt_strerror(rc));
	}
	if (rc == 0) {
		s->samples_read += n;
		return 0;
	}
	qrt_wipe(buf, n * sizeof *buf);
	if (rc == QRT_EAGAIN)
		return rc;
	if (rc > 0 || rc < QRT_ERROR_LAST)
		rc = QRT_EIO;
	return fail(s, rc);
}

static void alarm_reason(qrt_source *s, int alarm, int permanent)
{
	char *r = s->reason;
	size_t cap = sizeof s->reason;
	if (alarm == QRT_HEALTH_PREDICT) {
		unsigned k = s->health.pred_alarm & ~QRT_PREDICT_COUNT_FLAG;
		set_reason(s, "predictor test: the ");
		qrti_text_cat(r, cap, qrt_health_predictor_name(k));
		qrti_text_cat(r, cap, " predictor was right ");
		if (s->health.pred_alarm & QRT_PREDICT_COUNT_FLAG) {
			qrti_text_u64(r, cap, s->health.pred_count_cutoff);
			qrti_text_cat(r, cap, " times in a window of ");
			qrti_text_u64(r, cap, QRT_HEALTH_PREDICT_WINDOW);
		} else {
			qrti_text_u64(r, cap, s->health.pred_run_cutoff);
			qrti_text_cat(r, cap, " times in a row");
		}
	} else {
		set_reason(s, alarm == QRT_HEALTH_RCT ? "repetition count test: "
						      : "adaptive proportion test: ");
		qrti_text_u64(r, cap, alarm == QRT_HEALTH_RCT ? s->health.rct_cutoff
							      : s->health.apt_cutoff);
		qrti_text_cat(r, cap, alarm == QRT_HEALTH_RCT
					      ? " identical samples in a row"
					      : " repeats of one value in a window of ");
		if (alarm == QRT_HEALTH_APT)
			qrti_text_u64(r, cap, s->health.apt_window);
	}
	qrti_text_cat(r, cap, permanent ? " during the start-up test (permanent)"
					: " (intermittent; samples discarded)");
}

/* Start-up test: QRT_HEALTH_STARTUP_SAMPLES samples, all discarded. */
static int startup(qrt_source *s)
{
	uint64_t buf[CHUNK];
	uint32_t left = QRT_HEALTH_STARTUP_SAMPLES;
	int rc = 0;
	qrt_health_restart(&s->health);
	while (left) {
		size_t n = left < CHUNK ? left : CHUNK;
		int alarm;
		rc = fetch(s, buf, n);
		if (rc)
			break;
		alarm = qrt_health_feed(&s->health, buf, n, NULL);
		s->samples_discarded += n;
		if (alarm != QRT_HEALTH_OK) {
			alarm_reason(s, alarm, 1);
			rc = fail(s, QRT_EHEALTH_PERMANENT);
			break;
		}
		left -= (uint32_t)n;
	}
	qrt_wipe(buf, sizeof buf);
	if (rc == 0)
		s->state = QRT_SOURCE_READY;
	return rc;
}

static int ensure_ready(qrt_source *s)
{
	if (!s || !s->backend || s->state == QRT_SOURCE_CLOSED)
		return QRT_ESTATE;
	if (s->state == QRT_SOURCE_FAILED)
		return s->fail_code;
	if (s->state == QRT_SOURCE_STARTUP)
		return startup(s);
	return 0;
}

/* An alarm outside start-up: intermittent; re-arm the start-up test. */
static int intermittent(qrt_source *s, int alarm)
{
	alarm_reason(s, alarm, 0);
	s->intermittent++;
	s->state = QRT_SOURCE_STARTUP;
	return QRT_EHEALTH_INTERMITTENT;
}

int qrt_source_open(qrt_source *s, const qrt_source_backend *b,
		    const void *config, void *ctx_mem, size_t ctx_size,
		    unsigned alpha_log2)
{
	char why[QRT_SOURCE_REASON_MAX];
	int rc;
	if (!s)
		return QRT_EINVAL;
	memset(s, 0, sizeof *s);
	if (!complete(b) || !ctx_mem ||
	    ((uintptr_t)ctx_mem % QRT_SOURCE_CTX_ALIGN) != 0 ||
	    alpha_log2 > QRT_HEALTH_ALPHA_LOG2_MAX)
		return QRT_EINVAL;
	s->backend = b;
	if (ctx_size < b->ctx_size) {
		set_reason(s, "context buffer smaller than the backend needs");
		return QRT_ENOSPC;
	}
	memset(ctx_mem, 0, b->ctx_size);
	why[0] = '\0';
	s->info.assessed_by = -1; /* a fixed claim unless open() measures */
	rc = b->open(ctx_mem, config, &s->info, why, sizeof why);
	if (rc) {
		set_reason(s, why[0] ? why : qrt_strerror(rc));
		qrt_wipe(ctx_mem, b->ctx_size);
		s->backend = b;
		return rc < 0 ? rc : QRT_EIO;
	}
	s->ctx = ctx_mem;
	rc = qrt_health_init(&s->health, s->info.sample_bits,
			     s->info.h_millibits, alpha_log2);
	if (rc) {
		set_reason(s, "backend claims an invalid width or entropy");
		if (b->close)
			b->close(ctx_mem);
		qrt_wipe(ctx_mem, b->ctx_size);
		s->ctx = NULL;
		return rc;
	}
	s->samples_per_block = qrt_condition_samples(s->info.h_millibits);
	s->state = QRT_SOURCE_STARTUP;
	return startup(s);
}

int qrt_source_read_raw(qrt_source *s, uint64_t *samples, size_t n)
{
	size_t done = 0;
	int rc;
	if (!s || (!samples && n))
		return QRT_EINVAL;
	rc = ensure_ready(s);
	while (rc == 0 && done < n) {
		size_t k = n - done < CHUNK ? n - done : CHUNK;
		int alarm;
		rc = fetch(s, samples + done, k);
		if (rc)
			break;
		alarm = qrt_health_feed(&s->health, samples + done, k, NULL);
		if (alarm != QRT_HEALTH_OK) {
			rc = intermittent(s, alarm);
			done += k;
			break;
		}
		done += k;
	}
	if (rc) {
		if (s && s->backend)
			s->samples_discarded += done;
		if (n)
			qrt_wipe(samples, n * sizeof *samples);
	}
	return rc;
}

/* One conditioned block: SHA-256 of samples_per_block tested samples. */
static int block(qrt_source *s, uint8_t digest[QRT_SHA256_SIZE])
{
	uint64_t buf[CHUNK];
	uint8_t bytes[CHUNK * 8];
	qrt_sha256 h;
	uint32_t left = s->samples_per_block;
	unsigned w = qrt_source_sample_bytes(s->info.sample_bits);
	int rc = 0;
	qrt_sha256_init(&h);
	while (left) {
		size_t n = left < CHUNK ? left : CHUNK;
		int alarm;
		rc = fetch(s, buf, n);
		if (rc)
			break;
		alarm = qrt_health_feed(&s->health, buf, n, NULL);
		if (alarm != QRT_HEALTH_OK) {
			rc = intermittent(s, alarm);
			break;
		}
		qrt_source_pack(buf, n, s->info.sample_bits, bytes, sizeof bytes);
		qrt_sha256_update(&h, bytes, n * w);
		left -= (uint32_t)n;
	}
	if (rc == 0)
		qrt_sha256_final(&h, digest);
	else
		s->samples_discarded += s->samples_per_block - left;
	qrt_wipe(&h, sizeof h);
	qrt_wipe(buf, sizeof buf);
	qrt_wipe(bytes, sizeof bytes);
	return rc;
}

int qrt_source_read(qrt_source *s, uint8_t *out, size_t len)
{
	uint8_t digest[QRT_SHA256_SIZE];
	size_t done = 0;
	int rc;
	if (!s || (!out && len))
		return QRT_EINVAL;
	rc = ensure_ready(s);
	while (rc == 0 && done < len) {
		size_t k = len - done < QRT_SHA256_SIZE ? len - done
							 : QRT_SHA256_SIZE;
		rc = block(s, digest);
		if (rc)
			break;
		memcpy(out + done, digest, k);
		done += k;
	}
	qrt_wipe(digest, sizeof digest);
	if (rc && len)
		qrt_wipe(out, len);
	return rc;
}

void qrt_source_close(qrt_source *s)
{
	if (!s)
		return;
	if (s->backend && s->ctx) {
		if (s->backend->close)
			s->backend->close(s->ctx);
		qrt_wipe(s->ctx, s->backend->ctx_size);
	}
	qrt_wipe(&s->health, sizeof s->health);
	s->ctx = NULL;
	s->state = QRT_SOURCE_CLOSED;
}

const char *qrt_source_reason(const qrt_source *s)
{
	return s ? s->reason : "";
}
