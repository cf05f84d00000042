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

/* The smallest C with P(Binomial(window, 2^-H) >= C) <= 2^-alpha_log2,
 * unclamped: window + 1 when even C = window is more likely. */
static uint32_t critbinom(uint32_t window, uint32_t h_millibits, unsigned alpha_log2)
{
	/* Binomial weights relative to the mode (w(mode) = 1), so nothing
	 * overflows: the largest term is 1 and the sum is about
	 * sqrt(2 pi W p q). Terms below 1e-280 are dropped; they are more than
	 * 200 decades below alpha * total. The tail is summed from the top
	 * down, which adds the small terms first. */
	const double tiny = 1e-280;
	double p, q, r, alpha, total, w, wtop, tail;
	uint32_t mode, k, ktop, i, cutoff;
	p = qrt_health_exp2_neg_milli(h_millibits);
	q = 1.0 - p;
	if (q <= 0.0)
		return window + 1u;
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
			cutoff = k + 1u;
			break;
		}
		if (k == 0) {
			cutoff = 1u;
			break;
		}
		w *= (double)k / ((double)(window - k + 1u) * r);
	}
	return cutoff;
}

int qrt_health_apt_cutoff(uint32_t window, uint32_t h_millibits,
			  unsigned alpha_log2, uint32_t *cutoff)
{
	if (!cutoff || window < 2 || window > 4096 || h_millibits == 0 ||
	    h_millibits > 64000u || alpha_log2 == 0 ||
	    alpha_log2 > QRT_HEALTH_ALPHA_LOG2_MAX)
		return QRT_EINVAL;
	*cutoff = critbinom(window, h_millibits, alpha_log2);
	/* The count includes the window's first sample, so C = 1 would alarm
	 * on every window: for large H the formula gives 1 and one repeat of
	 * the first sample (C = 2) is the least meaningful alarm. */
	if (*cutoff < 2u)
		*cutoff = 2u;
	if (*cutoff > window)
		*cutoff = window;
	return 0;
}

/* Each of the predictor test's six statistics gets alpha / 2^3. */
#define PREDICT_ALPHA_SHARE 3u
#define PREDICT_LOG2_WINDOW 12u

int qrt_health_predict_cutoffs(uint32_t h_millibits, unsigned alpha_log2,
			       uint32_t *run, uint32_t *count)
{
	uint64_t num;
	if (!run || !count || h_millibits == 0 || h_millibits > 64000u ||
	    alpha_log2 == 0 || alpha_log2 > QRT_HEALTH_ALPHA_LOG2_MAX)
		return QRT_EINVAL;
	/* W p^R <= 2^-(alpha_log2 + 3)  <=>  R H >= 12 + alpha_log2 + 3 */
	num = (uint64_t)(PREDICT_LOG2_WINDOW + alpha_log2 + PREDICT_ALPHA_SHARE) * 1000u;
	*run = (uint32_t)((num + h_millibits - 1u) / h_millibits);
	*count = critbinom(QRT_HEALTH_PREDICT_WINDOW, h_millibits,
			   alpha_log2 + PREDICT_ALPHA_SHARE);
	return 0;
}

const char *qrt_health_predictor_name(unsigned predictor)
{
	static const char *const names[QRT_HEALTH_PREDICTORS] = {
		"successor", "pair successor", "step"
	};
	return predictor < QRT_HEALTH_PREDICTORS ? names[predictor] : NULL;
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
	rc = qrt_health_predict_cutoffs(h_millibits, alpha_log2, &h->pred_run_cutoff,
					&h->pred_count_cutoff);
	if (rc)
		return rc;
	h->h_millibits = h_millibits;
	h->alpha_log2 = alpha_log2;
	h->rct_cutoff = rct;
	h->apt_cutoff = apt;
	h->apt_window = win;
	h->sample_bits = sample_bits;
	h->pred_mask = sample_bits == 64 ? ~(uint64_t)0
					 : (((uint64_t)1 << sample_bits) - 1u);
	/* With an APT cutoff of 2 (claims above about 24.5 bits) the APT
	 * alarms at the first recurrence of a window's first value, so any
	 * value that recurs is an alarm within two windows: the successor
	 * predictors, which need a recurrence to guess right, add nothing
	 * there. Only the step predictor runs, and RDRAND's 64-bit path keeps
	 * its speed. */
	h->pred_step_only = apt <= 2u;
	qrt_health_restart(h);
	return 0;
}

void qrt_health_restart(qrt_health *h)
{
	unsigned k;
	h->rct_count = 0;
	h->apt_count = 0;
	h->apt_index = 0;
	h->rct_last = 0;
	h->apt_first = 0;
	h->pred_index = 0;
	h->pred_prev1 = h->pred_prev2 = 0;
	for (k = 0; k < QRT_HEALTH_PREDICTORS; k++)
		h->pred_run[k] = h->pred_count[k] = 0;
	/* all ones: no sample of fewer than 64 bits equals it, so an empty
	 * entry predicts nothing (for 64-bit samples it is one more guess,
	 * which the false-alarm bound allows: any guess from the past does) */
	memset(h->pred_succ, 0xFF, sizeof h->pred_succ);
	memset(h->pred_pair, 0xFF, sizeof h->pred_pair);
}

#define HASH1 UINT64_C(0x9E3779B97F4A7C15)
#define HASH2 UINT64_C(0xC2B2AE3D27D4EB4F)

/* The predictor test over x[0..n-1]: the index of the first sample that
 * alarms (h->pred_alarm says which predictor and statistic), or n.
 * Table slots: the previous value itself for samples up to 8 bits, else
 * the top 8 bits of a multiplicative hash; the pair slot hashes both
 * previous values. Before two samples have been seen the predictors guess
 * from zeros and empty (all-ones) entries: guesses like any other, which the
 * false-alarm bound allows (it holds for any guess made from the past). The
 * loop is written without branches but the one for an alarm: it runs on
 * every sample of every source (RDRAND's path is timed against the bare
 * instruction in make bench). */
static size_t predict(qrt_health *h, const uint64_t *x, size_t n)
{
	uint64_t p1 = h->pred_prev1, p2 = h->pred_prev2, mask = h->pred_mask;
	uint64_t *succ = h->pred_succ, *pair = h->pred_pair;
	uint32_t r0 = h->pred_run[0], r1 = h->pred_run[1], r2 = h->pred_run[2];
	uint32_t c0 = h->pred_count[0], c1 = h->pred_count[1], c2 = h->pred_count[2];
	uint32_t R = h->pred_run_cutoff, C = h->pred_count_cutoff, idx = h->pred_index;
	int narrow = h->sample_bits <= 8;
	size_t i;
	if (h->pred_step_only) {
		/* wide, high claims: only the step predictor (qrt_health_init) */
		for (i = 0; i < n; i++) {
			uint64_t v = x[i];
			uint32_t h2 = ((2u * p1 - p2) & mask) == v;
			r2 = (r2 + 1u) & (0u - h2);
			c2 += h2;
			p2 = p1;
			p1 = v;
			if ((r2 >= R) | (c2 >= C))
				break;
			if (++idx == QRT_HEALTH_PREDICT_WINDOW) {
				idx = 0;
				c2 = 0;
			}
		}
	} else {
		for (i = 0; i < n; i++) {
			uint64_t v = x[i], hp1 = p1 * HASH1;
			unsigned s1 = narrow ? (unsigned)p1 : (unsigned)(hp1 >> 56);
			unsigned s2 = (unsigned)(((hp1 ^ p2) * HASH2) >> 56);
			uint32_t h0 = succ[s1] == v, h1 = pair[s2] == v;
			uint32_t h2 = ((2u * p1 - p2) & mask) == v;
			r0 = (r0 + 1u) & (0u - h0);
			r1 = (r1 + 1u) & (0u - h1);
			r2 = (r2 + 1u) & (0u - h2);
			c0 += h0;
			c1 += h1;
			c2 += h2;
			succ[s1] = v;
			pair[s2] = v;
			p2 = p1;
			p1 = v;
			if ((r0 >= R) | (r1 >= R) | (r2 >= R) | (c0 >= C) | (c1 >= C) | (c2 >= C))
				break;
			if (++idx == QRT_HEALTH_PREDICT_WINDOW) {
				idx = 0;
				c0 = c1 = c2 = 0;
			}
		}
	}
	h->pred_prev1 = p1;
	h->pred_prev2 = p2;
	h->pred_run[0] = r0;
	h->pred_run[1] = r1;
	h->pred_run[2] = r2;
	h->pred_count[0] = c0;
	h->pred_count[1] = c1;
	h->pred_count[2] = c2;
	h->pred_index = idx;
	if (i < n) {
		unsigned k;
		for (k = 0; k < QRT_HEALTH_PREDICTORS; k++) {
			if (h->pred_run[k] >= R) {
				h->pred_alarm = k;
				break;
			}
			if (h->pred_count[k] >= C) {
				h->pred_alarm = k | QRT_PREDICT_COUNT_FLAG;
				break;
			}
		}
	}
	return i;
}

/* The RCT and the APT over x[0..n-1]: the index of the first sample that
 * alarms (*alarm says which), or n. The state is held in locals: the
 * samples are uint64_t like rct_last and apt_first, so the compiler could
 * not keep the struct's fields in registers across the loop. */
static size_t rct_apt(qrt_health *h, const uint64_t *x, size_t n, int *alarm)
{
	uint64_t last = h->rct_last, first = h->apt_first;
	uint32_t rc = h->rct_count, ac = h->apt_count, ai = h->apt_index;
	uint32_t rcut = h->rct_cutoff, acut = h->apt_cutoff, win = h->apt_window;
	size_t i;
	*alarm = QRT_HEALTH_OK;
	for (i = 0; i < n; i++) {
		uint64_t v = x[i];
		if (rc == 0 || v != last) {
			last = v;
			rc = 1;
		} else if (++rc >= rcut) {
			*alarm = QRT_HEALTH_RCT;
		}
		if (ai == 0) {
			first = v;
			ac = 1;
			ai = 1;
		} else {
			if (v == first && ++ac >= acut && *alarm == QRT_HEALTH_OK)
				*alarm = QRT_HEALTH_APT;
			if (++ai == win)
				ai = 0;
		}
		if (*alarm != QRT_HEALTH_OK)
			break;
	}
	h->rct_last = last;
	h->apt_first = first;
	h->rct_count = rc;
	h->apt_count = ac;
	h->apt_index = ai;
	return i;
}

int qrt_health_feed(qrt_health *h, const uint64_t *samples, size_t n,
		    size_t *consumed)
{
	/* Each test runs over the samples on its own loop; the first alarm
	 * wins, the RCT and APT before the predictor test at the same
	 * sample. After an alarm every state restarts, so it does not matter
	 * that one test may have looked further than the other. */
	int alarm;
	size_t a1, a2, used = n;
	if (!h || (!samples && n))
		return QRT_EINVAL;
	a1 = rct_apt(h, samples, n, &alarm);
	a2 = predict(h, samples, a1 < n ? a1 + 1 : n);
	if (a2 < a1) {
		alarm = QRT_HEALTH_PREDICT;
		used = a2 + 1;
	} else if (alarm != QRT_HEALTH_OK) {
		used = a1 + 1;
	}
	h->samples += used;
	if (consumed)
		*consumed = used;
	if (alarm != QRT_HEALTH_OK) {
		h->alarm = (uint32_t)alarm;
		h->alarm_count++;
		qrt_health_restart(h);
	}
	return alarm;
}

uint32_t qrt_condition_samples(uint32_t h_millibits)
{
	uint64_t num = (uint64_t)QRT_CONDITION_INPUT_BITS * 1000u;
	if (h_millibits == 0)
		return 0;
	return (uint32_t)((num + h_millibits - 1u) / h_millibits);
}
