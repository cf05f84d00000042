/* SPDX-License-Identifier: MIT */
/* The spinning-fan scene and its exact reference; see scenes/fan.h. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/fan.h"
#include "scenes/gauss.h"

void fan_params_talk(fan_params *p, unsigned blades)
{
	p->blades = blades;
	p->width = blades ? M_PI / (double)blades : 0.0;
	p->turn = p->width;
	p->r0 = 0.02;
	p->r1 = 0.75;
}

void fan_params_small(fan_params *p)
{
	p->blades = 3;
	p->width = 40.0 * M_PI / 180.0;
	p->turn = M_PI / 3.0;
	p->r0 = 0.1;
	p->r1 = 0.45;
}

int fan_scene_init(fan_scene *s, uint32_t w, uint32_t h, const fan_params *p)
{
	double side, width, omega;
	unsigned blades;
	int e;
	if (!s || !p || w == 0 || h == 0 || w > FAN_MAX_SIDE || h > FAN_MAX_SIDE)
		return QRT_EINVAL;
	blades = p->blades;
	width = p->width;
	omega = p->turn;
	if (blades == 0 || blades > FAN_MAX_BLADES || !(width > 0.0) ||
	    /* a blade is convex below pi, and blades must not overlap; the
	     * margins make B * width = 2 pi (touching) fail the same way with
	     * x87 excess precision */
	    !(width < M_PI - 1e-9) || !((double)blades * width < 2.0 * M_PI - 1e-9) ||
	    !(omega >= 0.0) || !(omega <= 2.0 * M_PI * FAN_MAX_TURNS) ||
	    !(p->r0 > 0.0) || !(p->r1 > p->r0) || !(p->r1 <= FAN_MAX_RADIUS))
		return QRT_EINVAL;
	memset(s, 0, sizeof *s);
	s->w = w;
	s->h = h;
	s->cx = 0.5 * (double)w;
	s->cy = 0.5 * (double)h;
	side = (double)(w < h ? w : h);
	s->blades = blades;
	s->r0 = p->r0 * side;
	s->r1 = p->r1 * side;
	s->width = width;
	s->phase = 0.0;
	s->omega = omega;
	s->dims = omega != 0.0 ? 3u : 2u;
	s->vr[0] = s->r0; s->va[0] = 0.0;
	s->vr[1] = s->r1; s->va[1] = 0.0;
	s->vr[2] = s->r1; s->va[2] = width;
	s->vr[3] = s->r0; s->va[3] = width;
	/* inward normals of the CCW edges v_e -> v_{e+1}: n = (-dy, dx)/|d| */
	for (e = 0; e < 4; e++) {
		double ax = s->vr[e] * cos(s->va[e]), ay = s->vr[e] * sin(s->va[e]);
		double bx = s->vr[(e + 1) & 3] * cos(s->va[(e + 1) & 3]);
		double by = s->vr[(e + 1) & 3] * sin(s->va[(e + 1) & 3]);
		double nx = -(by - ay), ny = bx - ax, len = sqrt(nx * nx + ny * ny);
		if (!(len > 0.0))
			return QRT_EINVAL;
		nx /= len;
		ny /= len;
		s->ena[e] = atan2(ny, nx);
		s->enx[e] = nx;
		s->eny[e] = ny;
		s->ed[e] = nx * ax + ny * ay;
		{
			/* the foot of the perpendicular from the centre, as a
			 * fraction u along the edge: inside, the nearest point */
			double ex = bx - ax, ey = by - ay;
			double u = -(ax * ex + ay * ey) / (ex * ex + ey * ey);
			double ra = s->vr[e], rb = s->vr[(e + 1) & 3];
			s->ehi[e] = ra > rb ? ra : rb;
			s->elo[e] = (u > 0.0 && u < 1.0) ? fabs(s->ed[e]) : (ra < rb ? ra : rb);
		}
	}
	/* the radial edges pass exactly through the centre (the rounding of
	 * the formula above would put them 1e-17 off it) */
	s->ed[0] = 0.0;
	s->ed[2] = 0.0;
	s->kc = cos(2.0 * M_PI / (double)blades);
	s->ks = sin(2.0 * M_PI / (double)blades);
	return 0;
}

/* Angle of blade k at time t. */
double fan_blade_angle(const fan_scene *s, unsigned k, double t)
{
	return s->phase + 2.0 * M_PI * (double)k / (double)s->blades + s->omega * t;
}

/* 1 if point (x, y) (pixel units from the image corner) is on a blade at t. */
int fan_covered(const fan_scene *s, double x, double y, double t)
{
	double dx = x - s->cx, dy = y - s->cy;
	double a = fan_blade_angle(s, 0, t), c = cos(a), sn = sin(a);
	/* rotate the point back into blade 0's frame at t = 0 */
	double u = c * dx + sn * dy, v = -sn * dx + c * dy;
	unsigned k;
	for (k = 0; k < s->blades; k++) {
		int e, in = 1;
		for (e = 0; e < 4 && in; e++)
			in = s->enx[e] * u + s->eny[e] * v >= s->ed[e];
		if (in)
			return 1;
		/* and on by one blade spacing */
		{
			double u2 = s->kc * u + s->ks * v;
			v = -s->ks * u + s->kc * v;
			u = u2;
		}
	}
	return 0;
}

/* Clips polygon p (n vertices) by the half-plane nx*x + ny*y >= d. */
static int fan_clip_halfplane(const double *p, int n, double nx, double ny,
			      double d, double *out)
{
	int i, m = 0;
	for (i = 0; i < n; i++) {
		const double *a = p + 2 * i, *b = p + 2 * ((i + 1) % n);
		double fa = nx * a[0] + ny * a[1] - d, fb = nx * b[0] + ny * b[1] - d;
		if (fa >= 0.0) {
			out[2 * m] = a[0];
			out[2 * m + 1] = a[1];
			m++;
		}
		if ((fa >= 0.0) != (fb >= 0.0)) {
			double r = fa / (fa - fb);
			out[2 * m] = a[0] + r * (b[0] - a[0]);
			out[2 * m + 1] = a[1] + r * (b[1] - a[1]);
			m++;
		}
	}
	return m;
}

/* Exact area of pixel (px, py) covered by blade k at time t. */
double fan_blade_area(const fan_scene *s, uint32_t px, uint32_t py,
		      unsigned k, double t)
{
	double buf[2][2 * 16];
	double x0 = (double)px - s->cx, y0 = (double)py - s->cy;
	double a = fan_blade_angle(s, k, t), area = 0.0;
	int n = 4, e, i, cur = 0;
	buf[0][0] = x0;       buf[0][1] = y0;
	buf[0][2] = x0 + 1.0; buf[0][3] = y0;
	buf[0][4] = x0 + 1.0; buf[0][5] = y0 + 1.0;
	buf[0][6] = x0;       buf[0][7] = y0 + 1.0;
	for (e = 0; e < 4 && n > 0; e++) {
		double na = s->ena[e] + a;
		n = fan_clip_halfplane(buf[cur], n, cos(na), sin(na), s->ed[e], buf[cur ^ 1]);
		cur ^= 1;
	}
	for (i = 0; i < n; i++) {
		const double *p = buf[cur] + 2 * i, *q = buf[cur] + 2 * ((i + 1) % n);
		area += p[0] * q[1] - q[0] * p[1];
	}
	return 0.5 * area;
}

/* Appends the t in (0, 1) with base + omega t = ang (mod 2 pi). */
static unsigned fan_add_angle(const fan_scene *s, double base, double ang,
			      double *ev, unsigned n)
{
	double t0 = (ang - base) / s->omega, per = 2.0 * M_PI / s->omega;
	double t = t0 - per * floor(t0 / per);
	for (; t < 1.0 && n < FAN_MAX_EVENTS; t += per)
		if (t > 0.0)
			ev[n++] = t;
	return n;
}

static int fan_cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/*
 * The times in (0, 1) where blade k's area in pixel (px, py) is not
 * analytic, unsorted; returns the count (at most FAN_MAX_EVENTS).
 */
unsigned fan_events(const fan_scene *s, uint32_t px, uint32_t py,
		    unsigned k, double *ev)
{
	double base = fan_blade_angle(s, k, 0.0);
	double xs[2], ys[2];
	unsigned n = 0;
	int e, c;
	if (s->omega == 0.0)
		return 0;
	xs[0] = (double)px - s->cx; xs[1] = xs[0] + 1.0;
	ys[0] = (double)py - s->cy; ys[1] = ys[0] + 1.0;
	/* blade edge line n(t) . p = d through a pixel corner (rho, gamma):
	 * rho cos(gamma - psi(t)) = d */
	for (e = 0; e < 4; e++)
		for (c = 0; c < 4; c++) {
			double X = xs[c & 1], Y = ys[c >> 1], rho = sqrt(X * X + Y * Y), g, q;
			if (rho == 0.0 || rho < fabs(s->ed[e]))
				continue; /* never on the line, or always (d = 0) */
			if (rho < s->elo[e] - FAN_EVENT_SLACK || rho > s->ehi[e] + FAN_EVENT_SLACK)
				continue; /* on the line only outside the edge */
			q = s->ed[e] / rho;
			q = q > 1.0 ? 1.0 : q < -1.0 ? -1.0 : q;
			g = atan2(Y, X);
			n = fan_add_angle(s, base + s->ena[e], g - acos(q), ev, n);
			n = fan_add_angle(s, base + s->ena[e], g + acos(q), ev, n);
		}
	/* blade vertex (r, alpha(t)) on a pixel edge line x = X or y = Y */
	for (e = 0; e < 4; e++) {
		double r = s->vr[e];
		for (c = 0; c < 2; c++) {
			/* only where the crossing point is on the pixel's edge */
			double q = xs[c] / r, o;
			if (fabs(q) <= 1.0) {
				o = r * sqrt(1.0 - q * q); /* the crossing is at y = +-o */
				if (o >= ys[0] - FAN_EVENT_SLACK && o <= ys[1] + FAN_EVENT_SLACK)
					n = fan_add_angle(s, base + s->va[e], acos(q), ev, n);
				if (-o >= ys[0] - FAN_EVENT_SLACK && -o <= ys[1] + FAN_EVENT_SLACK)
					n = fan_add_angle(s, base + s->va[e], -acos(q), ev, n);
			}
			q = ys[c] / r;
			if (fabs(q) <= 1.0) {
				o = r * sqrt(1.0 - q * q); /* at x = +-o */
				if (o >= xs[0] - FAN_EVENT_SLACK && o <= xs[1] + FAN_EVENT_SLACK)
					n = fan_add_angle(s, base + s->va[e], asin(q), ev, n);
				if (-o >= xs[0] - FAN_EVENT_SLACK && -o <= xs[1] + FAN_EVENT_SLACK)
					n = fan_add_angle(s, base + s->va[e], M_PI - asin(q), ev, n);
			}
		}
	}
	return n;
}

/* 1 if blade k can never touch pixel (px, py): outside the blade's annulus. */
int fan_blade_misses(const fan_scene *s, uint32_t px, uint32_t py)
{
	double x0 = (double)px - s->cx, y0 = (double)py - s->cy;
	double nx = x0 > 0.0 ? x0 : (x0 + 1.0 < 0.0 ? x0 + 1.0 : 0.0);
	double ny = y0 > 0.0 ? y0 : (y0 + 1.0 < 0.0 ? y0 + 1.0 : 0.0);
	double fx = fabs(x0) > fabs(x0 + 1.0) ? x0 : x0 + 1.0;
	double fy = fabs(y0) > fabs(y0 + 1.0) ? y0 : y0 + 1.0;
	double rmin = sqrt(nx * nx + ny * ny), rmax = sqrt(fx * fx + fy * fy);
	/* the blade lies in r0 cos(width/2) <= r <= r1 */
	return rmin > s->r1 || rmax < s->r0 * cos(0.5 * s->width);
}

/*
 * The exact pixel value: covered area x time / (pixel area x shutter), by
 * n-point Gauss-Legendre (nodes x, weights wt on [-1, 1]) on each interval
 * between breakpoints. *nevents (if not NULL) gets the breakpoint count.
 */
double fan_ref_pixel(const fan_scene *s, uint32_t px, uint32_t py,
		     unsigned n, const double *x, const double *wt,
		     unsigned *nevents)
{
	double ev[FAN_MAX_EVENTS + 2], total = 0.0;
	unsigned k, ne_all = 0;
	if (fan_blade_misses(s, px, py)) {
		if (nevents)
			*nevents = 0;
		return 0.0;
	}
	for (k = 0; k < s->blades; k++) {
		unsigned ne = fan_events(s, px, py, k, ev + 1), i, j;
		ne_all += ne;
		qsort(ev + 1, ne, sizeof ev[0], fan_cmp_double);
		ev[0] = 0.0;
		ev[ne + 1] = 1.0;
		if (s->omega == 0.0) {
			total += fan_blade_area(s, px, py, k, 0.0);
			continue;
		}
		for (i = 0; i <= ne; i++) {
			double a = ev[i], b = ev[i + 1], mid = 0.5 * (a + b), hw = 0.5 * (b - a);
			double sum = 0.0;
			if (!(hw > 0.0))
				continue;
			for (j = 0; j < n; j++)
				sum += wt[j] * fan_blade_area(s, px, py, k, mid + hw * x[j]);
			total += hw * sum;
		}
	}
	if (nevents)
		*nevents = ne_all;
	return total;
}

#define FAN_ADAPT_DEPTH 24

/* int_a^b of blade k's area: n2-point GL, accepted when it agrees with the
 * n1-point rule to tol * (b - a), else bisected; *err gets the sum of the
 * accepted differences (a bound on the n1 rule's error, so a conservative
 * one for the n2 result), *bad counts pieces that hit the depth limit. */
static double fan_adapt(const fan_scene *s, uint32_t px, uint32_t py, unsigned k,
			const fan_quad *q, double a, double b, double tol, unsigned depth,
			double *err, unsigned *bad)
{
	double mid = 0.5 * (a + b), hw = 0.5 * (b - a), g1 = 0.0, g2 = 0.0, d;
	unsigned j;
	for (j = 0; j < q->n1; j++)
		g1 += q->w1[j] * fan_blade_area(s, px, py, k, mid + hw * q->x1[j]);
	for (j = 0; j < q->n2; j++)
		g2 += q->w2[j] * fan_blade_area(s, px, py, k, mid + hw * q->x2[j]);
	g1 *= hw;
	g2 *= hw;
	d = fabs(g2 - g1);
	/* 1e-16: below that the two rules differ by rounding, not truncation */
	if (d <= tol * (b - a) + 1e-16 || depth >= FAN_ADAPT_DEPTH) {
		if (d > tol * (b - a) + 1e-16)
			(*bad)++;
		*err += d;
		return g2;
	}
	return fan_adapt(s, px, py, k, q, a, mid, tol, depth + 1, err, bad) +
	       fan_adapt(s, px, py, k, q, mid, b, tol, depth + 1, err, bad);
}

/* 1 unless blade k's wedge, swept over the whole shutter, misses pixel
 * (px, py): the blade lies in the wedge between its two radial edges, which
 * turns from angle a to a + omega, so it sweeps [a, a + width + omega]. */
int fan_blade_sweeps(const fan_scene *s, uint32_t px, uint32_t py, unsigned k)
{
	const double two_pi = 2.0 * M_PI, slack = 1e-9;
	double x0 = (double)px - s->cx, y0 = (double)py - s->cy;
	double L = s->width + s->omega, lo = 0.0, hi = 0.0, c, d;
	int i;
	if (L >= two_pi - slack)
		return 1;
	if (x0 <= 0.0 && x0 + 1.0 >= 0.0 && y0 <= 0.0 && y0 + 1.0 >= 0.0)
		return 1; /* the pixel contains or touches the centre */
	/* the pixel's angular extent, from its corners, about its centre's angle */
	c = atan2(y0 + 0.5, x0 + 0.5);
	for (i = 0; i < 4; i++) {
		double a = atan2(y0 + (double)(i >> 1), x0 + (double)(i & 1)) - c;
		if (a > M_PI)
			a -= two_pi;
		if (a < -M_PI)
			a += two_pi;
		if (a < lo)
			lo = a;
		if (a > hi)
			hi = a;
	}
	d = fmod(fan_blade_angle(s, k, 0.0) - (c + lo), two_pi);
	if (d < 0.0)
		d += two_pi;
	return d <= hi - lo + slack || d + L >= two_pi - slack;
}

/*
 * The exact pixel value as fan_ref_pixel(), with each smooth piece
 * integrated adaptively (q->n2-point GL checked against q->n1-point GL,
 * bisected until they agree to tol per unit time). *err gets the summed
 * n1/n2 differences, *bad the pieces that did not converge (0 expected),
 * *nevents the breakpoint count; each may be NULL.
 */
double fan_ref_adaptive(const fan_scene *s, uint32_t px, uint32_t py,
			const fan_quad *q, double tol, double *err,
			unsigned *bad, unsigned *nevents)
{
	double ev[FAN_MAX_EVENTS + 2], total = 0.0, e = 0.0;
	unsigned k, ne_all = 0, nb = 0;
	if (!fan_blade_misses(s, px, py))
		for (k = 0; k < s->blades; k++) {
			unsigned ne, i;
			if (!fan_blade_sweeps(s, px, py, k))
				continue; /* adds exactly 0 */
			ne = fan_events(s, px, py, k, ev + 1);
			ne_all += ne;
			if (s->omega == 0.0) {
				total += fan_blade_area(s, px, py, k, 0.0);
				continue;
			}
			qsort(ev + 1, ne, sizeof ev[0], fan_cmp_double);
			ev[0] = 0.0;
			ev[ne + 1] = 1.0;
			for (i = 0; i <= ne; i++)
				if (ev[i + 1] > ev[i])
					total += fan_adapt(s, px, py, k, q, ev[i], ev[i + 1], tol, 0,
							   &e, &nb);
		}
	if (err)
		*err = e;
	if (bad)
		*bad = nb;
	if (nevents)
		*nevents = ne_all;
	return total;
}

int fan_reference_image(const fan_scene *s, double *ref, fan_ref_info *info)
{
	double x1[FAN_REF_GL2], w1[FAN_REF_GL2], x2[FAN_REF_GL2], w2[FAN_REF_GL2];
	fan_quad q;
	uint32_t px, py;
	size_t npix = (size_t)s->w * s->h;
	int r;
	memset(info, 0, sizeof *info);
	r = gauss_legendre(FAN_REF_GL1, x1, w1);
	if (r == 0)
		r = gauss_legendre(FAN_REF_GL2, x2, w2);
	if (r != 0)
		return r;
	q.n1 = FAN_REF_GL1;
	q.x1 = x1;
	q.w1 = w1;
	q.n2 = FAN_REF_GL2;
	q.x2 = x2;
	q.w2 = w2;
	for (py = 0; py < s->h; py++)
		for (px = 0; px < s->w; px++) {
			unsigned ne, nbad;
			double err;
			double v = fan_ref_adaptive(s, px, py, &q, 1e-13, &err, &nbad, &ne);
			if (err > info->max_err)
				info->max_err = err;
			info->unconverged += nbad;
			if (!(v >= -1e-12 && v <= 1.0 + 1e-12)) {
				info->bad_x = px;
				info->bad_y = py;
				info->bad_value = v;
				return QRT_ERANGE;
			}
			ref[(size_t)py * s->w + px] = v;
			info->events += ne;
			if (ne > info->max_events)
				info->max_events = ne;
			if (v > 1e-12 && v < 1.0 - 1e-12)
				info->partly++;
			if (v > 1e-12)
				info->touched++;
			info->mean += v;
		}
	info->mean /= (double)npix;
	return info->unconverged || !(info->max_err < 1e-8) ? QRT_ERANGE : 0;
}
