/* SPDX-License-Identifier: MIT */
/*
 * qrt/health.h - SP 800-90B section 4.4 continuous health tests.
 *
 * Both tests are driven by the source's claimed min-entropy per sample H
 * (in thousandths of a bit, so claims like 0.5 bit are exact) and a false
 * alarm probability alpha = 2^-alpha_log2 (default 2^-30):
 *
 *  - Repetition count test (4.4.1): alarm when one value repeats C times in
 *    a row, C = 1 + ceil(alpha_log2 / H).
 *  - Adaptive proportion test (4.4.2): the first sample of each window of W
 *    samples (W = 1024, or 512 for 1-bit samples) is counted with its
 *    repeats in the window; alarm when the count reaches
 *    C = 1 + CRITBINOM(W, 2^-H, 1 - alpha), i.e. the smallest C with
 *    P(Binomial(W, 2^-H) >= C) <= alpha, clamped to 2..W (the count
 *    includes the first sample, so C = 1 would always alarm; C = W + 1
 *    would never). The binomial tail is computed in
 *    double precision without libm (tests/scipy/health_cutoffs.py checks
 *    the table against scipy.stats.binom.isf and .ppf).
 *
 *  - Predictor test (a developer-defined test, SP 800-90B 4.5): three
 *    online predictors guess each sample from the ones before it:
 *    "successor" (the value that last followed the previous sample),
 *    "pair successor" (the value that last followed the previous two) and
 *    "step" (the previous sample plus the last difference, modulo
 *    2^sample_bits). Together they see what the RCT and the APT cannot: a
 *    counter (any step), an alternation, a short period (any period with
 *    distinct values up to the table size, 256, and pairs for repeated
 *    values). Alarm when one predictor is right R times in a row, or C
 *    times within a window of W = QRT_HEALTH_PREDICT_WINDOW = 4096
 *    samples (the count restarts every W samples; runs go on).
 *    If every sample, given all earlier ones, takes no value with
 *    probability above p = 2^-H (what the claim H says), each prediction
 *    is right with probability at most p whatever the past, so in a window
 *    a run of R somewhere has probability at most W p^R, and the count is
 *    at most Binomial(W, p). Each of the six statistics (run and count of
 *    three predictors) gets alpha/8:
 *      R = ceil((log2 W + alpha_log2 + 3) / H) = ceil((15 + alpha_log2) / H),
 *      C = the smallest c with P(Binomial(W, p) >= c) <= 2^-(alpha_log2+3)
 *          (W + 1, never, when even c = W is more likely),
 *    so the test's false alarm rate is at most 6/8 alpha per window.
 *    Where the APT cutoff is 2 (claims above about 24.5 bits: RDRAND,
 *    RDSEED), any recurring value is already an APT alarm within two
 *    windows, so only the step predictor runs there.
 *    tests/scipy/health_cutoffs.py recomputes R exactly and C with SciPy.
 *
 * The start-up test feeds QRT_HEALTH_STARTUP_SAMPLES samples (one full APT
 * window) through all three tests before any sample is used; those samples
 * are discarded. Intermittent versus permanent (the policy qrt_source applies):
 * an alarm during the start-up test is permanent; an alarm in normal
 * operation is intermittent and re-arms the start-up test, so a second alarm
 * within the next 1024 samples, or a stuck source, becomes permanent.
 *
 * The conditioning rule (SP 800-90B 3.1.5): SHA-256 is a vetted conditioning
 * function with n_out = nw = 256; its output is credited as full entropy only
 * when the input carries at least n_out + 64 = QRT_CONDITION_INPUT_BITS bits
 * of claimed min-entropy (the full-entropy margin of SP 800-90C), so each
 * 32-byte block consumes ceil(320 * 1000 / h_millibits) raw samples.
 */
#ifndef QRT_HEALTH_H
#define QRT_HEALTH_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Default false-alarm rate exponent: alpha = 2^-30. */
#define QRT_HEALTH_ALPHA_LOG2_DEFAULT 30u
/** Largest supported alpha exponent (alpha = 2^-60). */
#define QRT_HEALTH_ALPHA_LOG2_MAX 60u
/** APT window for non-binary samples. */
#define QRT_HEALTH_APT_WINDOW 1024u
/** APT window for binary (1-bit) samples. */
#define QRT_HEALTH_APT_WINDOW_BINARY 512u
/** Samples in the start-up test. */
#define QRT_HEALTH_STARTUP_SAMPLES 1024u
/** Predictor test: window of its count statistic (log2 W = 12). */
#define QRT_HEALTH_PREDICT_WINDOW 4096u
/** Predictor test: entries of each successor table. */
#define QRT_HEALTH_PREDICT_TABLE 256u
/** Predictor test: its predictors (enum qrt_health_predictor). */
#define QRT_HEALTH_PREDICTORS 3u

/** Claimed input entropy per 256-bit conditioned output block. */
#define QRT_CONDITION_INPUT_BITS 320u
/** Bytes per conditioned output block (SHA-256). */
#define QRT_CONDITION_BLOCK 32u

/** Health test outcomes of qrt_health_feed(). */
enum qrt_health_alarm {
	QRT_HEALTH_OK = 0,
	QRT_HEALTH_RCT = 1, /**< repetition count test alarmed */
	QRT_HEALTH_APT = 2, /**< adaptive proportion test alarmed */
	QRT_HEALTH_PREDICT = 3 /**< predictor test alarmed (see pred_alarm) */
};

/** The predictors of the predictor test. */
enum qrt_health_predictor {
	QRT_PREDICT_SUCCESSOR = 0, /**< the value that last followed the previous one */
	QRT_PREDICT_PAIR = 1,      /**< ... that last followed the previous two */
	QRT_PREDICT_STEP = 2       /**< previous + (previous - the one before) */
};
/** qrt_health.pred_alarm: predictor | this flag when the count (not the
 * run) reached its cutoff. */
#define QRT_PREDICT_COUNT_FLAG 0x10u

/** Health test state of one source. Set up with qrt_health_init(). */
typedef struct qrt_health {
	uint32_t h_millibits;
	uint32_t alpha_log2;
	uint32_t rct_cutoff;
	uint32_t apt_cutoff;
	uint32_t apt_window;
	uint32_t rct_count;  /**< length of the current run (0: no sample yet) */
	uint32_t apt_count;  /**< occurrences of apt_first in this window */
	uint32_t apt_index;  /**< samples seen in this window (0: new window) */
	uint64_t rct_last;
	uint64_t apt_first;
	uint64_t samples;    /**< samples tested since init */
	uint32_t alarm;      /**< enum qrt_health_alarm of the last alarm */
	uint32_t alarm_count;
	/* predictor test */
	uint32_t sample_bits;
	uint32_t pred_run_cutoff;   /**< R: correct predictions in a row */
	uint32_t pred_count_cutoff; /**< C: correct predictions in a window (W + 1: never) */
	uint32_t pred_alarm;        /**< predictor of the last predictor alarm (| QRT_PREDICT_COUNT_FLAG) */
	uint32_t pred_step_only;    /**< 1: only the step predictor (APT cutoff 2) */
	uint32_t pred_index;        /**< samples in this window */
	uint32_t pred_run[QRT_HEALTH_PREDICTORS];
	uint32_t pred_count[QRT_HEALTH_PREDICTORS];
	uint64_t pred_prev1, pred_prev2, pred_mask;
	uint64_t pred_succ[QRT_HEALTH_PREDICT_TABLE];  /**< successor table */
	uint64_t pred_pair[QRT_HEALTH_PREDICT_TABLE];  /**< pair successor table */
} qrt_health;

/**
 * RCT cutoff C = 1 + ceil(alpha_log2 * 1000 / h_millibits). Returns
 * QRT_EINVAL for h_millibits == 0 or alpha_log2 outside
 * 1..QRT_HEALTH_ALPHA_LOG2_MAX.
 */
QRT_API int qrt_health_rct_cutoff(uint32_t h_millibits, unsigned alpha_log2,
				  uint32_t *cutoff);

/**
 * APT cutoff for window W: the smallest C with
 * P(Binomial(W, 2^-H) >= C) <= 2^-alpha_log2, where H = h_millibits/1000.
 * W must be 2..4096; h_millibits 1..64000. The result is clamped to
 * 2..W: for large H the formula gives 1, and C = 2 (one repeat of the
 * first sample) is used; for tiny H even C = W is too likely and C = W is
 * used (the test then alarms only on a constant window).
 */
QRT_API int qrt_health_apt_cutoff(uint32_t window, uint32_t h_millibits,
				  unsigned alpha_log2, uint32_t *cutoff);

/**
 * The predictor test's cutoffs (see above): *run = R =
 * ceil(1000 (15 + alpha_log2) / h_millibits), *count = C for W = 4096 at
 * 2^-(alpha_log2 + 3), or 4097 when no count can alarm. h_millibits
 * 1..64000, alpha_log2 1..QRT_HEALTH_ALPHA_LOG2_MAX.
 */
QRT_API int qrt_health_predict_cutoffs(uint32_t h_millibits, unsigned alpha_log2,
				       uint32_t *run, uint32_t *count);

/** The name of a predictor ("successor", "pair successor", "step"), or NULL. */
QRT_API const char *qrt_health_predictor_name(unsigned predictor);

/**
 * 2^-x for x = millibits / 1000 (0 <= millibits <= 64000) in portable
 * double arithmetic (no libm); relative error below 1e-15.
 */
QRT_API double qrt_health_exp2_neg_milli(uint32_t millibits);

/**
 * Sets up h for samples of sample_bits bits (the APT window is 512 when
 * sample_bits == 1) claiming h_millibits per sample. h_millibits must be
 * 1 .. 1000 * sample_bits; alpha_log2 0 means the default.
 */
QRT_API int qrt_health_init(qrt_health *h, uint32_t sample_bits,
			    uint32_t h_millibits, unsigned alpha_log2);

/** Forgets the runs and the window (after an alarm), keeping the cutoffs. */
QRT_API void qrt_health_restart(qrt_health *h);

/**
 * Feeds n samples in order. Returns QRT_HEALTH_OK, or the alarm of the first
 * sample that fails (QRT_HEALTH_RCT, QRT_HEALTH_APT or QRT_HEALTH_PREDICT, in
 * that order when one sample sets off several); then *consumed (if
 * non-NULL) is the count up to and including that sample, and the test state
 * is restarted. The caller decides what the alarm means (see qrt_source).
 */
QRT_API int qrt_health_feed(qrt_health *h, const uint64_t *samples, size_t n,
			    size_t *consumed);

/**
 * Raw samples per conditioned 32-byte block for a claim:
 * ceil(QRT_CONDITION_INPUT_BITS * 1000 / h_millibits); 0 for h_millibits 0.
 */
QRT_API uint32_t qrt_condition_samples(uint32_t h_millibits);

#ifdef __cplusplus
}
#endif

#endif /* QRT_HEALTH_H */
