/* SPDX-License-Identifier: MIT */
/*
 * qrt/qs.h - the quasi-spectral sampler of slides 36-37: a jittered pattern
 * for the pixel area with the sample index correlated to the position
 * through a spatial map, and further dimensions from radical inverses of
 * the same index:
 *
 *   sample s of pixel (px, py), spp = 4^m samples on a 2^m x 2^m grid:
 *     (j, k) = qrt_map_cell(map, m, s)
 *     dim 0:  x = (j + u)/2^m,  dim 1: y = (k + v)/2^m   (u, v jitter)
 *     dim d >= 2: phi_{p_{d-2}}(s)  (base 2, 3, 5, ...)
 *
 * so the time, lens and light coordinates of neighbouring samples are far
 * apart ("high-frequency, uncorrelated"). The jitter is a hash of
 * (seed, px, py, s); with a scramble the radical inverses of each pixel are
 * scrambled with a per-pixel seed, so pixels do not repeat one another.
 */
#ifndef QRT_QS_H
#define QRT_QS_H

#include "qrt/common.h"
#include "qrt/radical.h"
#include "qrt/spatial.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most dimensions of a quasi-spectral sample (2 + one per prime base). */
#define QRT_QS_MAX_DIMS (2 + QRT_RADICAL_NPRIMES)
/** Most samples per pixel: 4^15 (a 2^15 x 2^15 grid). */
#define QRT_QS_MAX_SPP (UINT32_C(1) << 30)

/** A sampler configuration (fill with qrt_qs_init()). */
typedef struct qrt_qs {
	int map;        /**< enum qrt_map */
	unsigned m;     /**< grid is 2^m x 2^m, spp = 4^m */
	uint32_t spp;   /**< samples per pixel */
	unsigned dims;  /**< dimensions per sample */
	int scramble;   /**< enum qrt_scramble for dimensions >= 2 */
	uint64_t seed;
} qrt_qs;

/**
 * Checks and stores a configuration. spp must be a power of 4 (1, 4, 16, ...,
 * QRT_QS_MAX_SPP), dims 2..QRT_QS_MAX_DIMS. QRT_EINVAL otherwise.
 */
QRT_API int qrt_qs_init(qrt_qs *q, int map, uint32_t spp, unsigned dims,
			int scramble, uint64_t seed);

/**
 * Dimension d of sample s of pixel (px, py), in [0, 1) relative to the pixel
 * for d = 0, 1. NaN for s >= spp or d >= dims (q as set by qrt_qs_init()).
 */
QRT_API double qrt_qs_sample(const qrt_qs *q, uint32_t px, uint32_t py, uint32_t s,
			     unsigned d);

/**
 * All dims dimensions of sample s: out[d] = qrt_qs_sample(q, px, py, s, d).
 * QRT_EINVAL for s >= spp.
 */
QRT_API int qrt_qs_point(const qrt_qs *q, uint32_t px, uint32_t py, uint32_t s,
			 double *out);

#ifdef __cplusplus
}
#endif

#endif /* QRT_QS_H */
