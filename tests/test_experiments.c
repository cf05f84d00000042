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

#include "scenes/fan.h"
#include "scenes/sampling.h"
#include "scenes/zoneplate.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* ---- zone plate ------------------------------------------------------------ */

/* Values from SciPy (scipy.special.fresnel, rescaled: int_0^x e^{it^2} dt =
 * sqrt(pi/2) (C + iS)(x sqrt(2/pi))), printed with repr(). */
static const struct { double x, re, im; } fresnel_kat[] = {
	{ 0.1, 0.09999900000462963, 0.00033333095238852824 },
	{ 1.0, 0.9045242379002719, 0.31026830172338116 },
	{ 1.99, 0.4681472504324414, 0.8122120103596543 },
	{ 2.0, 0.46146146243321634, 0.8047764893437559 },
	{ 2.01, 0.4550783681415113, 0.7970795608724408 },
	{ 2.5, 0.6053078391148679, 0.43051774376752805 },
	{ 3.0, 0.7028635577302684, 0.773562526893769 },
	{ 5.0, 0.6114667663964626, 0.5279172811653223 },
	{ 10.0, 0.6011251848134442, 0.5836708999296233 },
	{ 14.2, 0.6458233374617245, 0.5971198142444848 },
	{ 20.0, 0.6054005995043126, 0.6398160061758329 },
	{ 40.0, 0.6166440990623083, 0.6341397395436768 },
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
	double x[ZP_GL_MAX], w[ZP_GL_MAX];
	unsigned n, i, d;
	(void)state;
	assert_int_equal(zp_gauss_legendre(0, x, w), QRT_EINVAL);
	assert_int_equal(zp_gauss_legendre(ZP_GL_MAX + 1, x, w), QRT_EINVAL);
	for (n = 1; n <= ZP_GL_MAX; n++) {
		assert_int_equal(zp_gauss_legendre(n, x, w), 0);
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
	double x[ZP_GL_MAX], w[ZP_GL_MAX], x2[ZP_GL_MAX], w2[ZP_GL_MAX];
	size_t c;
	(void)state;
	zp_gauss_legendre(16, x, w);
	zp_gauss_legendre(24, x2, w2);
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
	double x[ZP_GL_MAX], w[ZP_GL_MAX];
	zp_scene s;
	zp_moments g, f;
	(void)state;
	zp_gauss_legendre(16, x, w);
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

static fan_scene default_fan(uint32_t size)
{
	fan_scene s;
	assert_int_equal(fan_scene_init(&s, size, size, 3, 40.0 * M_PI / 180.0, M_PI / 3.0), 0);
	return s;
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
	double x[ZP_GL_MAX], w[ZP_GL_MAX];
	zp_gauss_legendre(n, x, w);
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
	double x8[ZP_GL_MAX], w8[ZP_GL_MAX], x16[ZP_GL_MAX], w16[ZP_GL_MAX];
	const double turns[] = { M_PI / 3.0, 8.0 * M_PI };
	const uint32_t pix[][2] = { { 40, 32 }, { 32, 32 }, { 45, 39 }, { 35, 45 }, { 56, 30 } };
	fan_quad q;
	size_t c, p;
	(void)state;
	zp_gauss_legendre(8, x8, w8);
	zp_gauss_legendre(16, x16, w16);
	q.n1 = 8; q.x1 = x8; q.w1 = w8;
	q.n2 = 16; q.x2 = x16; q.w2 = w16;
	for (c = 0; c < N_OF(turns); c++) {
		fan_scene s;
		assert_int_equal(fan_scene_init(&s, 64, 64, 3, 40.0 * M_PI / 180.0, turns[c]), 0);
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
		double x[ZP_GL_MAX], w[ZP_GL_MAX], sum = 0.0, exact;
		uint32_t px, py;
		assert_int_equal(fan_scene_init(&s, 48, 48, 3, 0.7, turns[q]), 0);
		zp_gauss_legendre(8, x, w);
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
	assert_int_equal(fan_scene_init(&still, 64, 64, 3, 0.7, 0.0), 0);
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
	(void)state;
	assert_int_equal(fan_scene_init(&s, 0, 64, 3, 0.5, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 0, 3, 0.5, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 0, 0.5, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 4, M_PI / 2, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 3, 0.0, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 3, NAN, 1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 3, 0.5, -1.0), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 3, 0.5, NAN), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 64, 64, 3, 0.5, 2 * M_PI * FAN_MAX_TURNS + 1), QRT_EINVAL);
	assert_int_equal(fan_scene_init(&s, 1, 1, 1, 0.5, 1.0), 0);
}

/* ---- samplers: exactly the scene's dimensions --------------------------------- */

static const pixel_tech all_techs[] = {
	{ "random", TECH_RANDOM, 0, 0 },         { "jittered", TECH_JITTER, 0, 0 },
	{ "poisson", TECH_POISSON, 0, 0 },       { "bestcand", TECH_BESTCAND, 0, 0 },
	{ "cmj", TECH_CMJ, 0, 0 },               { "hammersley", TECH_HAMMERSLEY, 0, 0 },
	{ "qs-hilbert", TECH_QS, QRT_MAP_HILBERT, QRT_SCRAMBLE_NONE },
	{ "qs-xor", TECH_QS, QRT_MAP_XOR, QRT_SCRAMBLE_NONE },
	{ "qs-xor-owen", TECH_QS, QRT_MAP_XOR, QRT_SCRAMBLE_OWEN },
	{ "poisson-torus", TECH_POISSON_TORUS, 0, 0 },
};

static void check_dims(unsigned dims)
{
	size_t t;
	for (t = 0; t < N_OF(all_techs); t++) {
		pixel_sampler S;
		size_t bytes = pixel_sampler_scratch_size(&all_techs[t], 16), i;
		void *scratch = malloc(bytes ? bytes : 1);
		double buf[16 * PIXEL_MAX_DIMS + 8];
		uint32_t px;
		assert_non_null(scratch);
		assert_int_equal(pixel_sampler_init(&S, &all_techs[t], dims, 16, 7, NULL, scratch,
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
	assert_int_equal(fan_scene_init(&f, 64, 64, 3, 0.7, 1.0), 0);
	assert_int_equal(f.dims, 3);
	check_dims(f.dims);
	assert_int_equal(fan_scene_init(&f, 64, 64, 3, 0.7, 0.0), 0);
	assert_int_equal(f.dims, 2);
}

/* Stratification that the tables rely on: jittered / QS put one point in
 * every cell of the 4 x 4 grid; QS time is the base-2 radical inverse. */
static void sampler_structure(void **state)
{
	const pixel_tech *ts[] = { &all_techs[1], &all_techs[6], &all_techs[7] };
	size_t t;
	(void)state;
	for (t = 0; t < N_OF(ts); t++) {
		pixel_sampler S;
		double buf[16 * 3];
		int seen[16] = { 0 }, i;
		assert_int_equal(pixel_sampler_init(&S, ts[t], 3, 16, 11, NULL, NULL, 0), 0);
		assert_int_equal(pixel_sampler_fill(&S, 5, 9, buf), 0);
		for (i = 0; i < 16; i++)
			seen[(int)(buf[3 * i] * 4) + 4 * (int)(buf[3 * i + 1] * 4)]++;
		for (i = 0; i < 16; i++)
			assert_int_equal(seen[i], 1);
		if (ts[t]->kind == TECH_QS)
			for (i = 0; i < 16; i++)
				assert_true(buf[3 * i + 2] == qrt_radical_inverse(0, (uint64_t)i));
	}
	{
		pixel_sampler S;
		assert_int_equal(pixel_sampler_init(&S, &all_techs[1], 3, 15, 1, NULL, NULL, 0),
				 QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &all_techs[0], 1, 16, 1, NULL, NULL, 0),
				 QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &all_techs[0], 2, 0, 1, NULL, NULL, 0),
				 QRT_EINVAL);
		assert_int_equal(pixel_sampler_init(&S, &all_techs[2], 2, 16, 1, NULL, NULL, 0),
				 QRT_ENOSPC);
	}
	{
		/* a fixed table is used as given, and must lie in [0,1)^2 */
		const pixel_tech tab = { "table", TECH_TABLE, 0, 0 };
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
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
