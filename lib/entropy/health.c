/* SPDX-License-Identifier: MIT */
/* SP 800-90B continuous health tests: see qrt/health.h. */
#include "qrt/health.h"

#include <string.h>

int qrt_health_rct_cutoff(uint32_t h_millibits, unsigned alpha_log2,
			  uint32_t *cutoff)
{
	uint64_t num;
	if (!cutoff || h_millibits == 0 || alpha_log2 == 0 ||
	    alpha_log2 > QRT_HEALTH_ALPHA_LOG2_MAX)
		return QRT_EINVAL;
	num = (uint64_t)alpha_log2 * 1000u;
	*cutoff = (uint32_t)(1u + (num + h_millibits - 1u) / h_millibits);
	return 0;
}

double qrt_health_exp2_neg_milli(uint32_t millibits)
{
	/* 2^-(k + f) = 2^-k * e^(-f ln 2) with 0 <= f < 1: the series for
	 * e^y, |y| < 0.7, reaches double precision within 25 terms, and the
	 * 2^-k scaling is exact. No libm, so every platform agrees. */
	const double ln2 = 0.69314718055994530941723212145818;
	uint32_t k = millibits / 1000u, i;
	double y = -(double)(millibits % 1000u) / 1000.0 * ln2;
	double term = 1.0, sum = 1.0;
	for (i = 1; i < 30; i++) {
		term *= y / (double)i;
		sum += term;
	}
	for (i = 0; i < k; i++)
		sum *= 0.5;
	return sum;
}

int qrt_health_apt_cutoff(uint32_t window, uint32_t h_millibits,
			  unsigned alpha_log2, uint32_t *cutoff)
{
	/* Binomial weights relative to the mode (w(mode) = 1), so nothing
	 * overflows: the largest term is 1 and the sum is about
	 * sqrt(2 pi W p q). Terms below 1e-280 are dropped; they are more than
	 * 200 decades below alpha * total. The tail is summed from the top
	 * down, which adds the small terms first. */
	const double tiny = 1e-280;
	double p, q, r, alpha, total, w, wtop, tail;
	uint32_t mode, k, ktop, i;
	if (!cutoff || window < 2 || window > 4096 || h_millibits == 0 ||
	    h_millibits > 64000u || alpha_log2 == 0 ||
	    alpha_log2 > QRT_HEALTH_ALPHA_LOG2_MAX)
		return QRT_EINVAL;
	p = qrt_health_exp2_neg_milli(h_millibits);
	q = 1.0 - p;
	if (q <= 0.0) {
		*cutoff = window;
		return 0;
	}
	r = p / q;
	alpha = 1.0;
	for (i = 0; i < alpha_log2; i++)
		alpha *= 0.5;
	mode = (uint32_t)((double)(window + 1u) * p);
	if (mode > window)
		mode = window;
	total = 1.0;
	w = 1.0;
	ktop = mode;
	wtop = 1.0;
	for (k = mode; k < window; k++) {
		w *= (double)(window - k) / (double)(k + 1u) * r;
		if (w < tiny)
			break;
		total += w;
		ktop = k + 1u;
		wtop = w;
	}
	w = 1.0;
	for (k = mode; k > 0; k--) {
		w *= (double)k / ((double)(window - k + 1u) * r);
		if (w < tiny)
			break;
		total += w;
	}
	/* P(B >= ktop + 1) is negligible, so the answer is at most ktop + 1. */
	tail = 0.0;
	w = wtop;
	for (k = ktop;; k--) {
		tail += w;
		if (tail > alpha * total) {
			*cutoff = k + 1u;
			break;
		}
		if (k == 0) {
			*cutoff = 1u;
			break;
		}
		w *= (double)k / ((double)(window - k + 1u) * r);
	}
	/* The count includes the window's first sample, so C = 1 would alarm
	 * on every window: for large H the formula gives 1 and one repeat of
	 * the first sample (C = 2) is the least meaningful alarm. */
	if (*cutoff < 2u)
		*cutoff = 2u;
	if (*cutoff > window)
		*cutoff = window;
	return 0;
}

int qrt_health_init(qrt_health *h, uint32_t sample_bits, uint32_t h_millibits,
		    unsigned alpha_log2)
{
	uint32_t rct, apt, win;
	int rc;
	if (!h || sample_bits == 0 || sample_bits > 64 || h_millibits == 0 ||
	    h_millibits > 1000u * sample_bits)
		return QRT_EINVAL;
	if (alpha_log2 == 0)
		alpha_log2 = QRT_HEALTH_ALPHA_LOG2_DEFAULT;
	win = sample_bits == 1 ? QRT_HEALTH_APT_WINDOW_BINARY
			       : QRT_HEALTH_APT_WINDOW;
	rc = qrt_health_rct_cutoff(h_millibits, alpha_log2, &rct);
	if (rc)
		return rc;
	rc = qrt_health_apt_cutoff(win, h_millibits, alpha_log2, &apt);
	if (rc)
		return rc;
	memset(h, 0, sizeof *h);
	h->h_millibits = h_millibits;
	h->alpha_log2 = alpha_log2;
	h->rct_cutoff = rct;
	h->apt_cutoff = apt;
	h->apt_window = win;
	return 0;
}

void qrt_health_restart(qrt_health *h)
{
	h->rct_count = 0;
	h->apt_count = 0;
	h->apt_index = 0;
	h->rct_last = 0;
	h->apt_first = 0;
}

int qrt_health_feed(qrt_health *h, const uint64_t *samples, size_t n,
		    size_t *consumed)
{
	size_t i;
	if (!h || (!samples && n))
		return QRT_EINVAL;
	for (i = 0; i < n; i++) {
		uint64_t x = samples[i];
		int alarm = QRT_HEALTH_OK;
		if (h->rct_count == 0 || x != h->rct_last) {
			h->rct_last = x;
			h->rct_count = 1;
		} else if (++h->rct_count >= h->rct_cutoff) {
			alarm = QRT_HEALTH_RCT;
		}
		if (h->apt_index == 0) {
			h->apt_first = x;
			h->apt_count = 1;
			h->apt_index = 1;
		} else {
			if (x == h->apt_first && ++h->apt_count >= h->apt_cutoff &&
			    alarm == QRT_HEALTH_OK)
				alarm = QRT_HEALTH_APT;
			if (++h->apt_index == h->apt_window)
				h->apt_index = 0;
		}
		h->samples++;
		if (alarm != QRT_HEALTH_OK) {
			h->alarm = (uint32_t)alarm;
			h->alarm_count++;
			qrt_health_restart(h);
			if (consumed)
				*consumed = i + 1;
			return alarm;
		}
	}
	if (consumed)
		*consumed = n;
	return QRT_HEALTH_OK;
}

uint32_t qrt_condition_samples(uint32_t h_millibits)
{
	uint64_t num = (uint64_t)QRT_CONDITION_INPUT_BITS * 1000u;
	if (h_millibits == 0)
		return 0;
	return (uint32_t)((num + h_millibits - 1u) / h_millibits);
}
