/* SPDX-License-Identifier: MIT */
/* Tests for the experiment scenes (examples/scenes/): the zone-plate
 * references against each other, the fan's exact coverage against brute
 * force and a conservation law, hard geometric cases, and that a sampler
 * produces exactly the dimensions its scene asks for. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/discrepancy.h"
#include "qrt/optimized.h"
#include "qrt/radical.h"
#include "scenes/fan.h"
#include "scenes/gauss.h"
#include "scenes/measure.h"
#include "scenes/render.h"
#include "scenes/pixel_samples.h"
#include "scenes/tables.h"
#include "scenes/zoneplate.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* ---- zone plate ------------------------------------------------------------ */

/* int_0^x e^{it^2} dt = (sqrt(pi)/2) e^{i pi/4} erf(x e^{-i pi/4}), by mpmath
 * at 40 digits, rounded to double and printed with repr();
 * tests/scipy/experiments_fresnel.py re-derives them from mpmath and checks
 * them against scipy.special.fresnel, whose own error reaches 7e-15 at
 * x = 60. */
static const struct { double x, re, im; } fresnel_kat[] = {
	{ 0.1, 0.09999900000462962, 0.0003333309523885282 },
	{ 1.0, 0.904524237900272, 0.3102683017233811 },
	{ 1.99, 0.4681472504324415, 0.8122120103596547 },
	{ 2.0, 0.4614614624332164, 0.8047764893437561 },
	{ 2.01, 0.4550783681415115, 0.797079560872441 },
	{ 2.5, 0.605307839114868, 0.43051774376752816 },
	{ 3.0, 0.7028635577302688, 0.773562526893769 },
	{ 5.0, 0.6114667663964626, 0.5279172811653224 },
	{ 10.0, 0.6011251848134443, 0.5836708999296233 },
	{ 14.2, 0.6458233374617244, 0.5971198142444847 },
	{ 20.0, 0.6054005995043127, 0.6398160061758329 },
	{ 40.0, 0.6166440990623083, 0.6341397395436768 },
	{ 60.0, 0.6244719188423273, 0.6186153301622103 },
	{ 100.0, 0.6251292347636025, 0.6314179218669337 },
	{ 113.5, 0.6310133578586822, 0.6273122724587802 },
};

static void fresnel_known_values(void **state)
{
	size_t i;
	(void)state;
	for (i = 0; i < N_OF(fresnel_kat); i++) {
		double complex e = zp_fresnel(fresnel_kat[i].x), m = zp_fresnel(-fresnel_kat[i].x);
		assert_true(fabs(creal(e) - fresnel_kat[i].re) < 2e-15);
		assert_true(fabs(cimag(e) - fresnel_kat[i].im) < 2e-15);
		/* odd function */
		assert_true(creal(m) == -creal(e) && cimag(m) == -cimag(e));
	}
	assert_true(zp_fresnel(0.0) == 0.0);
}

/* The series (|x| <= 2) and the continued fraction (|x| > 2) agree where
 * they meet, and the tail falls off like 1/(2x). */
static void fresnel_branches_meet(void **state)
{
	const double complex lim = 0.5 * sqrt(M_PI) * cexp(I * M_PI / 4.0);
	double xs[] = { 1.9, 2.0, 2.1 };
	size_t i;
	(void)state;
	for (i = 0; i < N_OF(xs); i++) {
		double complex series = zp_fresnel(fmin(xs[i], 2.0));
		double complex cf = lim - zp_fresnel_tail(xs[i]);
		if (xs[i] <= 2.0)
			assert_true(cabs(series - cf) < 1e-14);
	}
	assert_true(fabs(cabs(zp_fresnel_tail(1000.0)) - 1.0 / 2000.0) < 1e-9);
	assert_false(isnan(creal(zp_fresnel_tail(2.0000001))));
}

/* Gauss-Legendre nodes integrate polynomials of degree 2n-1 exactly. */
static void gauss_legendre_exact(void **state)
{
	double x[GAUSS_MAX], w[GAUSS_MAX];
	unsigned n, i, d;
	(void)state;
	assert_int_equal(gauss_legendre(0, x, w), QRT_EINVAL);
	assert_int_equal(gauss_legendre(GAUSS_MAX + 1, x, w), QRT_EINVAL);
	for (n = 1; n <= GAUSS_MAX; n++) {
		assert_int_equal(gauss_legendre(n, x, w), 0);
		for (d = 0; d < 2 * n && d <= 30; d++) {
			double sum = 0.0, exact = (d & 1) ? 0.0 : 2.0 / (d + 1.0);
			for (i = 0; i < n; i++)
				sum += w[i] * pow(x[i], (double)d);
			assert_true(fabs(sum - exact) < 1e-13);
		}
	}
}

/* The two pixel references agree everywhere; scenes with a pixel straddling
 * the origin (odd size) and far above Nyquist included. */
static void zoneplate_gl_vs_fresnel(void **state)
{
	static const struct { uint32_t size; double nyq; } cases[] = {
		{ 256, 1.0 }, { 255, 1.0 }, { 64, 4.0 }, { 1, 1.0 }, { 33, 0.25 },
	};
	double x[GAUSS_MAX], w[GAUSS_MAX], x2[GAUSS_MAX], w2[GAUSS_MAX];
	size_t c;
	(void)state;
	gauss_legendre(16, x, w);
	gauss_legendre(24, x2, w2);
	for (c = 0; c < N_OF(cases); c++) {
		zp_scene s;
		uint32_t px, py, step = cases[c].size / 16 + 1;
		memset(&s, 0, sizeof s);
		assert_int_equal(zp_scene_init(&s, cases[c].size, cases[c].size, cases[c].nyq), 0);
		for (py = 0; py < s.h; py += step)
			for (px = 0; px < s.w; px += step) {
				zp_moments g = zp_ref_gl(&s, px, py, 16, x, w);
				zp_moments g2 = zp_ref_gl(&s, px, py, 24, x2, w2);
				zp_moments f = zp_ref_fresnel(&s, px, py);
				double tol = cases[c].nyq > 2.0 ? 1e-9 : 1e-12;
				assert_true(fabs(g.mean - f.mean) < tol);
				assert_true(fabs(g.mean2 - f.mean2) < tol);
				assert_true(fabs(g.mean - g2.mean) < tol);
				assert_true(fabs(g.mean) <= 1.0 && g.mean2 >= 0.0 && g.mean2 <= 1.0);
				assert_true(zp_sigma(g, 16) > 0.0);
			}
	}
}

/* The middle column of an odd-sized image straddles x = 0: its Fresnel
 * interval is E(b) - E(-a); sigma from both references agrees. */
static void zoneplate_origin_pixel(void **state)
{
	double x[GAUSS_MAX], w[GAUSS_MAX];
	zp_scene s;
	zp_moments g, f;
	(void)state;
	gauss_legendre(16, x, w);
	assert_int_equal(zp_scene_init(&s, 5, 5, 1.0), 0);
	g = zp_ref_gl(&s, 2, 2, 16, x, w);
	f = zp_ref_fresnel(&s, 2, 2);
	assert_true(s.x0 + 2 * s.pix < 0.0 && s.x0 + 3 * s.pix > 0.0);
	assert_true(fabs(g.mean - f.mean) < 1e-14);
	assert_true(fabs(zp_sigma(g, 16) - zp_sigma(f, 16)) < 1e-9);
}

static void zoneplate_bad_scenes(void **state)
{
	zp_scene s;
	(void)state;
	assert_int_equal(zp_scene_init(&s, 0, 16, 1.0), QRT_EINVAL);
	assert_int_equal(zp_scene_init(&s, 16, 0, 1.0), QRT_EINVAL);
	assert_int_equal(zp_scene_init(&s, ZP_MAX_SIDE + 1, 16, 1.0), QRT_EINVAL);
	assert_int_equal(zp_scene_init(&s, 16, 16, 0.0), QRT_EINVAL);
	assert_int_equal(zp_scene_init(&s, 16, 16, NAN), QRT_EINVAL);
	assert_int_equal(zp_scene_init(&s, 16, 16, -1.0), QRT_EINVAL);
	assert_int_equal(zp_scene_init(NULL, 16, 16, 1.0), QRT_EINVAL);
	/* every accepted size has pixels of positive area */
	assert_int_equal(zp_scene_init(&s, 1, 1, 0.01), 0);
	assert_true(s.pix > 0.0);
	assert_int_equal(zp_scene_init(&s, ZP_MAX_SIDE, ZP_MAX_SIDE, 64.0), 0);
	assert_true(s.pix > 0.0 && s.x0 + ZP_MAX_SIDE * s.pix > s.x0);
}

/* ---- fan --------------------------------------------------------------------- */

/* The first version's fan (3 blades of 40 degrees from 0.1 to 0.45 of the
 * side, turning 60 degrees): the geometric cases below are chosen on it. */
static fan_scene default_fan(uint32_t size)
{
	fan_scene s;
	fan_params p;
	fan_params_small(&p);
	assert_int_equal(fan_scene_init(&s, size, size, &p), 0);
	return s;
}

/* A fan of the small one's radii with other blades and turn. */
static int make_fan(fan_scene *s, uint32_t size, unsigned blades, double width, double turn)
{
	fan_params p;
	fan_params_small(&p);
	p.blades = blades;
	p.width = width;
	p.turn = turn;
	return fan_scene_init(s, size, size, &p);
}

static double fan_area(const fan_scene *s, uint32_t px, uint32_t py, double t)
{
	double a = 0.0;
	unsigned k;
	for (k = 0; k < s->blades; k++)
		a += fan_blade_area(s, px, py, k, t);
	return a;
}

/* Exact clipped area against point counting on a G x G grid of cell
 * midpoints: the blade's 4 edges cross at most 2G cells each inside a unit
 * pixel, so |count - area| <= 8/G. */
static void fan_area_vs_counting(void **state)
{
	fan_scene s = default_fan(64);
	const uint32_t pix[][2] = { { 40, 32 }, { 40, 31 }, { 50, 40 }, { 32, 32 }, { 35, 45 },
				    { 56, 32 }, { 45, 39 } };
	const double ts[] = { 0.0, 0.25, 0.5, 0.999999, 1.0 };
	const int G = 512;
	size_t p, q;
	(void)state;
	for (p = 0; p < N_OF(pix); p++)
		for (q = 0; q < N_OF(ts); q++) {
			long cnt = 0;
			int i, j;
			double a = fan_area(&s, pix[p][0], pix[p][1], ts[q]);
			for (j = 0; j < G; j++)
				for (i = 0; i < G; i++)
					cnt += fan_covered(&s, pix[p][0] + (i + 0.5) / G,
							   pix[p][1] + (j + 0.5) / G, ts[q]);
			assert_true(a >= -1e-15 && a <= 1.0 + 1e-15);
			assert_true(fabs(a - (double)cnt / ((double)G * G)) <= 8.0 / G);
		}
}

static double gl_ref(const fan_scene *s, uint32_t px, uint32_t py, unsigned n)
{
	double x[GAUSS_MAX], w[GAUSS_MAX];
	gauss_legendre(n, x, w);
	return fan_ref_pixel(s, px, py, n, x, w, NULL);
}

/* The reference against the midpoint rule in t with 20000 steps of the
 * exact area (no breakpoints: kinks cost O(dt^2) = 2.5e-9 per unit slope). */
static void fan_ref_vs_time_steps(void **state)
{
	fan_scene s = default_fan(64);
	/* (40, 32): its bottom edge lies on blade 0's leading edge at t = 0;
	 * (40, 31): just below it; (32, 32): its corner is the rotation centre;
	 * (45, 39), (35, 45), (50, 40): generic blurred pixels */
	const uint32_t pix[][2] = { { 40, 32 }, { 40, 31 }, { 32, 32 }, { 31, 31 },
				    { 45, 39 }, { 35, 45 }, { 50, 40 }, { 20, 50 } };
	const int M = 20000;
	size_t p;
	(void)state;
	for (p = 0; p < N_OF(pix); p++) {
		double ref = gl_ref(&s, pix[p][0], pix[p][1], 8), mid = 0.0;
		double ref2 = gl_ref(&s, pix[p][0], pix[p][1], 16);
		int i;
		for (i = 0; i < M; i++)
			mid += fan_area(&s, pix[p][0], pix[p][1], (i + 0.5) / M);
		mid /= M;
		assert_true(fabs(ref - mid) < 1e-7);
		assert_true(fabs(ref - ref2) < 1e-9);
		assert_true(ref >= 0.0 && ref <= 1.0);
	}
}

/* The adaptive reference (the one the program uses) converges everywhere,
 * also for a fan turning 4 times during the shutter, where one 8-point rule
 * per piece does not, and agrees with the midpoint rule in t. */
static void fan_adaptive_reference(void **state)
{
	double x8[GAUSS_MAX], w8[GAUSS_MAX], x16[GAUSS_MAX], w16[GAUSS_MAX];
	const double turns[] = { M_PI / 3.0, 8.0 * M_PI };
	const uint32_t pix[][2] = { { 40, 32 }, { 32, 32 }, { 45, 39 }, { 35, 45 }, { 56, 30 } };
	fan_quad q;
	size_t c, p;
	(void)state;
	gauss_legendre(8, x8, w8);
	gauss_legendre(16, x16, w16);
	q.n1 = 8; q.x1 = x8; q.w1 = w8;
	q.n2 = 16; q.x2 = x16; q.w2 = w16;
	for (c = 0; c < N_OF(turns); c++) {
		fan_scene s;
		assert_int_equal(make_fan(&s, 64, 3, 40.0 * M_PI / 180.0, turns[c]), 0);
		for (p = 0; p < N_OF(pix); p++) {
			double err = 1.0, mid = 0.0, v;
			unsigned bad = 1;
			int i, M = 40000;
			v = fan_ref_adaptive(&s, pix[p][0], pix[p][1], &q, 1e-13, &err, &bad, NULL);
			assert_int_equal(bad, 0);
			assert_true(err < 1e-11);
			for (i = 0; i < M; i++)
				mid += fan_area(&s, pix[p][0], pix[p][1], (i + 0.5) / M);
			assert_true(fabs(v - mid / M) < 1e-7);
		}
	}
}

/* A fully brute-force 3D count (no clipping, no breakpoints) on a few
 * pixels: stratified midpoints, G x G in space and T in time. */
static void fan_ref_vs_brute_3d(void **state)
{
	fan_scene s = default_fan(64);
	const uint32_t pix[][2] = { { 40, 32 }, { 45, 39 }, { 35, 45 } };
	const int G = 64, T = 128;
	size_t p;
	(void)state;
	for (p = 0; p < N_OF(pix); p++) {
		long cnt = 0;
		int i, j, k;
		for (k = 0; k < T; k++)
			for (j = 0; j < G; j++)
				for (i = 0; i < G; i++)
					cnt += fan_covered(&s, pix[p][0] + (i + 0.5) / G,
							   pix[p][1] + (j + 0.5) / G, (k + 0.5) / T);
		assert_true(fabs(gl_ref(&s, pix[p][0], pix[p][1], 8) -
				 (double)cnt / ((double)G * G * T)) < 8.0 / G);
	}
}

/* Conservation: the blades' area does not change as they turn, so the sum
 * of all pixel values equals B * (1/2)(r1^2 - r0^2) sin(width) exactly
 * (the fan lies inside the image). Checks every pixel and breakpoint. */
static void fan_total_area_conserved(void **state)
{
	const double turns[] = { M_PI / 3.0, 2.0 * M_PI, 0.0, 7.5 };
	size_t q;
	(void)state;
	for (q = 0; q < N_OF(turns); q++) {
		fan_scene s;
		double x[GAUSS_MAX], w[GAUSS_MAX], sum = 0.0, exact;
		uint32_t px, py;
		assert_int_equal(make_fan(&s, 48, 3, 0.7, turns[q]), 0);
		gauss_legendre(8, x, w);
		for (py = 0; py < s.h; py++)
			for (px = 0; px < s.w; px++) {
				double v = fan_ref_pixel(&s, px, py, 8, x, w, NULL);
				assert_true(v >= -1e-12 && v <= 1.0 + 1e-12);
				sum += v;
			}
		exact = 3.0 * 0.5 * (s.r1 * s.r1 - s.r0 * s.r0) * sin(0.7);
		assert_true(fabs(sum - exact) < 1e-8 * exact);
	}
}

/* Breakpoints lie strictly inside (0, 1): t = 0 and t = 1 are the ends of
 * every integration, never duplicated; a fan that does not move has none. */
static void fan_events_inside_shutter(void **state)
{
	fan_scene s = default_fan(64), still;
	double ev[FAN_MAX_EVENTS];
	uint32_t px, py;
	unsigned k, n, i;
	(void)state;
	for (py = 0; py < 64; py++)
		for (px = 0; px < 64; px++)
			for (k = 0; k < 3; k++) {
				n = fan_events(&s, px, py, k, ev);
				assert_true(n <= FAN_MAX_EVENTS);
				for (i = 0; i < n; i++)
					assert_true(ev[i] > 0.0 && ev[i] < 1.0);
			}
	/* blade 0's leading edge lies on the x axis at t = 0: the corners
	 * (cx + m, cy) are on it; that event is at t = 0 itself and dropped */
	n = fan_events(&s, 40, 32, 0, ev);
	for (i = 0; i < n; i++)
		assert_true(ev[i] > 0.0);
	assert_int_equal(make_fan(&still, 64, 3, 0.7, 0.0), 0);
	assert_int_equal(fan_events(&still, 40, 32, 0, ev), 0);
	/* a still fan is exact: area at t = 0 */
	assert_true(fabs(gl_ref(&still, 40, 33, 8) - fan_area(&still, 40, 33, 0.0)) == 0.0);
}

/* A pixel whose centre blade 0's leading edge passes exactly at t = 0.5
 * (by the choice of phase): a line through a square's centre halves it, so
 * the area is exactly 1/2 then; the reference is still exact over t; and
 * the point test puts the blade on the counter-clockwise side of the edge. */
static void fan_edge_through_pixel_centre(void **state)
{
	fan_scene s = default_fan(64);
	const uint32_t px = 45, py = 40;
	double ang = atan2(py + 0.5 - s.cy, px + 0.5 - s.cx), ref, mid = 0.0;
	int i, M = 20000;
	(void)state;
	s.phase = ang - 0.5 * s.omega;
	assert_true(fabs(fan_area(&s, px, py, 0.5) - 0.5) < 1e-12);
	ref = gl_ref(&s, px, py, 8);
	for (i = 0; i < M; i++)
		mid += fan_area(&s, px, py, (i + 0.5) / M);
	assert_true(fabs(ref - mid / M) < 1e-7);
	assert_int_equal(fan_covered(&s, px + 0.5 + 1e-6 * cos(ang + M_PI / 2),
				     py + 0.5 + 1e-6 * sin(ang + M_PI / 2), 0.5), 1);
	assert_int_equal(fan_covered(&s, px + 0.5 + 1e-6 * cos(ang - M_PI / 2),
				     py + 0.5 + 1e-6 * sin(ang - M_PI / 2), 0.5), 0);
}

static void fan_bad_scenes(void **state)
{
	fan_scene s;
	fan_params p;
	(void)state;
	assert_int_equal(make_fan(&s, 64, 3, 0.5, 1.0), 0);
	assert_int_equal(make_fan(&s, 64, 0, 0.5, 1.0), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, FAN_MAX_BLADES + 1, 0.1, 1.0), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, 4, M_PI / 2, 1.0), QRT_EINVAL); /* touching */
	assert_int_equal(make_fan(&s, 64, 1, M_PI, 1.0), QRT_EINVAL);     /* not convex */
	assert_int_equal(make_fan(&s, 64, 3, 0.0, 1.0), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, 3, NAN, 1.0), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, 3, 0.5, -1.0), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, 3, 0.5, NAN), QRT_EINVAL);
	assert_int_equal(make_fan(&s, 64, 3, 0.5, 2 * M_PI * FAN_MAX_TURNS + 1), QRT_EINVAL);
	fan_params_small(&p);
	assert_int_equal(fan_scene_init(&s, 0, 64, &p), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 0, &p), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, FAN_MAX_SIDE + 1, 64, &p), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, NULL), QRT_EINVAL);
	assert_int_equal(fan_scene_init(NULL, 64, 64, &p), QRT_EINVAL);
	p.r0 = 0.0; /* the blade's inner chord would have no length */
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	p.r0 = 0.5;
	p.r1 = 0.5;
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	p.r0 = 0.1;
	p.r1 = FAN_MAX_RADIUS * 1.01;
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	p.r1 = NAN;
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	fan_params_talk(&p, 0);
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	fan_params_talk(&p, 1); /* one blade of 180 degrees is not convex */
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), QRT_EINVAL);
	fan_params_talk(&p, 2);
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), 0);
	assert_int_equal(make_fan(&s, 1, 1, 0.5, 1.0), 0);
}

/* ---- samplers: exactly the scene's dimensions --------------------------------- */

/* Every row of both tables writes exactly spp * dims numbers in [0, 1). */
static void check_rows(const table_row *rows, size_t nrows, unsigned dims)
{
	const double *table;
	struct qrt_optimized_info info;
	size_t t;
	assert_int_equal(qrt_optimized_pattern(16, &table, &info), 0);
	for (t = 0; t < nrows; t++) {
		pixel_sampler S;
		size_t bytes = pixel_sampler_scratch_size(&rows[t].tech, 16), i;
		void *scratch = malloc(bytes ? bytes : 1);
		double buf[16 * PIXEL_MAX_DIMS + 8];
		uint32_t px;
		assert_non_null(scratch);
		assert_int_equal(pixel_sampler_init(&S, &rows[t].tech, dims, 16, 7, table, scratch,
						    bytes), 0);
		assert_int_equal(S.dims, dims);
		for (px = 0; px < 50; px++) {
			for (i = 0; i < N_OF(buf); i++)
				buf[i] = -7.0;
			assert_int_equal(pixel_sampler_fill(&S, px, 3, buf), 0);
			for (i = 0; i < 16 * dims; i++)
				assert_true(buf[i] >= 0.0 && buf[i] < 1.0);
			for (; i < N_OF(buf); i++)
				assert_true(buf[i] == -7.0); /* nothing past spp * dims */
		}
		free(scratch);
	}
}

static void check_dims(unsigned dims)
{
	check_rows(zp_rows, zp_nrows, dims);
	check_rows(fan_rows, fan_nrows, dims);
}

/* "Simulate only the effects a scene calls for": the zone plate asks for 2
 * dimensions and gets exactly 2 per sample; the moving fan 3; a still fan 2. */
static void scenes_ask_only_what_they_need(void **state)
{
	zp_scene z;
	fan_scene f;
	(void)state;
	assert_int_equal(zp_scene_init(&z, 64, 64, 1.0), 0);
	assert_int_equal(z.dims, 2);
	check_dims(z.dims);
	assert_int_equal(make_fan(&f, 64, 3, 0.7, 1.0), 0);
	assert_int_equal(f.dims, 3);
	check_dims(f.dims);
	assert_int_equal(make_fan(&f, 64, 3, 0.7, 0.0), 0);
	assert_int_equal(f.dims, 2);
}

static const pixel_tech t_random = { "random", TECH_SAMPLER, 0, 0, QRT_TECH_INDEPENDENT, 0 };
static const pixel_tech t_jitter = { "jittered", TECH_SAMPLER, 0, 0, QRT_TECH_STRATIFIED, 0 };
static const pixel_tech t_poisson = { "poisson", TECH_POISSON, 0, 0, 0, 0 };

static int is_sampler_qs(const pixel_tech *t)
{
	return t->kind == TECH_SAMPLER && t->technique >= QRT_TECH_QS_HILBERT &&
	       t->technique <= QRT_TECH_QS_XOR;
}

/* One point in each cell of a g x g grid, for n = g * g points (stride
 * doubles apart). */
static void assert_one_per_cell(const double *p, unsigned n, unsigned g, unsigned stride)
{
	int seen[PIXEL_MAX_SPP] = { 0 };
	unsigned i;
	for (i = 0; i < n; i++)
		seen[(int)(p[stride * i] * g) + g * (int)(p[stride * i + 1] * g)]++;
	for (i = 0; i < g * g; i++)
		assert_int_equal(seen[i], 1);
}

/* Stratification that the tables rely on: stratified, random-time and
 * every qs order put one point in every cell of the 4 x 4 grid;
 * unrandomized qs time is the base-2 radical inverse, the same in every
 * pixel; the row-major control is row-major; shifted time (the sampler's
 * qs-*, the controls) is still one value per 1/16 and differs between
 * pixels. */
static void sampler_structure(void **state)
{
	size_t t;
	(void)state;
	for (t = 0; t < fan_nrows; t++) {
		const pixel_tech *tech = &fan_rows[t].tech;
		pixel_sampler S;
		double buf[16 * 3], other[16 * 3];
		int tseen[16] = { 0 }, i;
		int qs = tech->kind == TECH_QS || is_sampler_qs(tech);
		if (!qs && !(tech->kind == TECH_SAMPLER && tech->technique == QRT_TECH_STRATIFIED))
			continue;
		assert_int_equal(pixel_sampler_init(&S, tech, 3, 16, 11, NULL, NULL, 0), 0);
		assert_int_equal(pixel_sampler_fill(&S, 5, 9, buf), 0);
		assert_int_equal(pixel_sampler_fill(&S, 6, 9, other), 0);
		assert_one_per_cell(buf, 16, 4, 3);
		if (!qs)
			continue;
		for (i = 0; i < 16; i++) {
			int c = (int)(buf[3 * i] * 4) + 4 * (int)(buf[3 * i + 1] * 4);
			tseen[(int)(buf[3 * i + 2] * 16)]++;
			if (tech->kind == TECH_QS && tech->rand == RAND_FIXED) {
				assert_true(buf[3 * i + 2] == qrt_radical_inverse(0, (uint64_t)i));
				assert_true(other[3 * i + 2] == buf[3 * i + 2]);
			} else {
				assert_true(other[3 * i + 2] != buf[3 * i + 2]);
			}
			if (tech->map == MAP_ROWMAJOR)
				assert_int_equal(c, i);
		}
		for (i = 0; i < 16; i++)
			assert_int_equal(tseen[i], tech->kind == TECH_QS && tech->rand == RAND_OWEN ? tseen[i] : 1);
	}
	{
		pixel_sampler S;
		const pixel_tech qs = { "qs", TECH_QS, QRT_MAP_HILBERT, RAND_FIXED, 0, 0 };
		assert_int_equal(pixel_sampler_init(&S, &qs, 3, 15, 1, NULL, NULL, 0), QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &t_jitter, 3, 15, 1, NULL, NULL, 0), 0);
		assert_int_equal(pixel_sampler_init(&S, &t_random, 1, 16, 1, NULL, NULL, 0),
				 QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &t_random, 2, 0, 1, NULL, NULL, 0),
				 QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &t_random, 2, PIXEL_MAX_SPP + 1, 1, NULL,
						    NULL, 0), QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &t_poisson, 2, 16, 1, NULL, NULL, 0),
				 QRT_ENOSPC);
	}
	{
		/* a fixed table is used as given, and must lie in [0,1)^2 */
		const pixel_tech tab = { "table", TECH_TABLE, 0, 0, 0, 0 };
		double pts[8] = { 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8 }, out[8];
		pixel_sampler S;
		int i;
		assert_int_equal(pixel_sampler_init(&S, &tab, 2, 4, 1, NULL, NULL, 0), QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &tab, 2, 4, 1, pts, NULL, 0), 0);
		assert_int_equal(pixel_sampler_fill(&S, 9, 9, out), 0);
		for (i = 0; i < 8; i++)
			assert_true(out[i] == pts[i]);
		pts[5] = 1.0;
		assert_int_equal(pixel_sampler_init(&S, &tab, 2, 4, 1, pts, NULL, 0), QRT_EINVAL);
		pts[5] = -0.0;
		assert_int_equal(pixel_sampler_init(&S, &tab, 2, 4, 1, pts, NULL, 0), 0);
		pts[5] = NAN;
		assert_int_equal(pixel_sampler_init(&S, &tab, 2, 4, 1, pts, NULL, 0), QRT_EINVAL);
	}
}

/* The randomizations keep what each set is made for, and are per pixel:
 *  - hammersley shifted: each coordinate still has one value in every
 *    1/N stratum (the lattice {k/N} moved on the circle), N = 16;
 *  - hammersley Owen: a (0,4,2)-net, one point in every elementary interval
 *    of area 1/16 of each shape 1x16, 2x8, 4x4, 8x2, 16x1 (Owen scrambling
 *    keeps the net property); Owen needs N a power of 2;
 *  - optimized under the 8 symmetries of the square: the same edge
 *    discrepancy as the table, which a toroidal shift does not keep;
 *  - the randomizations that do not apply are refused. */
static void randomizations_keep_structure(void **state)
{
	const pixel_tech shift = { "h", TECH_HAMMERSLEY, 0, RAND_SHIFT, 0, 0 };
	const pixel_tech owen = { "h", TECH_HAMMERSLEY, 0, RAND_OWEN, 0, 0 };
	const pixel_tech fixed = { "h", TECH_HAMMERSLEY, 0, RAND_FIXED, 0, 0 };
	const pixel_tech sym = { "o", TECH_TABLE, 0, RAND_SYMMETRY, 0, 0 };
	const pixel_tech oshift = { "o", TECH_SAMPLER, 0, RAND_FIXED, QRT_TECH_OPTIMIZED, 0 };
	const double *table;
	struct qrt_optimized_info info;
	pixel_sampler S;
	double a[32], b[32], d_table, d, d_shift_max = 0.0;
	size_t bytes = qrt_discrepancy_edge_scratch_size(16);
	void *scratch = malloc(bytes);
	uint32_t px;
	int i, k;
	(void)state;
	assert_non_null(scratch);
	assert_int_equal(pixel_sampler_init(&S, &shift, 2, 16, 3, NULL, NULL, 0), 0);
	assert_int_equal(pixel_sampler_fill(&S, 1, 2, a), 0);
	assert_int_equal(pixel_sampler_fill(&S, 2, 1, b), 0);
	for (k = 0; k < 2; k++) {
		int seen[16] = { 0 };
		for (i = 0; i < 16; i++)
			seen[(int)(a[2 * i + k] * 16)]++;
		for (i = 0; i < 16; i++)
			assert_int_equal(seen[i], 1);
	}
	assert_true(a[0] != b[0] && a[1] != b[1]); /* another shift in another pixel */
	assert_int_equal(pixel_sampler_init(&S, &owen, 2, 16, 3, NULL, NULL, 0), 0);
	for (px = 0; px < 8; px++) {
		assert_int_equal(pixel_sampler_fill(&S, px, 0, a), 0);
		for (k = 0; k <= 4; k++) {
			int seen[16] = { 0 }, nx = 1 << k, ny = 16 >> k;
			for (i = 0; i < 16; i++)
				seen[(int)(a[2 * i] * nx) + nx * (int)(a[2 * i + 1] * ny)]++;
			for (i = 0; i < 16; i++)
				assert_int_equal(seen[i], 1);
		}
	}
	assert_int_equal(pixel_sampler_init(&S, &owen, 2, 9, 3, NULL, NULL, 0), QRT_EINVAL);
	assert_int_equal(pixel_sampler_init(&S, &fixed, 2, 9, 3, NULL, NULL, 0), 0);

	assert_int_equal(qrt_optimized_pattern(16, &table, &info), 0);
	assert_int_equal(qrt_discrepancy_edge(table, 16, scratch, bytes, &d_table), 0);
	assert_int_equal(pixel_sampler_init(&S, &sym, 2, 16, 3, table, NULL, 0), 0);
	for (px = 0; px < 12; px++) {
		assert_int_equal(pixel_sampler_fill(&S, px, 5, a), 0);
		assert_int_equal(qrt_discrepancy_edge(a, 16, scratch, bytes, &d), 0);
		assert_true(fabs(d - d_table) < 1e-12);
	}
	assert_int_equal(pixel_sampler_init(&S, &oshift, 2, 16, 3, table, NULL, 0), 0);
	for (px = 0; px < 12; px++) {
		assert_int_equal(pixel_sampler_fill(&S, px, 5, a), 0);
		assert_int_equal(qrt_discrepancy_edge(a, 16, scratch, bytes, &d), 0);
		if (d > d_shift_max)
			d_shift_max = d;
	}
	assert_true(d_shift_max > 1.5 * d_table);
	{
		const pixel_tech bad[] = {
			{ "x", TECH_TABLE, 0, RAND_OWEN, 0, 0 },
			{ "x", TECH_SAMPLER, 0, RAND_CENTRED, QRT_TECH_STRATIFIED, 0 },
			{ "x", TECH_SAMPLER, 0, RAND_SHIFT, QRT_TECH_QS_XOR, 0 },
			{ "x", TECH_SAMPLER, 0, RAND_FIXED, QRT_TECH_COUNT, 0 },
			{ "x", TECH_HAMMERSLEY, 0, RAND_SYMMETRY, 0, 0 },
			{ "x", TECH_QS, 99, RAND_SHIFT, 0, 0 },
			{ "x", TECH_QS, QRT_MAP_XOR, 17, 0, 0 },
		};
		const pixel_tech qsx = { "x", TECH_SAMPLER, 0, RAND_FIXED, QRT_TECH_QS_XOR, 0 };
		for (k = 0; k < (int)N_OF(bad); k++)
			assert_int_equal(pixel_sampler_init(&S, &bad[k], 2, 16, 3, table, NULL, 0),
					 QRT_EINVAL);
		/* the sampler's techniques: pixel and time, and the counts they take */
		assert_int_equal(pixel_sampler_init(&S, &qsx, 4, 16, 3, NULL, NULL, 0), QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &qsx, 3, 8, 3, NULL, NULL, 0), QRT_ERANGE);
		assert_int_equal(pixel_sampler_init(&S, &oshift, 2, 512, 3, NULL, NULL, 0),
				 QRT_ERANGE);
	}
	free(scratch);
}

/* ---- the talk's fan, tiny shutters, the reference's shortcuts ------------------ */

/* The triangle wave of the derivation: the fraction of the shutter for
 * which the point at angle theta is on a blade, for equal blades and gaps
 * of width w turning w, blade 0's leading edge at angle 0 at t = 0. */
static double triangle_coverage(double theta, double w)
{
	double phi = fmod(theta, 2.0 * w);
	if (phi < 0.0)
		phi += 2.0 * w;
	return phi < w ? phi / w : 2.0 - phi / w;
}

/* docs/experiments.md derives the talk's fan: every point between r0 and
 * r1 cos(w/2) is covered for a fraction of the shutter that is a triangle
 * wave of its angle. The exact reference must equal that wave averaged over
 * the pixel (a 256 x 256 midpoint rule here: the wave is continuous with
 * kinks, so the rule is good to about 1e-4), in pixels all over the frame
 * including the corners; and the pixels' values must spread uniformly over
 * [0, 1] (their mean 1/2, the mean of v(1 - v) 1/6 as the derivation
 * uses), which holds for 5 blades and not for 3 in the corners. */
static void fan_talk_geometry(void **state)
{
	const uint32_t pix[][2] = { { 40, 32 }, { 63, 63 }, { 0, 0 }, { 0, 63 }, { 50, 10 },
				    { 33, 40 }, { 20, 45 }, { 60, 31 } };
	double x[GAUSS_MAX], w[GAUSS_MAX];
	fan_scene s;
	fan_params p;
	fan_quad q;
	size_t i;
	const int G = 128;
	(void)state;
	gauss_legendre(8, x, w);
	fan_params_talk(&p, FAN_TALK_BLADES);
	assert_int_equal(fan_scene_init(&s, 64, 64, &p), 0);
	assert_true(fabs(s.width - M_PI / 5.0) < 1e-15 && s.omega == s.width);
	assert_true(s.r1 * cos(0.5 * s.width) >= sqrt(2.0) * 32.0); /* covers the corners */
	for (i = 0; i < N_OF(pix); i++) {
		double ref = fan_ref_pixel(&s, pix[i][0], pix[i][1], 8, x, w, NULL), avg = 0.0;
		int a, b;
		for (b = 0; b < G; b++)
			for (a = 0; a < G; a++) {
				double X = pix[i][0] + (a + 0.5) / G - s.cx;
				double Y = pix[i][1] + (b + 0.5) / G - s.cy;
				avg += triangle_coverage(atan2(Y, X), s.width);
			}
		avg /= (double)G * G;
		assert_true(fabs(ref - avg) < 1e-4);
	}
	{
		double *ref = malloc(32 * 32 * sizeof *ref), m = 0.0, v = 0.0;
		fan_ref_info info;
		size_t k;
		assert_non_null(ref);
		assert_int_equal(fan_scene_init(&s, 32, 32, &p), 0);
		assert_int_equal(fan_reference_image(&s, ref, &info), 0);
		for (k = 0; k < 32 * 32; k++) {
			m += ref[k];
			v += ref[k] * (1.0 - ref[k]);
		}
		m /= 32 * 32;
		v /= 32 * 32;
		assert_true(fabs(m - 0.5) < 0.01);
		assert_true(fabs(v - 1.0 / 6.0) < 0.01);
		free(ref);
	}
	(void)q;
}

/* fan_ref_adaptive skips blades whose swept wedge misses the pixel
 * (fan_blade_sweeps): such a blade's area in the pixel is exactly 0 at
 * every time of the shutter (26 times and every breakpoint here), on the
 * talk's fan, the small one, one turning 4 times and one centred on a pixel
 * centre (odd size); and on the talk's fan the adaptive reference agrees
 * with the plain rule (fan_ref_pixel, no skipping) on every pixel to the
 * plain rule's own error, 1e-6. */
static void fan_skipped_blades_add_nothing(void **state)
{
	double x8[GAUSS_MAX], w8[GAUSS_MAX], x16[GAUSS_MAX], w16[GAUSS_MAX], ev[FAN_MAX_EVENTS];
	fan_quad q;
	int c;
	(void)state;
	gauss_legendre(8, x8, w8);
	gauss_legendre(16, x16, w16);
	q.n1 = 8; q.x1 = x8; q.w1 = w8;
	q.n2 = 16; q.x2 = x16; q.w2 = w16;
	for (c = 0; c < 4; c++) {
		fan_scene s;
		fan_params p;
		uint32_t px, py, size = c == 3 ? 17 : 16;
		unsigned k, skipped = 0;
		if (c == 0 || c == 3)
			fan_params_talk(&p, FAN_TALK_BLADES);
		else
			fan_params_small(&p);
		if (c == 2)
			p.turn = 8.0 * M_PI;
		assert_int_equal(fan_scene_init(&s, size, size, &p), 0);
		for (py = 0; py < size; py++)
			for (px = 0; px < size; px++) {
				if (c == 0) {
					double a = fan_ref_adaptive(&s, px, py, &q, 1e-13, NULL, NULL,
								    NULL);
					double b = fan_ref_pixel(&s, px, py, 16, x16, w16, NULL);
					assert_true(fabs(a - b) < 1e-6);
				}
				for (k = 0; k < s.blades; k++) {
					unsigned n, i;
					if (fan_blade_sweeps(&s, px, py, k))
						continue;
					skipped++;
					for (i = 0; i <= 25; i++)
						assert_true(fan_blade_area(&s, px, py, k, i / 25.0) == 0.0);
					n = fan_events(&s, px, py, k, ev);
					for (i = 0; i < n; i++)
						assert_true(fan_blade_area(&s, px, py, k, ev[i]) == 0.0);
				}
			}
		if (c != 2)
			assert_true(skipped > size * size); /* the shortcut is taken */
	}
}

/* Shutters of 1e-12 and 1e-300 degrees, and the smallest subnormal turn,
 * converge to the still fan: the pixel values equal the still fan's to
 * 1e-12, and a render with random time gives the still fan's render. */
static void fan_tiny_shutter_is_still(void **state)
{
	const double turns[] = { 1e-12 * M_PI / 180.0, 1e-300 * M_PI / 180.0, 4.9e-324 };
	fan_scene still, s;
	fan_params p;
	fan_ref_info info;
	double *a = malloc(32 * 32 * sizeof *a), *b = malloc(32 * 32 * sizeof *b);
	double *ea = malloc(32 * 32 * sizeof *ea), *eb = malloc(32 * 32 * sizeof *eb);
	double pts[16 * PIXEL_MAX_DIMS];
	size_t c, k;
	(void)state;
	assert_true(a && b && ea && eb);
	fan_params_talk(&p, FAN_TALK_BLADES);
	p.turn = 0.0;
	assert_int_equal(fan_scene_init(&still, 32, 32, &p), 0);
	assert_int_equal(still.dims, 2);
	assert_int_equal(fan_reference_image(&still, a, &info), 0);
	{
		pixel_sampler S;
		assert_int_equal(pixel_sampler_init(&S, &t_jitter, 2, 16, 5, NULL, NULL, 0), 0);
		assert_int_equal(render_fan(&still, &S, pts, ea), 0);
	}
	for (c = 0; c < N_OF(turns); c++) {
		pixel_sampler S;
		assert_true(turns[c] > 0.0);
		p.turn = turns[c];
		assert_int_equal(fan_scene_init(&s, 32, 32, &p), 0);
		assert_int_equal(s.dims, 3);
		assert_int_equal(fan_reference_image(&s, b, &info), 0);
		for (k = 0; k < 32 * 32; k++)
			assert_true(fabs(a[k] - b[k]) < 1e-12);
		assert_int_equal(pixel_sampler_init(&S, &t_jitter, 3, 16, 5, NULL, NULL, 0), 0);
		assert_int_equal(render_fan(&s, &S, pts, eb), 0);
		for (k = 0; k < 32 * 32; k++)
			assert_true(ea[k] == eb[k]);
	}
	free(a);
	free(b);
	free(ea);
	free(eb);
}

/* ---- the zone plate above 4 x Nyquist; Poisson-disk that cannot ------------ */

/* Gauss-Legendre over a whole pixel fails first at high frequency; the
 * Fresnel product does not. At K = 8, 16 and 64 the reference image is the
 * Fresnel product and agrees with GL16 on ceil(K/2)^2 squares per pixel to
 * 1e-11 (32x32 pixels), where from K = 16 on one GL16 per pixel is off by far
 * more. */
static void zoneplate_high_frequency(void **state)
{
	const double ks[] = { 8.0, 16.0, 64.0 };
	double x[GAUSS_MAX], w[GAUSS_MAX];
	double *mean = malloc(32 * 32 * sizeof *mean), *mean2 = malloc(32 * 32 * sizeof *mean2);
	size_t c;
	(void)state;
	assert_true(mean && mean2);
	gauss_legendre(16, x, w);
	for (c = 0; c < N_OF(ks); c++) {
		zp_scene s;
		zp_check chk;
		double worst_single = 0.0;
		uint32_t px;
		assert_int_equal(zp_scene_init(&s, 32, 32, ks[c]), 0);
		assert_int_equal(zp_reference_image(&s, mean, mean2, 1e5, &chk), 0);
		assert_int_equal(chk.sub, (unsigned)ceil(ks[c] / 2.0));
		assert_true(chk.checked >= 16);
		assert_true(chk.d_mean < 1e-11 && chk.d_mean2 < 1e-11);
		for (px = 0; px < 32; px += 5) {
			zp_moments g = zp_ref_gl(&s, px, 31 - px / 2, 16, x, w);
			double d = fabs(g.mean - mean[(size_t)(31 - px / 2) * 32 + px]);
			if (d > worst_single)
				worst_single = d;
		}
		if (ks[c] >= 16.0)
			assert_true(worst_single > 1e-6); /* why the composite check is needed */
	}
	free(mean);
	free(mean2);
}

/* At 256 samples per pixel dart throwing on the torus at 0.75 of the
 * packing distance stops short: the pixel says so (QRT_ETIMEDOUT) instead
 * of returning fewer points, and a technique that can reach the count
 * still runs. */
static void poisson_cannot_reach_256(void **state)
{
	pixel_sampler S;
	const pixel_tech t_torus = { "poisson-torus", TECH_POISSON_TORUS, 0, 0, 0, 0 };
	size_t bytes = pixel_sampler_scratch_size(&t_torus, 256);
	void *scratch = malloc(bytes);
	double *out = malloc(256 * 2 * sizeof *out);
	(void)state;
	assert_true(scratch && out);
	assert_int_equal(pixel_sampler_init(&S, &t_torus, 2, 256, 1, NULL, scratch, bytes), 0);
	/* pixel (4, 0) at seed 1: all 64 tries stop short (pixels 0-3 reach
	 * 256 points after 9-34 tries) */
	assert_int_equal(pixel_sampler_fill(&S, 4, 0, out), QRT_ETIMEDOUT);
	assert_int_equal(S.poisson_retries, PIXEL_POISSON_TRIES);
	assert_int_equal(pixel_sampler_init(&S, &t_jitter, 2, 256, 1, NULL, NULL, 0), 0);
	assert_int_equal(pixel_sampler_fill(&S, 0, 0, out), 0);
	free(scratch);
	free(out);
}

/* ---- measures ------------------------------------------------------------------ */

/* The block RMS and the slope on fields whose answers are known. */
static void measures_known_fields(void **state)
{
	double est[16 * 16], ref[16 * 16], xs[5], ys[5];
	err_stats st;
	int i, j;
	(void)state;
	/* a checkerboard of +-1: RMS 1, every block mean 0 */
	for (j = 0; j < 16; j++)
		for (i = 0; i < 16; i++) {
			ref[j * 16 + i] = 0.5;
			est[j * 16 + i] = 0.5 + (((i + j) & 1) ? 1.0 : -1.0);
		}
	measure_error(est, ref, 16, 16, NULL, &st);
	assert_true(st.rms == 1.0 && st.max == 1.0);
	for (i = 1; i < MEASURE_BLOCKS; i++)
		assert_true(st.block[i] == 0.0);
	assert_true(measure_lowfreq(&st, 3) == 0.0);
	/* a constant error c: every block mean is c, lowfreq(k) = k^2 */
	for (j = 0; j < 16 * 16; j++)
		est[j] = ref[j] - 0.25;
	measure_error(est, ref, 16, 16, NULL, &st);
	for (i = 0; i < MEASURE_BLOCKS; i++)
		assert_true(st.block[i] == 0.25);
	assert_true(measure_lowfreq(&st, 3) == 64.0);
	/* only whole blocks count: a 12 x 12 image has one 8 x 8 block */
	for (j = 0; j < 12 * 12; j++)
		est[j] = ref[j] + ((j % 12) < 8 && (j / 12) < 8 ? 1.0 : 5.0);
	measure_error(est, ref, 12, 12, NULL, &st);
	assert_true(st.block[3] == 1.0);
	measure_error(est, ref, 4, 4, NULL, &st);
	assert_true(isnan(st.block[3]));
	/* y = 3 x^-0.5 has slope -0.5; non-positive and NaN points are left out */
	for (i = 0; i < 5; i++) {
		xs[i] = pow(4.0, i + 1);
		ys[i] = 3.0 / sqrt(xs[i]);
	}
	assert_true(fabs(measure_loglog_slope(xs, ys, 5) + 0.5) < 1e-12);
	ys[4] = NAN;
	ys[3] = 0.0;
	assert_true(fabs(measure_loglog_slope(xs, ys, 5) + 0.5) < 1e-12);
	assert_true(isnan(measure_loglog_slope(xs, ys, 1)));
	xs[1] = xs[0];
	assert_true(isnan(measure_loglog_slope(xs, ys, 2)));
}

/* ---- the tables, pinned ------------------------------------------------------ */

/*
 * Both experiments at 64x64, seed 1, every row of both tables, against the
 * RMS each gave when its row was written (zoneplate --size 64 --nyq 2 and
 * spinfan --size 64, --no-timing, print them; the rows drawn through
 * qrt/sampler.h were pinned again when they moved to it, by 0.3-1.8%),
 * within 3%: a sampler change that moves a row by more than the few percent
 * that a new random stream moves it at 4096 pixels shows here. Then the
 * order the talk's argument rests on.
 */
static const struct { const char *name; double rms; } zp_pinned[] = {
	{ "random", 0.1566 },           { "jittered", 0.0638 },
	{ "poisson", 0.0741 },          { "poisson-torus", 0.0659 },
	{ "hammersley", 0.0470 },       { "hammersley-owen", 0.0433 },
	{ "hammersley-fixed", 0.0666 }, { "hammersley-centred", 0.0607 },
	{ "bestcand", 0.0826 },         { "cmj", 0.0438 },
	{ "sobol", 0.0473 },            { "halton", 0.0710 },
	{ "pmj02", 0.0420 },            { "optimized", 0.0182 },
	{ "optimized-shift", 0.0593 },  { "optimized-fixed", 0.0177 },
};
static const struct { const char *name; double rms; } fan_pinned[] = {
	{ "random", 0.1024 },           { "random-time", 0.1022 },
	{ "hammersley", 0.0433 },       { "hammersley-owen", 0.0422 },
	{ "hammersley-fixed", 0.0799 }, { "qs-hilbert", 0.0335 },
	{ "qs-morton", 0.0339 },        { "qs-gray", 0.0333 },
	{ "qs-xor", 0.0336 },           { "qs-row-major", 0.0344 },
	{ "qs-random-order", 0.0341 },  { "qs-hilbert-owen", 0.0312 },
	{ "qs-xor-owen", 0.0318 },      { "qs-hilbert-fixed", 0.0416 },
	{ "qs-morton-fixed", 0.0422 },  { "qs-gray-fixed", 0.0414 },
	{ "qs-xor-fixed", 0.0419 },     { "qs-row-major-fixed", 0.0439 },
	{ "qs-random-order-fixed", 0.0419 },
	{ "stratified", 0.0335 },       { "cmj", 0.0337 },
	{ "sobol", 0.0335 },            { "halton", 0.0454 },
	{ "pmj02", 0.0337 },
};
#define PIN_TOL 0.03

static double pinned_rms(const char *name, int fan)
{
	size_t i;
	if (fan) {
		for (i = 0; i < N_OF(fan_pinned); i++)
			if (!strcmp(fan_pinned[i].name, name))
				return fan_pinned[i].rms;
	} else {
		for (i = 0; i < N_OF(zp_pinned); i++)
			if (!strcmp(zp_pinned[i].name, name))
				return zp_pinned[i].rms;
	}
	return NAN;
}

static void check_pin(const char *name, double rms, int fan)
{
	double want = pinned_rms(name, fan);
	if (!(fabs(rms / want - 1.0) <= PIN_TOL)) {
		print_message("%s %s: RMS %.5f, pinned %.4f\n", fan ? "spinfan" : "zoneplate", name,
			      rms, want);
		fail();
	}
}

static double zp_row_rms(const zp_scene *sc, const double *ref, const char *name, double *est,
			 double *pts)
{
	const table_row *row = table_find(zp_rows, zp_nrows, name);
	const double *table = NULL;
	struct qrt_optimized_info info;
	pixel_sampler S;
	err_stats st;
	size_t bytes;
	void *scratch;
	assert_non_null(row);
	bytes = pixel_sampler_scratch_size(&row->tech, 16);
	scratch = malloc(bytes ? bytes : 1);
	assert_non_null(scratch);
	if (row->tech.kind == TECH_TABLE)
		assert_int_equal(qrt_optimized_pattern(16, &table, &info), 0);
	assert_int_equal(pixel_sampler_init(&S, &row->tech, sc->dims, 16, 1, table, scratch, bytes),
			 0);
	assert_int_equal(render_zoneplate(sc, &S, pts, est), 0);
	measure_error(est, ref, sc->w, sc->h, NULL, &st);
	free(scratch);
	return st.rms;
}

static void zoneplate_rows_pinned(void **state)
{
	zp_scene sc;
	zp_check chk;
	double *ref = malloc(64 * 64 * sizeof *ref), *est = malloc(64 * 64 * sizeof *est);
	double pts[16 * PIXEL_MAX_DIMS];
	size_t t;
	(void)state;
	assert_non_null(ref);
	assert_non_null(est);
	assert_int_equal(zp_scene_init(&sc, 64, 64, 2.0), 0);
	assert_int_equal(zp_reference_image(&sc, ref, NULL, ZP_CHECK_BUDGET, &chk), 0);
	assert_true(chk.checked == 64 * 64 && chk.d_mean < 1e-12);
	for (t = 0; t < zp_nrows; t++)
		check_pin(zp_rows[t].tech.name,
			  zp_row_rms(&sc, ref, zp_rows[t].tech.name, est, pts), 0);
	for (t = 0; t < N_OF(zp_pinned); t++)
		assert_non_null(table_find(zp_rows, zp_nrows, zp_pinned[t].name));
	/* slide 34's order, with CMJ (not in the talk) where it falls */
	assert_true(zp_row_rms(&sc, ref, "optimized", est, pts) <
		    zp_row_rms(&sc, ref, "cmj", est, pts));
	assert_true(zp_row_rms(&sc, ref, "cmj", est, pts) <
		    zp_row_rms(&sc, ref, "jittered", est, pts));
	assert_true(zp_row_rms(&sc, ref, "jittered", est, pts) <
		    zp_row_rms(&sc, ref, "random", est, pts));
	free(ref);
	free(est);
}

static double fan_row_rms(const fan_scene *sc, const double *ref, const char *name,
			  double *est, double *pts)
{
	const table_row *row = table_find(fan_rows, fan_nrows, name);
	pixel_sampler S;
	err_stats st;
	assert_non_null(row);
	assert_int_equal(pixel_sampler_init(&S, &row->tech, sc->dims, 16, 1, NULL, NULL, 0), 0);
	assert_int_equal(render_fan(sc, &S, pts, est), 0);
	measure_error(est, ref, sc->w, sc->h, NULL, &st);
	return st.rms;
}

static void spinfan_rows_pinned(void **state)
{
	fan_scene sc;
	fan_params p;
	fan_ref_info info;
	double *ref = malloc(64 * 64 * sizeof *ref), *est = malloc(64 * 64 * sizeof *est);
	double pts[16 * PIXEL_MAX_DIMS], rt;
	size_t t;
	(void)state;
	assert_non_null(ref);
	assert_non_null(est);
	fan_params_talk(&p, FAN_TALK_BLADES);
	assert_int_equal(fan_scene_init(&sc, 64, 64, &p), 0);
	assert_int_equal(fan_reference_image(&sc, ref, &info), 0);
	for (t = 0; t < fan_nrows; t++)
		check_pin(fan_rows[t].tech.name,
			  fan_row_rms(&sc, ref, fan_rows[t].tech.name, est, pts), 1);
	for (t = 0; t < N_OF(fan_pinned); t++)
		assert_non_null(table_find(fan_rows, fan_nrows, fan_pinned[t].name));
	/* slide 41's order */
	rt = fan_row_rms(&sc, ref, "random-time", est, pts);
	assert_true(fan_row_rms(&sc, ref, "qs-hilbert", est, pts) <
		    fan_row_rms(&sc, ref, "hammersley", est, pts));
	assert_true(fan_row_rms(&sc, ref, "qs-xor", est, pts) <
		    fan_row_rms(&sc, ref, "hammersley", est, pts));
	assert_true(fan_row_rms(&sc, ref, "hammersley", est, pts) < rt);
	/* the derivation: random time gives sqrt(f / 96) over the image, f the
	 * fraction of pixels the fan touches; 3.5 standard errors of an RMS
	 * over 4096 pixels is 4% */
	assert_true(fabs(rt / sqrt((double)info.touched / (64.0 * 64.0) / 96.0) - 1.0) < 0.04);
	free(ref);
	free(est);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(fresnel_known_values),
		cmocka_unit_test(fresnel_branches_meet),
		cmocka_unit_test(gauss_legendre_exact),
		cmocka_unit_test(zoneplate_gl_vs_fresnel),
		cmocka_unit_test(zoneplate_origin_pixel),
		cmocka_unit_test(zoneplate_bad_scenes),
		cmocka_unit_test(fan_area_vs_counting),
		cmocka_unit_test(fan_ref_vs_time_steps),
		cmocka_unit_test(fan_adaptive_reference),
		cmocka_unit_test(fan_ref_vs_brute_3d),
		cmocka_unit_test(fan_total_area_conserved),
		cmocka_unit_test(fan_events_inside_shutter),
		cmocka_unit_test(fan_edge_through_pixel_centre),
		cmocka_unit_test(fan_bad_scenes),
		cmocka_unit_test(scenes_ask_only_what_they_need),
		cmocka_unit_test(sampler_structure),
		cmocka_unit_test(randomizations_keep_structure),
		cmocka_unit_test(fan_talk_geometry),
		cmocka_unit_test(fan_skipped_blades_add_nothing),
		cmocka_unit_test(fan_tiny_shutter_is_still),
		cmocka_unit_test(zoneplate_high_frequency),
		cmocka_unit_test(poisson_cannot_reach_256),
		cmocka_unit_test(measures_known_fields),
		cmocka_unit_test(zoneplate_rows_pinned),
		cmocka_unit_test(spinfan_rows_pinned),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
