/* SPDX-License-Identifier: MIT */
/*
 * qrt/stats.h - statistical batteries for entropy sources: the FIPS 140-2
 * block tests (as Debian's rngtest counts them), the statistics of Fourmilab's
 * ent, and the SP 800-90B min-entropy estimators and IID tests.
 *
 * Everything here is portable C99 for hosted and bare-metal builds: no
 * allocation, no I/O, no globals. Streaming counters keep their state in a
 * caller-owned struct; the estimators that need working memory take a
 * caller buffer whose size a *_scratch_size() query returns.
 */
#ifndef QRT_STATS_H
#define QRT_STATS_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ===================================================================== */
/* FIPS 140-2 (2001-10-10 errata) block tests                            */
/* ===================================================================== */

/** Bytes in one FIPS 140-2 block (20,000 bits). */
#define QRT_FIPS_BLOCK_BYTES 2500

/** Result bits: a set bit means the block failed that test. */
#define QRT_FIPS_MONOBIT 0x01u
#define QRT_FIPS_POKER 0x02u
#define QRT_FIPS_RUNS 0x04u
#define QRT_FIPS_LONGRUN 0x08u
#define QRT_FIPS_CONTINUOUS 0x10u
/** Number of tests (the result bits above, in order). */
#define QRT_FIPS_NTESTS 5

/**
 * Flag for qrt_fips_init(): count the way rngtest (rng-tools 5) does. The
 * first 4 bytes of the stream then seed the continuous test without being
 * tested, and runs are judged by qrt_fips_judge_rngtest(), carrying the last
 * bit of each block into the next as rngtest does.
 */
#define QRT_FIPS_RNGTEST 0x1u

/**
 * The raw counts of one block. Bits are taken most significant first in
 * each byte; poker nibbles high then low.
 */
typedef struct qrt_fips_counts {
	uint32_t ones;          /**< number of 1 bits (monobit) */
	uint32_t poker[16];     /**< occurrences of each 4-bit value */
	uint32_t runs[2][6];    /**< runs[b][k-1]: maximal runs of bit b of length k; [5] is 6 or more */
	uint8_t longrun[2];     /**< 1 when a run of bit b of length >= 26 occurs */
	uint8_t first_bit;      /**< the block's first bit */
	uint8_t last_bit;       /**< the block's last bit */
	uint8_t last_run;       /**< length of the final run, capped at 6 */
} qrt_fips_counts;

/**
 * Counts monobit, poker, runs and long runs of one block (bit-parallel; on
 * x86 with POPCNT when the CPU has it, detected on every call: the streaming
 * qrt_fips detects once in qrt_fips_init()). Uses about 5.5 KiB of stack.
 */
QRT_API void qrt_fips_count(const uint8_t *block, qrt_fips_counts *c);

/**
 * The failed-test mask (QRT_FIPS_MONOBIT..QRT_FIPS_LONGRUN) of a counted
 * block, with the bounds of FIPS 140-2 (2001-10-10 errata) that rngtest
 * uses: 9725 < ones < 10275; poker statistic 2.16 < X < 46.17; runs of
 * length 1..5 and 6+ within [2315,2685], [1114,1386], [527,723], [240,384],
 * [103,209], [103,209]; no run of 26 or more.
 */
QRT_API unsigned qrt_fips_judge(const qrt_fips_counts *c);

/**
 * The same with rngtest's bookkeeping, which differs from the standard's
 * definition in three ways (found by feeding rngtest constructed blocks,
 * see tests/stats/): a run that ends inside the block is filed under the
 * colour of the bit that ends it (a run of zeros ended by a one counts as a
 * run of ones), the final run under its own colour; and when the block's
 * first bit differs from prev_bit, the last bit of the previous block (0
 * before the first block), a phantom run is counted: one more run of six or
 * more zeros if the first bit is 1, and one more occurrence of the nibble
 * 15 in the poker test if it is 0 (rngtest writes runs[-1], which is the
 * last poker counter). The intervals are symmetric, so these rarely change
 * a verdict; both rules are exact here.
 */
QRT_API unsigned qrt_fips_judge_rngtest(const qrt_fips_counts *c, unsigned prev_bit);

/**
 * Streaming FIPS 140-2 tester over a byte stream cut into 2500-byte blocks,
 * with the continuous test comparing each 32-bit word with the one before
 * (across blocks too). Read the public counters after qrt_fips_update().
 */
typedef struct qrt_fips {
	unsigned flags;           /**< as given to qrt_fips_init() */
	uint64_t bytes;           /**< bytes received */
	uint64_t blocks;          /**< complete blocks tested */
	uint64_t successes;       /**< blocks that passed every test */
	uint64_t failures;        /**< blocks that failed at least one test */
	uint64_t fail[QRT_FIPS_NTESTS]; /**< blocks failing each test, in bit order */
	/* private */
	uint32_t last32;
	uint32_t have_last;
	uint32_t prev_bit;
	uint32_t kernel;
	uint32_t boot_fill;
	uint32_t fill;
	uint8_t boot[4];
	uint8_t buf[QRT_FIPS_BLOCK_BYTES];
} qrt_fips;

/** Resets f; flags is 0 (the standard) or QRT_FIPS_RNGTEST. */
QRT_API void qrt_fips_init(qrt_fips *f, unsigned flags);

/**
 * Feeds n bytes; tests every block completed. Returns the OR of the failure
 * masks of the blocks completed by this call (0 when none failed). f must
 * not be NULL; (NULL, 0) is an empty buffer (qrt/common.h).
 */
QRT_API unsigned qrt_fips_update(qrt_fips *f, const void *data, size_t n);

/**
 * Tests one block directly (continuous test against the previous word seen
 * by f) and counts it in f. Returns its failure mask. The block must not be
 * split: use this or qrt_fips_update() on one stream, not both. f and block
 * must not be NULL (a value, not a status, is returned: qrt/common.h).
 */
QRT_API unsigned qrt_fips_block(qrt_fips *f, const uint8_t *block);

/** The name of test i (0..QRT_FIPS_NTESTS-1) as rngtest prints it, or NULL. */
QRT_API const char *qrt_fips_test_name(int i);

/* ===================================================================== */
/* ent (Fourmilab, as packaged by Debian)                                */
/* ===================================================================== */

/** Streaming state of the ent statistics over bytes. */
typedef struct qrt_ent {
	uint64_t count[256];     /**< occurrences of each byte value */
	uint64_t total;          /**< bytes seen */
	uint64_t mc_tries;       /**< Monte Carlo points (6-byte groups) */
	uint64_t mc_inside;      /**< points inside the circle */
	uint64_t scc_sum;        /**< sum of products of consecutive bytes */
	uint32_t first, last;    /**< first and last byte (serial correlation wraps) */
	uint32_t mc_fill;
	uint8_t mc_buf[6];
} qrt_ent;

/** What ent prints, computed with ent's own arithmetic. */
typedef struct qrt_ent_result {
	uint64_t samples;      /**< bytes */
	double entropy;        /**< bits per byte */
	int compression;       /**< "optimum compression would reduce ... by N percent" */
	double chisq;          /**< chi-square against the uniform byte distribution */
	double chisq_p;        /**< probability of exceeding chisq (255 degrees of freedom) */
	double mean;           /**< arithmetic mean */
	double pi;             /**< Monte Carlo value of pi */
	double pi_error;       /**< percent error of pi */
	double scc;            /**< serial correlation coefficient */
	int scc_defined;       /**< 0 when every byte is equal (ent prints "undefined") */
} qrt_ent_result;

/** Resets e. */
QRT_API void qrt_ent_init(qrt_ent *e);

/** Feeds n bytes (4 KiB of stack for the partial histograms). */
QRT_API void qrt_ent_update(qrt_ent *e, const void *data, size_t n);

/**
 * Computes the statistics of everything fed so far (e is not changed, so
 * feeding may continue). Returns QRT_ESTATE when no byte was fed, and when
 * fewer than 6 bytes were fed the Monte Carlo value is NaN (ent's 0/0).
 */
QRT_API int qrt_ent_final(const qrt_ent *e, qrt_ent_result *r);

/**
 * Upper tail probability of the chi-square distribution, P(X > x) for df
 * degrees of freedom, by the approximation ent uses (Hill and Pike, ACM
 * algorithm 299, with the normal tail of Adams, ACM algorithm 39): its
 * absolute error is about 1e-7, which is enough for ent's two printed
 * decimals of percent and reproduces them exactly. The value is in [0, 1]
 * (the approximation's sum can pass 1 by about 2e-9, and is then 1);
 * x <= 0 gives 1, x = infinity 0, a NaN x NaN.
 */
QRT_API double qrt_chisq_upper_ent(double x, int df);

/* ===================================================================== */
/* SP 800-90B (January 2018) min-entropy estimators, section 6.3         */
/* ===================================================================== */

/**
 * Estimators run on samples s[0..n-1], each a value below 2^bits
 * (1 <= bits <= 8). The estimators of 6.3.2-6.3.4 are defined for binary
 * samples only (bits == 1; expand wider samples into bits first with
 * qrt_sp90b_expand_bits()). Results are min-entropy per sample.
 */
typedef enum qrt_sp90b_estimator {
	QRT_SP90B_MCV = 0,       /**< 6.3.1 most common value */
	QRT_SP90B_COLLISION,     /**< 6.3.2 collision (binary) */
	QRT_SP90B_MARKOV,        /**< 6.3.3 Markov (binary) */
	QRT_SP90B_COMPRESSION,   /**< 6.3.4 compression (binary) */
	QRT_SP90B_TTUPLE,        /**< 6.3.5 t-tuple */
	QRT_SP90B_LRS,           /**< 6.3.6 longest repeated substring */
	QRT_SP90B_MULTI_MCW,     /**< 6.3.7 multi most common in window prediction */
	QRT_SP90B_LAG,           /**< 6.3.8 lag prediction */
	QRT_SP90B_MULTI_MMC,     /**< 6.3.9 multi Markov model with counting prediction */
	QRT_SP90B_LZ78Y,         /**< 6.3.10 LZ78Y prediction */
	QRT_SP90B_NEST
} qrt_sp90b_estimator;

/** The estimator's name ("MCV", "Collision", ...), or NULL. */
QRT_API const char *qrt_sp90b_name(int est);

/** 1 when the estimator accepts only binary (bits == 1) samples. */
QRT_API int qrt_sp90b_binary_only(int est);

/**
 * Bytes of scratch estimator est needs for n samples of the given width
 * (0 when none). Returns 0 also for invalid arguments; qrt_sp90b_estimate()
 * reports those. For MultiMMC and LZ78Y this is the worst case over all
 * inputs (large for wide samples: LZ78Y may count 16 new pairs per sample);
 * they also accept a smaller buffer (at least 16 KiB) and return QRT_ENOSPC
 * only if the data at hand outgrow it.
 */
QRT_API size_t qrt_sp90b_scratch_size(int est, size_t n, unsigned bits);

/**
 * Runs one estimator; *h gets the min-entropy per sample, in
 * [0, bits]. scratch must be aligned to 8 bytes (QRT_EINVAL otherwise) and
 * at least
 * qrt_sp90b_scratch_size() bytes (it may be NULL when that is 0; MultiMMC
 * and LZ78Y accept less, see there).
 * Errors: QRT_EINVAL (bad est/bits, a sample >= 2^bits, a wide sample given
 * to a binary-only estimator, misaligned scratch), QRT_ENOSPC (scratch too small; checked
 * first), QRT_ERANGE (the estimator is not defined on so few samples: fewer
 * than 2 samples; collision: fewer than 2 collisions; compression: fewer
 * than 6012 bits (1002 blocks of 6); t-tuple and LRS: no value occurs 35
 * times, or LRS's range of lengths u..v is empty; the predictors: fewer
 * than 64 samples).
 */
QRT_API int qrt_sp90b_estimate(int est, const uint8_t *s, size_t n,
			       unsigned bits, void *scratch, size_t scratch_size,
			       double *h);

/**
 * Writes the bits of each sample (most significant of the bits first) to
 * out, one bit per byte: n*bits bytes. Returns QRT_EINVAL for bad bits.
 */
QRT_API int qrt_sp90b_expand_bits(const uint8_t *s, size_t n, unsigned bits,
				  uint8_t *out);

/**
 * The local-performance bound of the predictors (6.3.7 step 6): the P with
 * 0.99 = P(longest run of correct predictions among N < r) by the standard's
 * formula, found by bisection. Exposed for testing.
 */
QRT_API double qrt_sp90b_plocal(uint64_t N, uint64_t r);

/* ===================================================================== */
/* SP 800-90B non-IID assessment, as NIST's ea_non_iid computes it        */
/* ===================================================================== */

/** Every estimator (bit e of a mask selects estimator e). */
#define QRT_SP90B_ALL ((1u << QRT_SP90B_NEST) - 1u)

/** Which estimators an assessment runs, and an optional progress hook. */
typedef struct qrt_sp90b_assess_opts {
	uint32_t original;  /**< on the samples (bit e: estimator e) */
	uint32_t bitstring; /**< on the bitstring of the samples */
	/** Called before each estimator runs (NULL: none). */
	void (*progress)(void *user, int est, int on_bitstring);
	void *user;
} qrt_sp90b_assess_opts;

/**
 * One assessment of n samples of N = bits bits (SP 800-90B 3.1.3 and 6.3, the
 * way NIST's ea_non_iid does it with bits_per_symbol N):
 *  - the samples are mapped onto their alphabet (the k distinct values, in
 *    order), and k is the predictors' bound P >= 1/k;
 *  - k == 1: no entropy (h_assessed 0, nothing run);
 *  - k == 2: the mapped samples are binary and every estimator runs on them
 *    (no bitstring);
 *  - k > 2: H_original is the minimum of the seven non-binary estimators on
 *    the samples, H_bitstring the minimum of all ten on the bits of the
 *    samples (N bits each, most significant first, unmapped), and
 *    h_assessed = min(N, H_original, N * H_bitstring).
 * An estimator not defined on so few samples (QRT_ERANGE, e.g. compression
 * below 6012 bits) is left out, as NIST's tool leaves it out.
 */
typedef struct qrt_sp90b_assessment {
	unsigned bits;        /**< N, bits per sample */
	unsigned alphabet;    /**< k: distinct values among the samples */
	size_t samples;       /**< n */
	int bitstring;        /**< 1 when H_bitstring was computed (k > 2) */
	/**
	 * rc[0][e]: estimator e on the samples, rc[1][e] on the bitstring:
	 * QRT_OK, QRT_ERANGE (not defined on these samples), or 1 (not run).
	 */
	int rc[2][QRT_SP90B_NEST];
	double h[2][QRT_SP90B_NEST]; /**< [0] per sample, [1] per bit */
	double h_original;    /**< min over h[0] (N when none ran) */
	double h_bitstring;   /**< min over h[1], per bit (1 when none ran) */
	double h_assessed;    /**< min(N, h_original, N * h_bitstring) */
	int lowest;           /**< the estimator that gave h_assessed, -1 if none */
	int lowest_bitstring; /**< 1 when that was on the bitstring */
} qrt_sp90b_assessment;

/**
 * Scratch for qrt_sp90b_assess(): the worst case over all inputs (large:
 * the MultiMMC and LZ78Y tables of wide samples). *minimum (if not NULL)
 * gets the least that qrt_sp90b_assess() accepts; between the two, MultiMMC
 * and LZ78Y use what there is and QRT_ENOSPC says when the data outgrew it.
 * 0 for invalid arguments.
 */
QRT_API size_t qrt_sp90b_assess_scratch_size(size_t n, unsigned bits,
					     const qrt_sp90b_assess_opts *opts,
					     size_t *minimum);

/**
 * Assesses s[0..n-1] (each below 2^bits, 1 <= bits <= 8) into *a. opts NULL
 * means every estimator on both. scratch: aligned for uint64_t, at least
 * the minimum of qrt_sp90b_assess_scratch_size(). Returns 0, QRT_EINVAL
 * (bad arguments, a sample >= 2^bits), QRT_ENOSPC (scratch below the
 * minimum, or a MultiMMC/LZ78Y table outgrew it: then rc[][e] says which),
 * QRT_ERANGE (n < 2).
 */
QRT_API int qrt_sp90b_assess(const uint8_t *s, size_t n, unsigned bits,
			     const qrt_sp90b_assess_opts *opts, void *scratch,
			     size_t scratch_size, qrt_sp90b_assessment *a);

/* ===================================================================== */
/* SP 800-90B IID tests, section 5                                       */
/* ===================================================================== */

/** The permutation-test statistics of 5.1 (5.1.11 compression is left out). */
enum {
	QRT_IID_EXCURSION = 0,
	QRT_IID_DIR_RUNS,        /**< number of directional runs */
	QRT_IID_DIR_RUN_LEN,     /**< length of directional runs */
	QRT_IID_INC_DEC,         /**< number of increases and decreases */
	QRT_IID_MEDIAN_RUNS,     /**< number of runs based on the median */
	QRT_IID_MEDIAN_RUN_LEN,  /**< length of runs based on the median */
	QRT_IID_AVG_COLLISION,   /**< average collision */
	QRT_IID_MAX_COLLISION,   /**< maximum collision */
	QRT_IID_PERIODICITY_1, QRT_IID_PERIODICITY_2, QRT_IID_PERIODICITY_8,
	QRT_IID_PERIODICITY_16, QRT_IID_PERIODICITY_32,
	QRT_IID_COVARIANCE_1, QRT_IID_COVARIANCE_2, QRT_IID_COVARIANCE_8,
	QRT_IID_COVARIANCE_16, QRT_IID_COVARIANCE_32,
	QRT_IID_NSTAT
};

/** The name of permutation statistic i, or NULL. */
QRT_API const char *qrt_iid_stat_name(int i);

/**
 * Computes the 18 statistics of s[0..n-1] (n >= 2) into t[QRT_IID_NSTAT].
 * Binary inputs are tested as given (the standard's conversions I and II for
 * binary data are left to the caller). Returns QRT_ERANGE for n < 2.
 */
QRT_API int qrt_iid_statistics(const uint8_t *s, size_t n, double *t);

/** Outcome of the permutation testing of 5.1. */
typedef struct qrt_iid_result {
	uint32_t c0[QRT_IID_NSTAT]; /**< shuffles with a larger statistic */
	uint32_t c1[QRT_IID_NSTAT]; /**< shuffles with an equal statistic */
	uint32_t permutations;
	int rejected;               /**< 1 when some statistic is in a 0.05% tail */
} qrt_iid_result;

/**
 * Permutation testing (5.1): compares the statistics of s with those of
 * `permutations` Fisher-Yates shuffles drawn from the MWC generator seeded
 * with seed. A statistic rejects IID when C0 + C1 <= permutations/2000 or
 * C0 >= permutations - permutations/2000 (5 and 9995 for the standard's
 * 10,000). scratch: n bytes (the shuffled copy).
 */
QRT_API int qrt_iid_permutation(const uint8_t *s, size_t n, uint32_t permutations,
				uint64_t seed, uint8_t *scratch,
				qrt_iid_result *r);

/**
 * The chi-square goodness-of-fit test of 5.2.1 for IID, on samples of the
 * given width: the data is split into 10 parts whose value counts are
 * compared with the counts of the whole (values with expected count < 5 per
 * part are pooled). *stat and *df get the statistic and its degrees of
 * freedom, *p the upper-tail probability; the standard rejects at p < 0.001.
 */
QRT_API int qrt_iid_chisq_fit(const uint8_t *s, size_t n, unsigned bits,
			      double *stat, int *df, double *p);

/**
 * A chi-square independence test in the spirit of 5.2.1: the contingency
 * table of non-overlapping pairs (s[2i], s[2i+1]) against the product of the
 * value frequencies. Values, most frequent first, are grouped into
 * categories of probability at least sqrt(5 / pairs) so that every cell
 * expects 5 pairs or more; df = (categories - 1)^2. The standard bins pairs
 * differently (see docs/stats.md). table: QRT_IID_INDEP_TABLE entries of
 * caller scratch. Outputs as qrt_iid_chisq_fit().
 */
QRT_API int qrt_iid_chisq_independence(const uint8_t *s, size_t n, unsigned bits,
				       uint32_t *table, double *stat, int *df,
				       double *p);

/** Entries of the table qrt_iid_chisq_independence() needs (257 x 257). */
#define QRT_IID_INDEP_TABLE (257 * 257)

/**
 * P(X > x) for chi-square with df degrees of freedom: the regularized upper
 * incomplete gamma Q(df/2, x/2) by its series or continued fraction (with
 * the prefactor in a form that does not cancel at large df), and Temme's
 * uniform expansion for df > 2e8. Relative error below 1e-12 against SciPy's
 * chi2.sf on the grid of tests/scipy/stats_vectors.py (df from 0.5 to 1e12,
 * x from the smallest subnormal to infinity). x <= 0 gives 1, x = infinity 0;
 * df <= 0, a NaN df or a NaN x give NaN.
 */
QRT_API double qrt_chisq_upper(double x, double df);

#ifdef __cplusplus
}
#endif

#endif /* QRT_STATS_H */
