/* SPDX-License-Identifier: MIT */
/*
 * qrt/optimize.h - discrepancy-optimized point patterns (slides 28-34):
 * Nelder-Mead downhill simplex over the 2N coordinates of an N-point
 * pattern, minimizing its edge (or star) discrepancy, with restarts, until
 * an evaluation or time budget runs out.
 *
 * The core has no clock: a time budget needs a caller-provided clock
 * callback. With an evaluation budget only, a run is deterministic for a
 * given seed. All memory is caller scratch.
 */
#ifndef QRT_OPTIMIZE_H
#define QRT_OPTIMIZE_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The objective. */
enum qrt_opt_metric {
	QRT_OPT_EDGE = 0, /**< qrt_discrepancy_edge_topo(), O(N^2) per evaluation */
	QRT_OPT_STAR = 1  /**< qrt_discrepancy_star2d(), O(N log^2 N) per evaluation */
};

/** Where a run is; passed to the progress callback. */
struct qrt_opt_status {
	uint64_t evals;   /**< objective evaluations so far */
	unsigned restarts; /**< simplex restarts so far */
	double best;      /**< best discrepancy so far */
	double seconds;   /**< elapsed by the clock, 0 without one */
};

/** Parameters of qrt_optimize(). Zero-initialize, then set what you need. */
struct qrt_opt_params {
	size_t n;                   /**< points, 1 .. QRT_OPT_MAX_N */
	enum qrt_opt_metric metric;
	uint64_t max_evals;         /**< evaluation budget; 0: none */
	double max_seconds;         /**< time budget; 0: none (needs clock) */
	/** Monotonic seconds; required when max_seconds > 0, else optional. */
	double (*clock)(void *ctx);
	void *clock_ctx;
	uint64_t seed;              /**< seeds the qrt_mwc used for restarts */
	double step;                /**< initial simplex size; 0: 0.1 */
	/** Starting pattern (2n coordinates in [0,1]); NULL: uniform random. */
	const double *start;
	/** Called after every improvement and every 256 evaluations; optional. */
	void (*progress)(void *ctx, const struct qrt_opt_status *st);
	void *progress_ctx;
};

/** Largest N qrt_optimize() accepts (the simplex has 2N+1 vertices). */
#define QRT_OPT_MAX_N 4096

/** Scratch bytes qrt_optimize() needs; SIZE_MAX for a bad n or metric. */
QRT_API size_t qrt_optimize_scratch_size(size_t n, enum qrt_opt_metric metric);

/**
 * Runs the optimizer until the budget is spent and writes the best pattern
 * found to pts (2n coordinates, interleaved x, y) and its status to *st
 * (may be NULL). Returns 0; QRT_EINVAL for n out of range, no budget, a
 * time budget without a clock, or a bad start pattern; QRT_ENOSPC for
 * short scratch.
 */
QRT_API int qrt_optimize(const struct qrt_opt_params *p, double *pts,
			 void *scratch, size_t scratch_size,
			 struct qrt_opt_status *st);

/* ---- local moves: edge discrepancy at large N ------------------------------ */

/** Where a run of qrt_optimize_local() is; passed to its progress callback. */
struct qrt_opt_local_status {
	uint64_t moves;    /**< moves proposed */
	uint64_t accepted; /**< moves kept */
	uint64_t sweeps;   /**< exact topological sweeps (full re-measurements) */
	double best;       /**< lowest exact edge discrepancy measured so far */
	double current;    /**< the current pattern's edge discrepancy (tracked) */
	double seconds;    /**< elapsed by the clock, 0 without one */
	const double *pts; /**< the current pattern; valid during the callback only */
};

/** Parameters of qrt_optimize_local(). Zero-initialize, then set. */
struct qrt_opt_local_params {
	size_t n;            /**< points, 2 .. QRT_OPT_LOCAL_MAX_N */
	const double *start; /**< required: the starting pattern (2n coordinates in [0,1]) */
	uint64_t max_moves;  /**< proposal budget; 0: none */
	double max_seconds;  /**< time budget; 0: none (needs clock) */
	/** Monotonic seconds; required when max_seconds > 0, else optional. */
	double (*clock)(void *ctx);
	void *clock_ctx;
	uint64_t seed;       /**< seeds the qrt_mwc of the proposals and the jitter */
	double step;         /**< move size in units of 1/sqrt(n), in (0, 4]; 0.5 is usual */
	/** Most lines tracked at once; 0: every line up to n of about 1100,
	 * else 256 n + 4096. Fewer means more exact sweeps. */
	size_t max_lines;
	/** Called after every kept move; optional. */
	void (*progress)(void *ctx, const struct qrt_opt_local_status *st);
	void *progress_ctx;
};

/** Largest N qrt_optimize_local() accepts. */
#define QRT_OPT_LOCAL_MAX_N 65536

/** Scratch bytes qrt_optimize_local() needs for n points and max_lines (as
 * in the parameters): 56 bytes per tracked line, so about 30 MB for 1024
 * points and 60 MB for 4096 by default; SIZE_MAX for n out of range. */
QRT_API size_t qrt_optimize_local_scratch_size(size_t n, size_t max_lines);

/**
 * Lowers the edge discrepancy of the start pattern by moves of one point
 * at a time, until the budget is spent, and writes the best pattern found
 * (as measured by qrt_discrepancy_edge_topo) to pts. It tracks the lines
 * whose value is near the maximum with their counts, updates them with two
 * orientation tests per line and move, counts the lines through the moved
 * point by one angular sort, and re-measures exactly with the topological
 * sweep when its bound on the untracked lines comes close
 * (lib/discrepancy/optimize_local.c). The start is first jittered by at
 * most 2^-36 per coordinate (and kept 2^-30 inside the square) so that no
 * three points or corners are collinear; moves that would make them so
 * are refused. Deterministic for a seed with a move budget only.
 * Returns 0; QRT_EINVAL for a bad n, start, step or budget, a time budget
 * without a clock; QRT_ENOSPC for short scratch.
 */
QRT_API int qrt_optimize_local(const struct qrt_opt_local_params *p, double *pts,
			       void *scratch, size_t scratch_size,
			       struct qrt_opt_local_status *st);

#ifdef __cplusplus
}
#endif

#endif /* QRT_OPTIMIZE_H */
