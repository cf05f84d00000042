/* SPDX-License-Identifier: MIT */
/* Error statistics of the experiments; see scenes/measure.h. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "scenes/measure.h"

void measure_error(const double *est, const double *ref, uint32_t w, uint32_t h,
		   double *e, err_stats *st)
{
	double se = 0.0, mx = 0.0;
	size_t i, n = (size_t)w * h;
	unsigned b;
	for (i = 0; i < n; i++) {
		double d = est[i] - ref[i];
		if (e)
			e[i] = d;
		se += d * d;
		if (!(fabs(d) <= mx))
			mx = fabs(d); /* a NaN error shows as NaN */
	}
	st->rms = sqrt(se / (double)n);
	st->max = mx;
	st->block[0] = st->rms;
	for (b = 1; b < MEASURE_BLOCKS; b++) {
		uint32_t k = UINT32_C(1) << b, bx, by, x, y;
		uint32_t nbx = w / k, nby = h / k;
		double sb = 0.0;
		if (nbx == 0 || nby == 0) {
			st->block[b] = NAN;
			continue;
		}
		for (by = 0; by < nby; by++)
			for (bx = 0; bx < nbx; bx++) {
				double sum = 0.0;
				for (y = by * k; y < (by + 1) * k; y++)
					for (x = bx * k; x < (bx + 1) * k; x++) {
						size_t j = (size_t)y * w + x;
						sum += est[j] - ref[j];
					}
				sum /= (double)k * k;
				sb += sum * sum;
			}
		st->block[b] = sqrt(sb / ((double)nbx * nby));
	}
}

double measure_lowfreq(const err_stats *st, unsigned b)
{
	double k = (double)(1u << b), q;
	if (b >= MEASURE_BLOCKS || !(st->rms > 0.0))
		return NAN;
	q = k * st->block[b] / st->rms;
	return q * q;
}

double measure_loglog_slope(const double *x, const double *y, size_t n)
{
	double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, m = 0.0, den;
	size_t i;
	for (i = 0; i < n; i++) {
		double lx, ly;
		if (!(x[i] > 0.0 && y[i] > 0.0) || !isfinite(x[i]) || !isfinite(y[i]))
			continue;
		lx = log(x[i]);
		ly = log(y[i]);
		sx += lx;
		sy += ly;
		sxx += lx * lx;
		sxy += lx * ly;
		m += 1.0;
	}
	if (m < 2.0)
		return NAN;
	den = m * sxx - sx * sx;
	return den > 0.0 ? (m * sxy - sx * sy) / den : NAN;
}
