/* SPDX-License-Identifier: MIT */
/* Gauss-Legendre nodes and weights; see scenes/gauss.h. */
#include <math.h>

#include "qrt/common.h"
#include "scenes/gauss.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Nodes and weights of n-point Gauss-Legendre on [-1, 1] by Newton's
 * method on P_n from the Chebyshev-like initial guesses; n = 1..GAUSS_MAX.
 */
int gauss_legendre(unsigned n, double *x, double *wt)
{
	unsigned i, it;
	if (n == 0 || n > GAUSS_MAX || !x || !wt)
		return QRT_EINVAL;
	for (i = 0; i < (n + 1) / 2; i++) {
		double z = cos(M_PI * ((double)i + 0.75) / ((double)n + 0.5)), dp = 0.0;
		for (it = 0; it < 100; it++) {
			double p0 = 1.0, p1 = 0.0, z1;
			unsigned j;
			for (j = 0; j < n; j++) {
				double p2 = p1;
				p1 = p0;
				p0 = ((2.0 * j + 1.0) * z * p1 - (double)j * p2) / (j + 1.0);
			}
			/* p0 = P_n(z), p1 = P_{n-1}(z) */
			dp = (double)n * (z * p0 - p1) / (z * z - 1.0);
			z1 = z;
			z = z1 - p0 / dp;
			if (fabs(z - z1) <= 1e-16)
				break;
		}
		x[i] = -z;
		x[n - 1 - i] = z;
		wt[i] = wt[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
	}
	return 0;
}
