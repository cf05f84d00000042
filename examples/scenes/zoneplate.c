/* SPDX-License-Identifier: MIT */
/* The zone-plate scene and its two pixel references; see scenes/zoneplate.h. */
#include "scenes/zoneplate.h"

/** QRT_EINVAL for w or h of 0 or above ZP_MAX_SIDE or nyq not in (0, 64]. */
int zp_scene_init(zp_scene *s, uint32_t w, uint32_t h, double nyq)
{
	if (!s || w == 0 || h == 0 || w > ZP_MAX_SIDE || h > ZP_MAX_SIDE ||
	    !(nyq > 0.0 && nyq <= 64.0))
		return QRT_EINVAL;
	s->w = w;
	s->h = h;
	s->nyq = nyq;
	s->R = sqrt(nyq * M_PI * (double)w / 4.0);
	s->pix = 2.0 * s->R / (double)w;
	s->x0 = -0.5 * (double)w * s->pix;
	s->y0 = -0.5 * (double)h * s->pix;
	s->dims = ZP_DIMS;
	return s->pix > 0.0 ? 0 : QRT_ERANGE;
}

/* ---- Gauss-Legendre ------------------------------------------------------ */

/**
 * Nodes and weights of n-point Gauss-Legendre on [-1, 1] by Newton's
 * method on P_n from the Chebyshev-like initial guesses; n = 1..ZP_GL_MAX.
 */
int zp_gauss_legendre(unsigned n, double *x, double *wt)
{
	unsigned i, it;
	if (n == 0 || n > ZP_GL_MAX || !x || !wt)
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

/** Pixel moments by n x n Gauss-Legendre (x, wt from zp_gauss_legendre). */
zp_moments zp_ref_gl(const zp_scene *s, uint32_t px, uint32_t py,
		     unsigned n, const double *x, const double *wt)
{
	zp_moments m;
	double cx = s->x0 + ((double)px + 0.5) * s->pix;
	double cy = s->y0 + ((double)py + 0.5) * s->pix;
	double hh = 0.5 * s->pix, sum = 0.0, sum2 = 0.0;
	unsigned i, j;
	for (j = 0; j < n; j++) {
		double y = cy + hh * x[j], rowsum = 0.0, rowsum2 = 0.0;
		for (i = 0; i < n; i++) {
			double xx = cx + hh * x[i], f = zp_f(xx, y);
			rowsum += wt[i] * f;
			rowsum2 += wt[i] * f * f;
		}
		sum += wt[j] * rowsum;
		sum2 += wt[j] * rowsum2;
	}
	/* the weights sum to 2 per axis: divide by 4 for the mean */
	m.mean = 0.25 * sum;
	m.mean2 = 0.25 * sum2;
	return m;
}

/* ---- Fresnel ------------------------------------------------------------- */

/*
 * T(x) = int_x^inf e^{it^2} dt for x > 2 through erfc:
 * T(x) = (sqrt(pi)/2) e^{i pi/4} erfc(e^{-i pi/4} x), and for Re z > 0
 * erfc(z) = e^{-z^2}/sqrt(pi) * 1/(z + (1/2)/(z + (2/2)/(z + (3/2)/(z + ...)))),
 * evaluated by the modified Lentz method. With z^2 = -i x^2 this is
 * T(x) = (1/2) e^{i pi/4} e^{i x^2} K(z). The fraction converges slowly
 * near |z| = 2 on this ray (hundreds of terms); beyond the cap the result
 * is NaN rather than a wrong number.
 */
double complex zp_fresnel_tail(double x)
{
	const double complex w = cexp(-I * M_PI / 4.0);
	double complex z = w * x, f = z, C = z, D = 0.0, delta;
	const double tiny = 1e-300;
	unsigned j;
	for (j = 1; j < 20000; j++) {
		double a = 0.5 * (double)j;
		D = z + a * D;
		if (D == 0.0)
			D = tiny;
		C = z + a / C;
		if (C == 0.0)
			C = tiny;
		D = 1.0 / D;
		delta = C * D;
		f *= delta;
		if (cabs(delta - 1.0) < 1e-16)
			return 0.5 * conj(w) * cexp(I * x * x) / f;
	}
	return NAN;
}

/** E(x) = int_0^x e^{it^2} dt, odd in x. */
double complex zp_fresnel(double x)
{
	double ax = fabs(x);
	double complex e;
	if (ax <= 2.0) {
		/* sum_n i^n x^{2n+1} / (n! (2n+1)); terms peak near 2.4 at x = 2 */
		double complex term = ax, sum = 0.0;
		double x2 = ax * ax;
		unsigned n;
		for (n = 0; n < 200; n++) {
			double complex t = term / (2.0 * n + 1.0);
			sum += t;
			if (cabs(t) < 1e-18)
				break;
			term *= I * x2 / (n + 1.0);
		}
		e = sum;
	} else {
		e = 0.5 * sqrt(M_PI) * cexp(I * M_PI / 4.0) - zp_fresnel_tail(ax);
	}
	return x < 0 ? -e : e;
}

/** int_a^b e^{i t^2} dt, without the cancellation of E(b) - E(a) far out. */
double complex zp_fresnel_interval(double a, double b)
{
	if (a > 2.0 && b > 2.0)
		return zp_fresnel_tail(a) - zp_fresnel_tail(b);
	if (a < -2.0 && b < -2.0)
		return zp_fresnel_tail(-b) - zp_fresnel_tail(-a);
	return zp_fresnel(b) - zp_fresnel(a);
}

/** int_a^b e^{2i t^2} dt = (1/sqrt 2) int_{a sqrt 2}^{b sqrt 2} e^{iu^2} du. */
double complex zp_fresnel_interval2(double a, double b)
{
	return zp_fresnel_interval(a * sqrt(2.0), b * sqrt(2.0)) / sqrt(2.0);
}

/** Pixel moments from the Fresnel product. */
zp_moments zp_ref_fresnel(const zp_scene *s, uint32_t px, uint32_t py)
{
	zp_moments m;
	double xa = s->x0 + (double)px * s->pix, xb = s->x0 + (double)(px + 1) * s->pix;
	double ya = s->y0 + (double)py * s->pix, yb = s->y0 + (double)(py + 1) * s->pix;
	double A = (xb - xa) * (yb - ya);
	double complex ex = zp_fresnel_interval(xa, xb), ey = zp_fresnel_interval(ya, yb);
	double complex ex2 = zp_fresnel_interval2(xa, xb), ey2 = zp_fresnel_interval2(ya, yb);
	m.mean = cimag(ex * ey) / A;
	m.mean2 = 0.5 - 0.5 * creal(ex2 * ey2) / A;
	return m;
}

/**
 * The standard deviation of the N-sample uniform-random estimator of the
 * pixel mean, sigma_f / sqrt(N), from the exact moments.
 */
double zp_sigma(zp_moments m, unsigned nsamples)
{
	double v = m.mean2 - m.mean * m.mean;
	return v > 0.0 ? sqrt(v / (double)nsamples) : 0.0;
}

