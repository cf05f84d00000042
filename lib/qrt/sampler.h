/* SPDX-License-Identifier: MIT */
/*
 * qrt/sampler.h - the renderer sampler: one object that answers "sample i
 * of pixel (x, y), for this effect" for every effect a renderer simulates.
 *
 * Three parts, all caller-owned, no allocation, no globals:
 *
 *  1. A dimension plan (qrt_plan). The renderer declares the effects it
 *     simulates, each with a name and a size (1 or 2 dimensions):
 *       pixel:2 time:1 lens:2 light0:2 bsdf0:2 rr0:1 light1:2 ...
 *     The plan orders them most important first and gives each its
 *     dimensions in that order; undeclared effects get none and cost
 *     nothing. It parses and prints that one-line form.
 *
 *  2. A sampler (qrt_sampler): technique + plan + samples per pixel +
 *     explicit 64-bit seed and frame (or pass) number. qrt_sampler_init()
 *     builds every per-seed table once (into caller scratch where a
 *     technique needs one, see qrt_sampler_scratch_size()); afterwards the
 *     sampler is read-only, so any number of threads share one.
 *
 *  3. Per-sample state (qrt_sample, a few dozen bytes on the caller's
 *     stack): qrt_sampler_start(sampler, &st, x, y, i), then
 *     qrt_sampler_get1d(&st, effect) / qrt_sampler_get2d(&st, effect, uv).
 *
 * Contracts (every technique):
 *  - Index-addressable: the value of (pixel, sample i, effect) is a pure
 *    function of the sampler's parameters and those three; it never depends
 *    on what was computed before, on call order, thread count, tile order,
 *    the image size or a crop window. A region re-render matches the full
 *    frame bit for bit. Gets may be made in any order, any number of times.
 *  - Precision: every value is u / 2^32 for an integer u in [0, 2^32 - 1],
 *    so it lies in [0, 1 - 2^-32], never 1.0, and the double is exact. The
 *    _u32 call returns u itself. (To get a float, use (u >> 8) * 0x1p-24f,
 *    which stays below 1; (float)value may round up to 1.0f.)
 *  - Seeds: (seed, frame) select independent randomizations; a different
 *    frame or pass number gives an independent estimate of the same kind,
 *    so passes average correctly. Same (seed, frame), same values, on every
 *    platform (integer arithmetic only).
 *  - Limits: pixel coordinates are any 32-bit values (a renderer with signed
 *    coordinates may cast them); sample indices 0 <= i < spp with spp up to
 *    QRT_SAMPLER_MAX_SPP (2^32), so i = 2^32 - 1 is valid; techniques with
 *    tables or grids restrict spp further (qrt_technique_check_spp()).
 *  - Padded techniques (qrt_technique_padded() = 1): an effect's values
 *    depend on its name, not on its position in the plan, so adding or
 *    removing other effects leaves them unchanged bit for bit, and the
 *    samples of different effects are paired by independent shuffles (no
 *    correlation between effects). The others (halton and the qs-* maps)
 *    give each dimension the next prime base in plan order, so their values
 *    move when an earlier effect is added.
 *  - A 2D effect is always one stratified pair (never the halves of two
 *    unrelated groups).
 */
#ifndef QRT_SAMPLER_H
#define QRT_SAMPLER_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the dimension plan ---------------------------------------------------- */

/** Most effects in one plan. */
#define QRT_PLAN_MAX_EFFECTS 64
/** Most dimensions in one plan (every effect of size 2). */
#define QRT_PLAN_MAX_DIMS (2 * QRT_PLAN_MAX_EFFECTS)
/** Longest effect name in characters (the terminating NUL not counted). */
#define QRT_EFFECT_NAME_MAX 15
/** Largest vertex number in an effect name (light999999). */
#define QRT_EFFECT_MAX_VERTEX 999999u
/** A buffer of this many bytes always holds qrt_plan_format()'s text (name,
 *  ':', size and a space or the final NUL per effect). */
#define QRT_PLAN_TEXT_MAX (QRT_PLAN_MAX_EFFECTS * (QRT_EFFECT_NAME_MAX + 3))

/**
 * A plan. Opaque: fill it with qrt_plan_init() and qrt_plan_add() or
 * qrt_plan_parse(); read it only through the functions below. Plain data
 * (no pointers): it may be copied with memcpy or assignment.
 *
 * Effect names: 1 to QRT_EFFECT_NAME_MAX characters from [a-z0-9_], the
 * first a letter. A name may end in a vertex number (decimal, no leading
 * zero, at most QRT_EFFECT_MAX_VERTEX): "light0", "bsdf12". Known names:
 *
 *   pixel  size 2  position in the pixel, [0,1)^2 relative to its corner
 *   time   size 1  time in the shutter interval
 *   lens   size 2  position on the lens
 *   lightK size 2  the light sample at path vertex K (K = 0: first hit)
 *   bsdfK  size 2  the BSDF direction sample at vertex K
 *   rrK    size 1  the Russian-roulette decision at vertex K
 *
 * A known name must have its size; pixel, time and lens take no number,
 * light, bsdf and rr need one. Any other name is a caller extra of size 1
 * or 2 ("wavelength:1", "lightsel0:1", "lobe3:1").
 *
 * Plan order (most important first): pixel, time, lens; then for each
 * vertex K = 0, 1, 2, ...: lightK, bsdfK, rrK, then the extras numbered K
 * in the order they were added; last the extras without a number, in the
 * order added. Dimensions are assigned in plan order from 0.
 */
typedef struct qrt_plan {
	unsigned count;                  /**< effects declared */
	unsigned dims;                   /**< total dimensions */
	struct qrt_plan_effect {
		char name[QRT_EFFECT_NAME_MAX + 1];
		uint8_t size;            /**< 1 or 2 */
		uint8_t group;           /**< ordering class (internal) */
		uint16_t dim;            /**< first dimension, in plan order */
		uint32_t vertex;         /**< the name's number (internal) */
		uint32_t rank;           /**< order within its class (internal) */
		uint32_t seq;            /**< declaration order (internal) */
	} effect[QRT_PLAN_MAX_EFFECTS];  /**< indexed by effect handle */
	uint8_t order[QRT_PLAN_MAX_EFFECTS]; /**< handles in plan order */
} qrt_plan;

/** Makes p the empty plan. Returns QRT_EINVAL for p = NULL. */
QRT_API int qrt_plan_init(qrt_plan *p);

/**
 * Declares an effect. Returns its handle, a small integer >= 0 (the
 * declaration index: 0 for the first effect added, 1 for the next, ...),
 * which stays valid however many effects are added later; or
 * \returns QRT_EINVAL  p or name NULL, a malformed name, a size other than 1
 *                      or 2, the wrong size for a known name, or a name
 *                      already in the plan (the plan is unchanged)
 * \returns QRT_ENOSPC  the plan already has QRT_PLAN_MAX_EFFECTS effects
 */
QRT_API int qrt_plan_add(qrt_plan *p, const char *name, unsigned size);

/**
 * Parses the one-line form: effects separated by spaces or tabs, each
 * NAME:SIZE, or NAME alone for a known name (its size implied). The result
 * replaces *p. The empty string is the empty plan. On error *p is the
 * empty plan and *err_at (when not NULL) gets the byte offset in text of
 * the effect that failed.
 * \returns 0 or the first qrt_plan_add() error; QRT_EINVAL also for a
 *          malformed SIZE or text = NULL
 */
QRT_API int qrt_plan_parse(qrt_plan *p, const char *text, size_t *err_at);

/**
 * Writes the plan in plan order, "pixel:2 time:1 lens:2" (single spaces,
 * no trailing space, NUL-terminated; the empty plan is ""), which
 * qrt_plan_parse() reads back to an equal plan. Returns the length written
 * (without the NUL), or QRT_ENOSPC when size bytes are too few (buf then
 * holds ""), QRT_EINVAL for NULL arguments. QRT_PLAN_TEXT_MAX always fits.
 */
QRT_API int qrt_plan_format(const qrt_plan *p, char *buf, size_t size);

/** The handle of the effect called name, or QRT_EINVAL when there is none. */
QRT_API int qrt_plan_find(const qrt_plan *p, const char *name);

/** Number of effects (0 for p = NULL). */
QRT_API unsigned qrt_plan_count(const qrt_plan *p);

/** Total dimensions (0 for p = NULL). */
QRT_API unsigned qrt_plan_dims(const qrt_plan *p);

/** The handle at position rank of plan order, or QRT_EINVAL (rank >= count). */
QRT_API int qrt_plan_at(const qrt_plan *p, unsigned rank);

/** The name of an effect, or NULL for a bad handle. */
QRT_API const char *qrt_plan_name(const qrt_plan *p, int effect);

/** The size of an effect (1 or 2), or QRT_EINVAL for a bad handle. */
QRT_API int qrt_plan_size(const qrt_plan *p, int effect);

/** The first dimension of an effect in plan order, or QRT_EINVAL. */
QRT_API int qrt_plan_dim(const qrt_plan *p, int effect);

/* ---- techniques -------------------------------------------------------------- */

/**
 * The techniques, by the names the API, the qrt CLI and the tracer share.
 */
enum qrt_technique {
	/** "independent": every value from MWC (qrt/mwc.h) seeded by a hash of
	 *  (seed, frame, pixel, sample index, effect name). Padded. */
	QRT_TECH_INDEPENDENT = 0,
	/** "stratified": jittered; a 1D effect in spp strata, a 2D effect on an
	 *  nx x ny grid (nx the largest divisor of spp <= sqrt(spp)), the
	 *  strata shuffled per (pixel, effect). Padded. */
	QRT_TECH_STRATIFIED = 1,
	/** "halton": dimension d of the plan is the radical inverse in base
	 *  qrt_prime(d) of h = start(pixel) + i, the start a hash of (seed,
	 *  frame, pixel) below 2^31 (a random start per pixel: any run of
	 *  2^a 3^b consecutive indices is stratified on the 2^a x 3^b grid), its
	 *  digits scrambled by per-digit permutations built once per seed (as
	 *  pbrt-v4's DigitPermutation). Not padded. Needs scratch. */
	QRT_TECH_HALTON = 2,
	/** "sobol": Owen-scrambled Sobol' in a global Morton order of the pixels:
	 *  each effect uses Sobol' dimensions 0 and 1 at index
	 *  scramble_e(Morton(x, y) * 2^L + i), 2^L >= spp, where scramble_e is a
	 *  nested (Owen) scramble of the index bits keyed by the effect, and the
	 *  values are Owen-scrambled by a fast hash (Burley 2020). Every pixel's
	 *  samples of an effect, and every power-of-two prefix of them, form a
	 *  (0,m,2)-net; neighbouring pixels share nets (pbrt-v4's ZSobolSampler
	 *  idea), but over all 2^32 x 2^32 pixels, so nothing depends on the
	 *  image size. Padded. */
	QRT_TECH_SOBOL = 3,
	/** "pmj02": one PMJ02 set of 2^ceil(log2 spp) points built once per seed
	 *  (qrt_pmj02), each (pixel, effect) taking a random digital shift (xor,
	 *  which keeps the (0,m,2)-net and grid strata) and its own order of the
	 *  points within each octave [2^(k-1), 2^k) of sample indices, so every
	 *  power-of-two prefix of a pixel's samples is a (0,m,2)-net. spp <= 2^16;
	 *  building the set costs O(P^2) (about 7 s for 2^16 points). Padded.
	 *  Needs scratch. */
	QRT_TECH_PMJ02 = 4,
	/** "cmj": Kensler's correlated multi-jittered pattern on the stratified
	 *  grid, seeded per (pixel, effect), samples in a shuffled order; 1D
	 *  effects as stratified. Padded. */
	QRT_TECH_CMJ = 5,
	/** "qs-hilbert", "qs-morton", "qs-gray", "qs-xor": the talk's
	 *  quasi-spectral sampler (qrt/qs.h): the pixel effect is jittered in the
	 *  cell the spatial map gives sample i on the 2^m x 2^m grid (spp = 4^m);
	 *  every other dimension, in plan order, is phi_b(i) for the next prime
	 *  base b = 2, 3, 5, ..., Cranley-Patterson-shifted per pixel. Not
	 *  padded. */
	QRT_TECH_QS_HILBERT = 6,
	QRT_TECH_QS_MORTON = 7,
	QRT_TECH_QS_GRAY = 8,
	QRT_TECH_QS_XOR = 9,
	/** "optimized": the shipped edge-discrepancy-optimized patterns
	 *  (qrt/optimized.h; spp = 4, 8, 16, 64 or 256) for 2D effects, with a
	 *  per-(pixel, effect) toroidal shift and shuffled order; 1D effects as
	 *  stratified. Padded. */
	QRT_TECH_OPTIMIZED = 10
};
/** Number of techniques (the enum values are 0 .. QRT_TECH_COUNT-1). */
#define QRT_TECH_COUNT 11

/** The technique's name ("independent", "qs-hilbert", ...), NULL if unknown. */
QRT_API const char *qrt_technique_name(int technique);

/** The technique called name, or QRT_EINVAL for an unknown name. */
QRT_API int qrt_technique_from_name(const char *name);

/** 1 when the technique is padded (see the top of this header), 0 when not,
 *  QRT_EINVAL for an unknown technique. */
QRT_API int qrt_technique_padded(int technique);

/** Largest samples per pixel of any technique (sample indices are 32-bit). */
#define QRT_SAMPLER_MAX_SPP (UINT64_C(1) << 32)
/** Largest samples per pixel of pmj02 (its table). */
#define QRT_SAMPLER_PMJ02_MAX_SPP (UINT32_C(1) << 16)

/**
 * Whether the technique accepts spp samples per pixel: 0, or QRT_EINVAL for
 * an unknown technique or spp = 0, QRT_ERANGE for an spp the technique
 * cannot do (above QRT_SAMPLER_MAX_SPP; pmj02 above 2^16; qs-* not a power
 * of 4; optimized not a shipped size).
 */
QRT_API int qrt_technique_check_spp(int technique, uint64_t spp);

/* ---- the sampler ------------------------------------------------------------- */

/** What qrt_sampler_init() builds a sampler for. */
typedef struct qrt_sampler_params {
	int technique;  /**< enum qrt_technique */
	uint64_t spp;   /**< samples per pixel, 1 .. QRT_SAMPLER_MAX_SPP */
	uint64_t seed;  /**< any value */
	uint32_t frame; /**< frame or pass number; any value */
} qrt_sampler_params;

/**
 * A sampler. Opaque: built by qrt_sampler_init() and read-only afterwards
 * (every call takes it const), so threads share one. It holds a copy of the
 * plan (qrt_sampler_plan()) and a pointer into the caller's scratch, which
 * must stay untouched while the sampler is in use. About 3 KB.
 */
typedef struct qrt_sampler {
	qrt_plan plan;
	int technique;
	uint64_t spp;
	uint64_t seed;
	uint32_t frame;
	/* the rest is internal */
	uint64_t key;              /* hash of (seed, frame) */
	unsigned log2spp;          /* ceil(log2 spp) */
	uint32_t nx, ny;           /* 2D grid (stratified, cmj) */
	unsigned log2nx, log2ny;   /* their log2 when powers of two */
	uint64_t recip;            /* division constant for nx */
	int pixel;                 /* handle of the pixel effect, or -1 */
	const void *table;         /* optimized pattern, or tables in scratch */
	uint64_t ekey[QRT_PLAN_MAX_EFFECTS];   /* per-effect keys, by handle */
	uint32_t eaux[QRT_PLAN_MAX_DIMS];      /* per-dimension data */
} qrt_sampler;

/**
 * Bytes of scratch qrt_sampler_init() needs for this plan and parameters,
 * written to *bytes (0 for the techniques that need none: all but halton
 * and pmj02). Errors as qrt_sampler_init() for the plan and parameters.
 */
QRT_API int qrt_sampler_scratch_size(const qrt_plan *plan, const qrt_sampler_params *p,
				     size_t *bytes);

/**
 * Builds a sampler: copies the plan, checks the parameters and computes the
 * per-seed tables (halton: digit permutations for the plan's bases; pmj02:
 * the point set). scratch may be NULL when the size query gave 0.
 * \returns 0
 * \returns QRT_EINVAL  a NULL argument, an unknown technique, spp = 0, a
 *                      plan with more dimensions than the technique has
 *                      (halton, qs-*: QRT_RADICAL_NPRIMES bases)
 * \returns QRT_ERANGE  spp not accepted (qrt_technique_check_spp())
 * \returns QRT_ENOSPC  scratch smaller than qrt_sampler_scratch_size()
 */
QRT_API int qrt_sampler_init(qrt_sampler *s, const qrt_plan *plan,
			     const qrt_sampler_params *p, void *scratch,
			     size_t scratch_bytes);

/** The sampler's copy of its plan (handles are the same as in the plan it
 *  was built from). */
QRT_API const qrt_plan *qrt_sampler_plan(const qrt_sampler *s);

/* ---- one sample ---------------------------------------------------------------- */

/**
 * The state of one pixel sample. Opaque; small (48 bytes on 64-bit
 * targets), on the caller's stack or by value; valid while its sampler is.
 * Filled by qrt_sampler_start().
 */
typedef struct qrt_sample {
	const qrt_sampler *s;
	uint32_t x, y;   /* pixel */
	uint32_t index;  /* sample index */
	uint64_t pkey;   /* hash of (sampler key, pixel) */
	uint64_t a, b;   /* technique data (internal) */
} qrt_sample;

/**
 * Starts sample `index` of pixel (x, y). Costs a few hashes at most; every
 * get after it is independent of the others.
 * \returns 0
 * \returns QRT_EINVAL  s or st NULL
 * \returns QRT_ERANGE  index >= spp
 */
QRT_API int qrt_sampler_start(const qrt_sampler *s, qrt_sample *st, uint32_t x,
			      uint32_t y, uint32_t index);

/**
 * The raw values of an effect: out[0] (and out[1] for a 2D effect) get
 * 32-bit fractions u (the value is u / 2^32). Returns the effect's size (1
 * or 2), or QRT_EINVAL for st or out NULL, a state with no sampler (zeroed,
 * never started), or a handle not in the sampler's plan (out untouched).
 */
QRT_API int qrt_sampler_get_u32(const qrt_sample *st, int effect, uint32_t out[2]);

/**
 * A 1D effect's value in [0, 1), exactly u / 2^32. NaN when the handle is
 * not a 1D effect of the plan (see qrt_sampler_get_u32()).
 */
QRT_API double qrt_sampler_get1d(const qrt_sample *st, int effect);

/**
 * A 2D effect's values in [0, 1)^2, out[k] = u_k / 2^32 exactly.
 * \returns 0
 * \returns QRT_EINVAL  not a 2D effect of the plan (out gets NaN, NaN)
 */
QRT_API int qrt_sampler_get2d(const qrt_sample *st, int effect, double out[2]);

#ifdef __cplusplus
}
#endif

#endif /* QRT_SAMPLER_H */
