/* SPDX-License-Identifier: MIT */
/*
 * scenes/measure.h - what the experiments measure in an error image
 * e = estimate - reference (W x H pixels, row-major):
 *
 *  - the RMS and the largest |e| over pixels (the talk's columns);
 *  - the RMS of the k x k block means of e, k = 2, 4, 8 (a box blur of k
 *    pixels, sampled once per block; only whole blocks count). It sees
 *    error that is structured across neighbouring pixels, which per-pixel
 *    RMS cannot: if the pixel errors are uncorrelated, the block RMS is
 *    RMS / k; errors of one sign over a region keep it near RMS, errors
 *    that alternate between neighbours (blue noise) drive it below RMS / k.
 *    lowfreq(k) = (k * block RMS(k) / RMS)^2 is the error power at spatial
 *    frequencies below about 1/(2k) cycles per pixel relative to white
 *    noise of the same RMS: 1 for uncorrelated errors.
 *
 * And a least-squares slope of log y against log x, for RMS against spp.
 * The code is in measure.c.
 */
#ifndef SCENES_MEASURE_H
#define SCENES_MEASURE_H

#include <stddef.h>
#include <stdint.h>

/* Block sizes of err_stats.block[]: 1, 2, 4, 8 pixels. */
#define MEASURE_BLOCKS 4

typedef struct err_stats {
	double rms;                   /* sqrt(mean e^2) */
	double max;                   /* max |e| */
	double block[MEASURE_BLOCKS]; /* RMS of the 2^b x 2^b block means; block[0] = rms */
} err_stats;

/** Measures the error image est - ref; e (may be NULL) gets est - ref. */
void measure_error(const double *est, const double *ref, uint32_t w, uint32_t h,
		   double *e, err_stats *st);

/** lowfreq(k) of the header for k = 2^b: (2^b block[b] / rms)^2; NaN if rms = 0. */
double measure_lowfreq(const err_stats *st, unsigned b);

/**
 * Least-squares slope of log(y) against log(x) over the n points with
 * x, y > 0 and finite; NaN when fewer than two such points (or all x equal).
 */
double measure_loglog_slope(const double *x, const double *y, size_t n);

#endif /* SCENES_MEASURE_H */
