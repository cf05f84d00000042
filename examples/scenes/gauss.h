/* SPDX-License-Identifier: MIT */
/*
 * scenes/gauss.h - Gauss-Legendre quadrature for the references of both
 * scenes (code in gauss.c).
 */
#ifndef SCENES_GAUSS_H
#define SCENES_GAUSS_H

#define GAUSS_MAX 64

/**
 * Nodes x[] and weights wt[] of n-point Gauss-Legendre on [-1, 1] by
 * Newton's method on P_n from the Chebyshev-like initial guesses; n =
 * 1..GAUSS_MAX (QRT_EINVAL otherwise). Exact for polynomials of degree
 * 2n - 1.
 */
int gauss_legendre(unsigned n, double *x, double *wt);

#endif /* SCENES_GAUSS_H */
