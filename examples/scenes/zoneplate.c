/* SPDX-License-Identifier: MIT */
/* The zone-plate scene and its two pixel references; see scenes/zoneplate.h. */
#include <string.h>

#include "scenes/gauss.h"
#include "scenes/zoneplate.h"

/* QRT_EINVAL for w or h of 0 or above ZP_MAX_SIDE or nyq not in (0, 64]. */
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

zp_moments zp_ref_gl_sub(const zp_scene *s, uint32_t px, uint32_t py, unsigned n,
			unsigned sub, const double *x, const double *wt)
{
	zp_moments m;
	double h = s->pix / (double)sub, hh = 0.5 * h, sum = 0.0, sum2 = 0.0;
	unsigned a, b, i, j;
	for (b = 0; b < sub; b++)
		for (a = 0; a < sub; a++) {
			/* the centre of sub-square (a, b) of the pixel */
			double cx = s->x0 + (double)px * s->pix + ((double)a + 0.5) * h;
			double cy = s->y0 + (double)py * s->pix + ((double)b + 0.5) * h;
			for (j = 0; j < n; j++) {
				double y = cy + hh * x[j], rowsum = 0.0, rowsum2 = 0.0;
				for (i = 0; i < n; i++) {
					double f = zp_f(cx + hh * x[i], y);
					rowsum += wt[i] * f;
					rowsum2 += wt[i] * f * f;
				}
				sum += wt[j] * rowsum;
				sum2 += wt[j] * rowsum2;
			}
		}
	/* the weights sum to 2 per axis: 4 sub^2 for the mean */
	m.mean = sum / (4.0 * sub * sub);
	m.mean2 = sum2 / (4.0 * sub * sub);
	return m;
}

zp_moments zp_ref_gl(const zp_scene *s, uint32_t px, uint32_t py, unsigned n,
		     const double *x, const double *wt)
{
	return zp_ref_gl_sub(s, px, py, n, 1, x, wt);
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

/* E(x) = int_0^x e^{it^2} dt, odd in x. */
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

/* int_a^b e^{i t^2} dt, without the cancellation of E(b) - E(a) far out. */
double complex zp_fresnel_interval(double a, double b)
{
	if (a > 2.0 && b > 2.0)
		return zp_fresnel_tail(a) - zp_fresnel_tail(b);
	if (a < -2.0 && b < -2.0)
		return zp_fresnel_tail(-b) - zp_fresnel_tail(-a);
	return zp_fresnel(b) - zp_fresnel(a);
}

/* int_a^b e^{2i t^2} dt = (1/sqrt 2) int_{a sqrt 2}^{b sqrt 2} e^{iu^2} du. */
double complex zp_fresnel_interval2(double a, double b)
{
	return zp_fresnel_interval(a * sqrt(2.0), b * sqrt(2.0)) / sqrt(2.0);
}

/* Pixel moments from the Fresnel product. */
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

/*
 * The standard deviation of the N-sample uniform-random estimator of the
 * pixel mean, sigma_f / sqrt(N), from the exact moments.
 */
double zp_sigma(zp_moments m, unsigned nsamples)
{
	double v = m.mean2 - m.mean * m.mean;
	return v > 0.0 ? sqrt(v / (double)nsamples) : 0.0;
}

double zp_local_freq(const zp_scene *s, uint32_t px, uint32_t py)
{
	double cx = s->x0 + ((double)px + 0.5) * s->pix;
	double cy = s->y0 + ((double)py + 0.5) * s->pix;
	/* the phase r^2 changes at 2r per unit, 2 r pix per pixel; Nyquist is pi */
	return 2.0 * sqrt(cx * cx + cy * cy) * s->pix / M_PI;
}

int zp_reference_image(const zp_scene *s, double *mean, double *mean2, double budget,
		       zp_check *chk)
{
	double x[GAUSS_MAX], wt[GAUSS_MAX];
	size_t npix = (size_t)s->w * s->h, k, want;
	double per;
	uint32_t px, py;
	int r;
	memset(chk, 0, sizeof *chk);
	for (py = 0; py < s->h; py++)
		for (px = 0; px < s->w; px++) {
			zp_moments m = zp_ref_fresnel(s, px, py);
			size_t i = (size_t)py * s->w + px;
			if (!(fabs(m.mean) <= 1.0 && m.mean2 >= 0.0 && m.mean2 <= 1.0))
				return QRT_ERANGE; /* NaN from an unconverged fraction */
			mean[i] = m.mean;
			if (mean2)
				mean2[i] = m.mean2;
		}
	/* the check: GL16 on sub x sub squares, sub = ceil(K / 2), so each
	 * square sees at most about 2 x Nyquist (where GL16 of one pixel is
	 * exact to 1e-14); every pixel while that costs <= budget evaluations
	 * of f, else a spread subset of them */
	r = gauss_legendre(ZP_CHECK_GL, x, wt);
	if (r != 0)
		return r;
	chk->sub = s->nyq > 2.0 ? (unsigned)ceil(0.5 * s->nyq) : 1u;
	per = (double)chk->sub * chk->sub * ZP_CHECK_GL * ZP_CHECK_GL;
	want = budget / per > (double)npix ? npix : (size_t)(budget / per);
	if (want < 16)
		want = npix < 16 ? npix : 16;
	for (k = 0; k < want; k++) {
		/* k -> k * P mod npix, P = 2654435761 (a prime), visits distinct
		 * pixels spread over the image; k -> k when all are checked */
		size_t i = want == npix ? k : (size_t)(((uint64_t)k * 2654435761u) % npix);
		zp_moments g = zp_ref_gl_sub(s, (uint32_t)(i % s->w), (uint32_t)(i / s->w),
					     ZP_CHECK_GL, chk->sub, x, wt);
		double d = fabs(g.mean - mean[i]);
		zp_moments f;
		if (!(d <= chk->d_mean))
			chk->d_mean = d;
		if (mean2) {
			d = fabs(g.mean2 - mean2[i]);
		} else {
			f = zp_ref_fresnel(s, (uint32_t)(i % s->w), (uint32_t)(i / s->w));
			d = fabs(g.mean2 - f.mean2);
		}
		if (!(d <= chk->d_mean2))
			chk->d_mean2 = d;
	}
	chk->checked = want;
	return chk->d_mean < ZP_CHECK_TOL && chk->d_mean2 < ZP_CHECK_TOL ? 0 : QRT_ERANGE;
}
