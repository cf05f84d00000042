/* SPDX-License-Identifier: MIT */
/*
 * scenes/zoneplate.h - the zone-plate scene of slides 11-25 and 34:
 * f(x, y) = sin(x^2 + y^2), box-filtered over square pixels, and two
 * independent ways to compute the exact pixel integral.
 *
 * Scaling: pixel (px, py) covers [x0 + px*h, x0 + (px+1)*h] x (same in y)
 * with the origin (the centre of the rings) at the image centre. The local
 * phase rate of x^2 along x is 2x per unit, 2x*h per pixel; it reaches
 * `nyq` times the pixel Nyquist rate (pi per pixel) at the middle of the
 * left and right image edges, x = R, when 2R*h = nyq*pi with h = 2R/W, so
 * R = sqrt(nyq*pi*W/4). In the corners the radial rate is sqrt(2) times
 * that; pixels with r > R are above nyq*Nyquist.
 *
 * The references:
 *  - zp_ref_gl(): tensor-product Gauss-Legendre quadrature of f and f^2 over
 *    the pixel (f is entire, so n x n GL converges geometrically; the
 *    program and the tests compare two orders to show the error);
 *  - zp_ref_fresnel(): sin(x^2+y^2) = Im(e^{ix^2} e^{iy^2}) separates, so the
 *    pixel integral is Im(Ex * Ey) with Ex = int e^{it^2} dt over the pixel's
 *    x interval: Fresnel integrals, here from a power series (|t| <= 2) and
 *    the continued fraction of erfc (|t| > 2). f^2 = (1 - cos 2(x^2+y^2))/2
 *    gives the second moment the same way.
 * The code is in zoneplate.c, linked by the zoneplate program and the tests.
 */
#ifndef SCENES_ZONEPLATE_H
#define SCENES_ZONEPLATE_H

#include <complex.h>
#include <math.h>
#include <stdint.h>

#include "qrt/common.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/** Dimensions a scene asks its sampler for. */
#define ZP_DIMS 2u /* pixel x, pixel y: no time, lens or light */
#define ZP_MAX_SIDE 16384u

typedef struct zp_scene {
	uint32_t w, h;  /* pixels */
	double nyq;     /* frequency at x = R in units of the pixel Nyquist rate */
	double R;       /* half width of the image in scene units */
	double pix;     /* pixel side in scene units (> 0) */
	double x0, y0;  /* scene coordinates of the corner of pixel (0, 0) */
	unsigned dims;  /* sampled dimensions: ZP_DIMS */
} zp_scene;

/** QRT_EINVAL for w or h of 0 or above ZP_MAX_SIDE or nyq not in (0, 64]. */
int zp_scene_init(zp_scene *s, uint32_t w, uint32_t h, double nyq);

/* The image function; inline because the render loops call it per sample. */
static inline double zp_f(double x, double y)
{
	return sin(x * x + y * y);
}

/** Pixel moments: mean of f and of f^2 over the pixel (box filter). */
typedef struct zp_moments {
	double mean, mean2;
} zp_moments;

/** Pixel moments by n x n Gauss-Legendre (x, wt from gauss_legendre()). */
zp_moments zp_ref_gl(const zp_scene *s, uint32_t px, uint32_t py, unsigned n,
		     const double *x, const double *wt);

/**
 * Pixel moments by n x n Gauss-Legendre on each of sub x sub equal squares
 * of the pixel: converges at any frequency once sub grows with it.
 */
zp_moments zp_ref_gl_sub(const zp_scene *s, uint32_t px, uint32_t py, unsigned n,
			 unsigned sub, const double *x, const double *wt);

/**
 * T(x) = int_x^inf e^{it^2} dt for x > 2 (continued fraction of erfc); NaN
 * where the fraction has not converged.
 */
double complex zp_fresnel_tail(double x);

/** E(x) = int_0^x e^{it^2} dt, odd in x. */
double complex zp_fresnel(double x);

/** int_a^b e^{i t^2} dt, without the cancellation of E(b) - E(a) far out. */
double complex zp_fresnel_interval(double a, double b);

/** int_a^b e^{2i t^2} dt = (1/sqrt 2) int_{a sqrt 2}^{b sqrt 2} e^{iu^2} du. */
double complex zp_fresnel_interval2(double a, double b);

/** Pixel moments from the Fresnel product. */
zp_moments zp_ref_fresnel(const zp_scene *s, uint32_t px, uint32_t py);

/**
 * The standard deviation of the N-sample uniform-random estimator of the
 * pixel mean, sigma_f / sqrt(N), from the exact moments.
 */
double zp_sigma(zp_moments m, unsigned nsamples);

/** The local frequency at the pixel's centre in units of the pixel Nyquist rate. */
double zp_local_freq(const zp_scene *s, uint32_t px, uint32_t py);

/* The check of zp_reference_image(): GL order, f evaluations, tolerance. */
#define ZP_CHECK_GL 16u
#define ZP_CHECK_BUDGET 6.7e7
#define ZP_CHECK_TOL 1e-8

/** What zp_reference_image() compared. */
typedef struct zp_check {
	unsigned sub;     /* sub x sub squares of GL16 per checked pixel */
	size_t checked;   /* pixels checked */
	double d_mean;    /* max |GL - Fresnel| of the mean of f */
	double d_mean2;   /* ... of the mean of f^2 */
} zp_check;

/**
 * The reference image: mean[py * w + px] (and mean2[], the mean of f^2, if
 * not NULL) from the Fresnel product, exact at every frequency, checked
 * against composite Gauss-Legendre (zp_ref_gl_sub, sub = ceil(K/2)) on
 * every pixel, or on a spread subset (at least 16 pixels) where that would
 * cost more than `budget` evaluations of f (ZP_CHECK_BUDGET in the programs). QRT_ERANGE when the two differ by
 * ZP_CHECK_TOL or more, or a Fresnel value is not a number: no reference
 * then.
 */
int zp_reference_image(const zp_scene *s, double *mean, double *mean2, double budget,
		       zp_check *chk);

#endif /* SCENES_ZONEPLATE_H */
