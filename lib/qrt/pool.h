/* SPDX-License-Identifier: MIT */
/*
 * qrt/pool.h - combines the healthy entropy sources into a seed.
 *
 * A pool holds pointers to caller-opened sources. Each pool block is
 * SHA-256 over, for every source that delivers, its name and one
 * 32-byte conditioned (full-entropy) block from it.
 *
 * What the pool guarantees: every 32-byte block it writes includes a
 * full-entropy block (320 bits of claimed min-entropy, conditioned) from
 * each of at least min_sources sources (qrt_pool_set_min(), default 1) that
 * passed their health tests for that block; a source that fails is left
 * out, and never replaced by anything weaker. Fewer than min_sources: the
 * read fails with QRT_ENODEV and nothing is written. A source that leaves
 * (fails, or a failed one delivers again) is never silent:
 * contributed_mask and status[] say who fed the last block and why the
 * others did not, and qrt_pool_changes() returns each departure and each
 * return once, a source that left and came back within one read both.
 */
#ifndef QRT_POOL_H
#define QRT_POOL_H

#include "qrt/common.h"
#include "qrt/mwc.h"
#include "qrt/source.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most sources in one pool. */
#define QRT_POOL_MAX 16u

/** A pool of opened sources (the sources stay owned by the caller). */
typedef struct qrt_pool {
	qrt_source *src[QRT_POOL_MAX];
	int status[QRT_POOL_MAX];   /**< last result of each source */
	uint32_t n;
	uint32_t contributed_mask;  /**< bit i: src[i] fed the last block */
	uint32_t min_sources;       /**< blocks need at least this many (>= 1) */
	uint32_t left_mask;         /**< sources that stopped delivering, not yet reported */
	uint32_t back_mask;         /**< sources that delivered again, not yet reported */
	int left_status[QRT_POOL_MAX]; /**< the error of each source's last departure */
	uint32_t delivering_mask;   /**< sources that delivered their last block
				       (set for a source when it is added) */
} qrt_pool;

/** Empties the pool; min_sources = 1. */
QRT_API void qrt_pool_init(qrt_pool *p);

/**
 * Sets the least number of sources each block must include (1 ..
 * QRT_POOL_MAX). Returns QRT_EINVAL outside that range (p unchanged).
 */
QRT_API int qrt_pool_set_min(qrt_pool *p, uint32_t min_sources);

/**
 * What changed since the last call, and clears it: bit i of *left (if not
 * NULL) when src[i] failed to deliver a block after delivering, with
 * left_status[i] the error of its last departure and qrt_source_reason()
 * its text; bit i of *back when it delivered again after failing. A source
 * that left and came back since the last call (one read can span many
 * blocks) is in both; contributed_mask says where it is now. Returns
 * *left | *back; 0 (and both 0) for NULL p.
 */
QRT_API uint32_t qrt_pool_changes(qrt_pool *p, uint32_t *left, uint32_t *back);

/**
 * Adds an opened source. Returns QRT_ENOSPC when the pool is full,
 * QRT_EINVAL for NULL or a closed source.
 */
QRT_API int qrt_pool_add(qrt_pool *p, qrt_source *s);

/**
 * Writes len bytes of pool output. Returns 0, QRT_ENODEV when fewer than
 * min_sources sources delivered (out zeroed), QRT_EINVAL for an empty pool.
 */
QRT_API int qrt_pool_read(qrt_pool *p, uint8_t *out, size_t len);

/**
 * Seeds g from 8 pool bytes with qrt_mwc_seed64() and wipes them. On error
 * g is unchanged.
 */
QRT_API int qrt_pool_seed_mwc(qrt_pool *p, qrt_mwc *g);

/** Number of sources that fed the last block. */
QRT_API unsigned qrt_pool_contributors(const qrt_pool *p);

#ifdef __cplusplus
}
#endif

#endif /* QRT_POOL_H */
