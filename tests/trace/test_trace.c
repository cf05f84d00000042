/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace against closed forms, and its parser, plan and threads:
 *  - irradiance under a rectangular area light onto a diffuse plane, from
 *    Lambert's polygon formula (and, for an axis-aligned rectangle over a
 *    corner, the classic point-to-rectangle form factor), both written here;
 *  - a point light's inverse-square (and cosine) falloff;
 *  - the white furnace: a closed diffuse sphere of albedo rho emitting E
 *    gives E (1 + rho + ... + rho^K) with K bounces, E / (1 - rho) in the
 *    limit, exactly per path without roulette and on average with it;
 *  - the image is bit-identical for 1, 2 and 3 threads;
 *  - every parser error names the right line and column;
 *  - the plan follows the scene.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "qrt-trace/trace.h"

#define PI 3.14159265358979323846

struct img {
	int w, h;
	uint32_t spp;
	float *rgb, *se;
};

static void parse_ok(trace_scene *sc, const char *text)
{
	char err[300];
	int r = trace_scene_parse(sc, "t", text, strlen(text), err, sizeof err);
	if (r != 0)
		fprintf(stderr, "parse: %s\n", err);
	assert_int_equal(r, 0);
}

/* Renders text (all = --plan all) and returns the image. */
static struct img render(const char *text, int all, int w, int h, uint32_t spp,
			 const char *tech, int threads, uint64_t seed)
{
	trace_scene sc;
	trace_plan pl;
	trace_render R;
	struct img im;
	char err[300];
	int r;
	parse_ok(&sc, text);
	assert_int_equal(trace_plan_build(&pl, &sc, all), 0);
	memset(&R, 0, sizeof R);
	R.sc = &sc;
	R.pl = &pl;
	R.width = w;
	R.height = h;
	R.spp = spp;
	R.threads = threads;
	R.technique = qrt_technique_from_name(tech);
	assert_true(R.technique >= 0);
	R.seed = seed;
	R.rgb = malloc((size_t)w * (size_t)h * 3 * sizeof(float));
	R.se = malloc((size_t)w * (size_t)h * 3 * sizeof(float));
	assert_non_null(R.rgb);
	assert_non_null(R.se);
	r = trace_render_run(&R, err, sizeof err);
	if (r != 0)
		fprintf(stderr, "render: %s\n", err);
	assert_int_equal(r, 0);
	trace_scene_free(&sc);
	im.w = w;
	im.h = h;
	im.spp = spp;
	im.rgb = R.rgb;
	im.se = R.se;
	return im;
}

static void img_free(struct img *im)
{
	free(im->rgb);
	free(im->se);
}

/* ---- area light: Lambert's formula ------------------------------------------ */

typedef struct {
	double x, y, z;
} d3;

static d3 sub(d3 a, d3 b)
{
	d3 r = { a.x - b.x, a.y - b.y, a.z - b.z };
	return r;
}
static double dot(d3 a, d3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static d3 cross(d3 a, d3 b)
{
	d3 r = { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
	return r;
}
static d3 unit(d3 a)
{
	double l = sqrt(dot(a, a));
	d3 r = { a.x / l, a.y / l, a.z / l };
	return r;
}

/*
 * Irradiance at p (normal n) from a polygon of uniform radiance L wholly
 * above p's tangent plane: E = (L / 2) |sum_i theta_i n . (r_i x r_i+1) /
 * |r_i x r_i+1||, r_i the unit vectors to the vertices and theta_i the
 * angle between consecutive ones (Lambert 1760; e.g. Arvo, "Applications of
 * irradiance tensors", SIGGRAPH 1995, eq. 3).
 */
static double lambert_polygon(d3 p, d3 n, const d3 *v, int nv, double L)
{
	double s = 0;
	int i;
	for (i = 0; i < nv; i++) {
		d3 a = unit(sub(v[i], p)), b = unit(sub(v[(i + 1) % nv], p));
		d3 c = cross(a, b);
		double th = acos(dot(a, b) > 1 ? 1 : dot(a, b));
		s += th * dot(n, unit(c));
	}
	return 0.5 * L * fabs(s);
}

/*
 * The form factor from a differential area to a parallel rectangle a x b at
 * height c, with the area under one corner (e.g. Howell's catalogue of
 * configuration factors, C-11): F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2))
 * + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))], A = a/c, B = b/c. E = pi L F.
 */
static double corner_form_factor(double a, double b, double c)
{
	double A = a / c, B = b / c;
	return (A / sqrt(1 + A * A) * atan(B / sqrt(1 + A * A)) +
		B / sqrt(1 + B * B) * atan(A / sqrt(1 + B * B))) /
	       (2 * PI);
}

static void test_formulas_agree(void **state)
{
	/* the two closed forms agree on the configuration both describe */
	d3 p = { 0, 0, 0 }, n = { 0, 1, 0 };
	d3 v[4] = { { 0, 0.8, 0 }, { 0.5, 0.8, 0 }, { 0.5, 0.8, 1.3 }, { 0, 0.8, 1.3 } };
	double e1 = lambert_polygon(p, n, v, 4, 1.0);
	double e2 = PI * corner_form_factor(0.5, 1.3, 0.8);
	(void)state;
	assert_true(fabs(e1 - e2) < 1e-12 * e2);
}

/* A 1x1 image of point p (on the plane y = 0) seen from 0.25 above (below
 * every light of the tests) through a 0.0002-degree pinhole: the footprint
 * is 1e-6 wide. */
static void lookdown(char *buf, size_t n, double px, double pz)
{
	snprintf(buf, n, "camera eye %.17g 0.25 %.17g look %.17g 0 %.17g up 0 0 -1 fov 0.0002\n",
		 px, pz, px, pz);
}

static void test_area_light_irradiance(void **state)
{
	/* a tilted rectangle, offset from the point: only Lambert's formula */
	static const struct {
		double c[3], e1[3], e2[3], px, pz;
	} cases[] = {
		{ { -0.3, 1.2, -0.4 }, { 1.1, 0, 0 }, { 0, 0.3, 0.8 }, 0.1, 0.2 },
		{ { 0, 0.8, 0 }, { 0.5, 0, 0 }, { 0, 0, 1.3 }, 0, 0 }, /* the corner case */
		{ { 0.5, 0.5, -1 }, { 0.6, 0.2, 0 }, { 0, 0, 1.5 }, -0.7, 0.4 },
	};
	const double rho = 0.6, Le = 3.0;
	size_t k;
	(void)state;
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		char cam[200], text[1000];
		d3 c = { cases[k].c[0], cases[k].c[1], cases[k].c[2] };
		d3 a = { cases[k].e1[0], cases[k].e1[1], cases[k].e1[2] };
		d3 b = { cases[k].e2[0], cases[k].e2[1], cases[k].e2[2] };
		d3 v[4], p = { cases[k].px, 0, cases[k].pz }, n = { 0, 1, 0 };
		double E, want, got, se;
		struct img im;
		/* the light faces down: a x b must point to -y */
		assert_true(cross(a, b).y < 0);
		v[0] = c;
		v[1] = (d3){ c.x + a.x, c.y + a.y, c.z + a.z };
		v[2] = (d3){ c.x + a.x + b.x, c.y + a.y + b.y, c.z + a.z + b.z };
		v[3] = (d3){ c.x + b.x, c.y + b.y, c.z + b.z };
		E = lambert_polygon(p, n, v, 4, Le);
		if (k == 1)
			assert_true(fabs(E - PI * Le * corner_form_factor(0.5, 1.3, 0.8)) < 1e-12 * E);
		want = rho / PI * E;
		lookdown(cam, sizeof cam, p.x, p.z);
		snprintf(text, sizeof text,
			 "%smaterial m lambert color %g %g %g\n"
			 "plane point 0 0 0 normal 0 1 0 material m\n"
			 "light rect corner %g %g %g edge1 %g %g %g edge2 %g %g %g radiance %g %g %g\n",
			 cam, rho, rho, rho, c.x, c.y, c.z, a.x, a.y, a.z, b.x, b.y, b.z, Le, Le, Le);
		im = render(text, 0, 1, 1, 40000, "independent", 1, 7 + k);
		got = im.rgb[0];
		se = im.se[0];
		/* independent sampling: the mean is within 4.5 standard errors
		 * (the footprint adds < 1e-5 relative); the error is real noise */
		if (!(fabs(got - want) < 4.5 * se) || !(se > 0) || !(se < 0.01 * want))
			fprintf(stderr, "case %zu: got %.6f want %.6f se %.2g\n", k, got, want, se);
		assert_true(fabs(got - want) < 4.5 * se);
		assert_true(se > 0 && se < 0.01 * want);
		img_free(&im);
	}
}

/* ---- point light ------------------------------------------------------------- */

static void test_point_light_falloff(void **state)
{
	/* E = I cos(theta) / r^2 = I h / r^3 at distance d along the floor */
	static const double hs[] = { 0.5, 1.0, 2.0 }, ds[] = { 0, 0.3, 1.0, 2.5 };
	const double rho = 0.8, I = 5.0;
	size_t i, j;
	(void)state;
	for (i = 0; i < 3; i++)
		for (j = 0; j < 4; j++) {
			char cam[200], text[800];
			double h = hs[i], d = ds[j], r = sqrt(h * h + d * d), want;
			struct img im;
			lookdown(cam, sizeof cam, d, 0);
			snprintf(text, sizeof text,
				 "%smaterial m lambert color %g %g %g\n"
				 "plane point 0 0 0 normal 0 1 0 material m\n"
				 "light point position 0 %g 0 intensity %g %g %g\n",
				 cam, rho, rho, rho, h, I, I, I);
			im = render(text, 0, 1, 1, 4, "independent", 1, 1);
			want = rho / PI * I * h / (r * r * r);
			if (!(fabs(im.rgb[0] - want) < 2e-6 * want + 1e-7))
				fprintf(stderr, "h %g d %g: got %.9g want %.9g\n", h, d, im.rgb[0], want);
			/* no randomness but the 1e-6 footprint */
			assert_true(fabs(im.rgb[0] - want) < 2e-6 * want + 1e-7);
			img_free(&im);
		}
}

/* A point light right behind an opaque sphere casts a shadow: exactly 0. */
static void test_point_light_shadow(void **state)
{
	char cam[200], text[800];
	struct img im;
	(void)state;
	lookdown(cam, sizeof cam, 0, 0);
	snprintf(text, sizeof text,
		 "%smaterial m lambert color 0.8 0.8 0.8\n"
		 "plane point 0 0 0 normal 0 1 0 material m\n"
		 "sphere center 0 2 0 radius 0.2 material m\n"
		 "light point position 0 3 0 intensity 5 5 5\n",
		 cam);
	/* the camera at height 1 is below the sphere: it sees the floor */
	im = render(text, 0, 1, 1, 4, "independent", 1, 1);
	assert_true(im.rgb[0] == 0.0f);
	img_free(&im);
}

/* ---- white furnace -------------------------------------------------------------- */

static const char *furnace(char *buf, size_t n, double rho, double E, int K, int rr)
{
	char r[40] = "";
	if (rr >= 0)
		snprintf(r, sizeof r, "roulette %d\n", rr);
	snprintf(buf, n,
		 "camera eye 0 0 0 look 0 0 -1 fov 90\n"
		 "bounces %d\n%s"
		 "material shell lambert color %.17g %.17g %.17g emit %.17g %.17g %.17g\n"
		 "sphere center 0 0 0 radius 1 material shell\n",
		 K, r, rho, rho, rho, E, E, E);
	return buf;
}

static void test_furnace_exact(void **state)
{
	/* without roulette every path gives E (1 + rho + ... + rho^K) */
	static const double rhos[] = { 0.0, 0.3, 0.5, 0.9, 1.0 };
	char text[600];
	int K;
	size_t i;
	(void)state;
	for (i = 0; i < 5; i++)
		for (K = 0; K <= 6; K += 2) {
			double rho = rhos[i], want = 0, pw = 1;
			struct img im;
			int k;
			for (k = 0; k <= K; k++, pw *= rho)
				want += 2.0 * pw;
			im = render(furnace(text, sizeof text, rho, 2.0, K, -1), 0, 3, 2, 4, "independent",
				    1, 3);
			for (k = 0; k < 18; k++)
				assert_true(fabs(im.rgb[k] - want) < 1e-6 * want);
			img_free(&im);
		}
	/* K = 16, rho = 1/2: E / (1 - rho) up to rho^17 */
	{
		struct img im = render(furnace(text, sizeof text, 0.5, 1.5, 16, -1), 0, 2, 2, 2,
				       "independent", 1, 3);
		assert_true(fabs(im.rgb[0] - 1.5 / (1 - 0.5)) < 1.5 * 2 * pow(0.5, 17) + 1e-6);
		img_free(&im);
	}
}

static void test_furnace_roulette(void **state)
{
	/* roulette from the first bounce: paths end at random, the mean stays
	 * E (1 - rho^17) / (1 - rho); rho = 0.7 gives 1/(1-rho) to 0.03% */
	char text[600];
	const double rho = 0.7, E = 1.0;
	double want = E * (1 - pow(rho, 17)) / (1 - rho), sum = 0, var = 0;
	struct img im;
	int k, n = 16;
	(void)state;
	im = render(furnace(text, sizeof text, rho, E, 16, 0), 0, 4, 4, 256, "independent", 2, 11);
	for (k = 0; k < n; k++) {
		sum += im.rgb[3 * k];
		var += (double)im.se[3 * k] * im.se[3 * k];
	}
	/* 16 pixels of 256 paths: the mean's standard error is sqrt(var) / 16 */
	assert_true(sqrt(var) / n > 0.005); /* really random */
	assert_true(fabs(sum / n - want) < 4.5 * sqrt(var) / n);
	img_free(&im);
}

/* In a closed scene every path reaches every vertex: a render draws exactly
 * the plan's dimensions for every sample, with --plan all too. */
static void test_draws_match_plan(void **state)
{
	char text[600];
	int all;
	(void)state;
	furnace(text, sizeof text, 0.5, 1.0, 2, -1);
	for (all = 0; all < 2; all++) {
		trace_scene sc;
		trace_plan pl;
		trace_render R;
		char err[200];
		float rgb[4 * 3];
		parse_ok(&sc, text);
		assert_int_equal(trace_plan_build(&pl, &sc, all), 0);
		assert_int_equal(qrt_plan_dims(&pl.qp), all ? 17 : 6);
		memset(&R, 0, sizeof R);
		R.sc = &sc;
		R.pl = &pl;
		R.width = 2;
		R.height = 2;
		R.spp = 8;
		R.threads = 2;
		R.technique = qrt_technique_from_name("stratified");
		R.rgb = rgb;
		assert_int_equal(trace_render_run(&R, err, sizeof err), 0);
		assert_true(R.draws == (uint64_t)qrt_plan_dims(&pl.qp) * 4 * 8);
		trace_scene_free(&sc);
	}
}

/* ---- threads ------------------------------------------------------------------- */

static void test_threads_identical(void **state)
{
	static const char *const scenes[] = { "soft", "all" };
	static const char *const techs[] = { "independent", "sobol", "halton" };
	size_t s, t;
	(void)state;
	for (s = 0; s < 2; s++)
		for (t = 0; t < 3; t++) {
			size_t len;
			char *text = trace_builtin_text(scenes[s], &len);
			struct img a, b, c;
			assert_non_null(text);
			a = render(text, 0, 13, 11, 4, techs[t], 1, 5);
			b = render(text, 0, 13, 11, 4, techs[t], 2, 5);
			c = render(text, 0, 13, 11, 4, techs[t], 3, 5);
			assert_memory_equal(a.rgb, b.rgb, 13 * 11 * 3 * sizeof(float));
			assert_memory_equal(a.rgb, c.rgb, 13 * 11 * 3 * sizeof(float));
			assert_memory_equal(a.se, c.se, 13 * 11 * 3 * sizeof(float));
			img_free(&a);
			img_free(&b);
			img_free(&c);
			free(text);
		}
}

/* A padded technique draws the pixel effect the same whatever else is in
 * the plan: on aa (pixel only) --plan all gives the same image. */
static void test_plan_all_padded_same_image(void **state)
{
	static const char *const techs[] = { "independent", "stratified", "sobol", "pmj02" };
	size_t t, len;
	char *text = trace_builtin_text("aa", &len);
	(void)state;
	assert_non_null(text);
	for (t = 0; t < 4; t++) {
		struct img a = render(text, 0, 9, 7, 4, techs[t], 1, 5);
		struct img b = render(text, 1, 9, 7, 4, techs[t], 1, 5);
		assert_memory_equal(a.rgb, b.rgb, 9 * 7 * 3 * sizeof(float));
		img_free(&a);
		img_free(&b);
	}
	free(text);
}

/* ---- parser errors --------------------------------------------------------------- */

static void test_parse_errors(void **state)
{
	static const struct {
		const char *text, *want; /* want: "line:col: " and a part of the message */
	} cases[] = {
		{ "", "1:1: the scene has no 'camera'" },
		{ "# only a comment\n\n", "2:1: the scene has no 'camera'" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40\nbogus 1 2\n", "2:1: unknown statement 'bogus'" },
		{ "  camera eye 0 0 x look 0 0 1 fov 40\n", "1:18: expected a number for 'eye', found 'x'" },
		{ "camera eye 0 0 0 look 0 0 1 fov\n", "1:32: expected a number for 'fov', found the end" },
		{ "camera eye 0 0 0 look 0 0 1\n", "1:1: 'camera' needs 'fov'" },
		{ "camera eye 0 0 0 look 0 0 1 fov 180\n", "1:33: '180' for 'fov' is out of range" },
		{ "camera eye 0 0 0 look 0 0 1 fov 0\n", "1:33: '0' for 'fov' is out of range" },
		{ "camera eye 0 0 0 look 0 0 1 fov nan\n", "1:33: expected a number for 'fov'" },
		{ "camera eye 0 0 0 look 0 0 1 fov 1e999\n", "1:33: expected a number for 'fov'" },
		{ "camera eye 1 2 3 look 1 2 3 fov 40\n", "1:18: camera 'look' is the 'eye' point" },
		{ "camera eye 0 0 0 look 0 1 0 fov 40\n", "1:1: camera 'up' is parallel" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40 up 0 0 2\n", "1:36: camera 'up' is parallel" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40 eye 1 1 1\n", "1:36: 'eye' given twice" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40 zoom 2\n", "1:36: unknown word 'zoom' in 'camera'" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40\ncamera eye 0 0 0 look 0 0 1 fov 40\n",
		  "2:1: a second 'camera' (the first is on line 1)" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40\nsphere center 0 0 0 radius 1 material m\n",
		  "2:39: unknown material 'm'" },
		{ "material m lambert color 1 1 1\nmaterial m mirror color 1 1 1\n",
		  "2:10: material 'm' defined twice" },
		{ "material 9m lambert color 1 1 1\n", "1:10: bad material name '9m'" },
		{ "material m plastic color 1 1 1\n", "1:12: expected lambert, glossy or mirror" },
		{ "material m lambert color 1 1.5 1\n", "1:28: '1.5' for 'color' is out of range" },
		{ "material m glossy color 1 1 1\n", "1:1: a glossy 'material' needs 'exponent'" },
		{ "material m lambert color 1 1 1 exponent 3\n", "1:32: 'exponent' is for glossy" },
		{ "material m lambert color 1 1 1\nsphere center 0 0 0 radius 0 material m\n",
		  "2:28: '0' for 'radius' is out of range" },
		{ "material m lambert color 1 1 1\nsphere center 0 0 0 radius -1 material m\n",
		  "2:28: '-1' for 'radius' is out of range" },
		{ "material m lambert color 1 1 1\nsphere center 0 0 2e6 radius 1 material m\n",
		  "2:19: '2e6' for 'center' is out of range" },
		{ "material m lambert color 1 1 1\ntriangle v0 0 0 0 v1 1 1 1 v2 2 2 2 material m\n",
		  "2:1: degenerate triangle" },
		{ "material m lambert color 1 1 1\nrect corner 0 0 0 edge1 1 0 0 edge2 0 0 0 material m\n",
		  "2:1: degenerate rect" },
		{ "light rect corner 0 0 0 edge1 1 0 0 edge2 -2 0 0 radiance 1 1 1\n",
		  "1:1: degenerate light rect" },
		{ "material m lambert color 1 1 1\nplane point 0 0 0 normal 0 0 0 material m\n",
		  "2:19: plane 'normal' is the zero vector" },
		{ "light spot position 0 0 0\n", "1:7: expected point or rect for 'light', found 'spot'" },
		{ "light point position 0 0 0 intensity 1 1\n", "1:41: expected a number for 'intensity'" },
		{ "size 0 10\n", "1:6: '0' for 'size' is out of range" },
		{ "size 10 16385\n", "1:9: '16385' for 'size' is out of range" },
		{ "size 10.5 10\n", "1:6: expected a whole number for 'size', found '10.5'" },
		{ "size 16384 16384\n", "1:1: 16384 x 16384 is more than" },
		{ "size 10 10 10\n", "1:12: unexpected '10' at the end of the statement" },
		{ "shutter 1 0\n", "1:11: shutter closes before it opens" },
		{ "bounces 17\n", "1:9: '17' for 'bounces' is out of range" },
		{ "bounces 2\nroulette 2\ncamera eye 0 0 0 look 0 0 1 fov 40\n",
		  "2:10: 'roulette 2' would start at or after the last bounce" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40\nbounces 16\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n",
		  "2:9: bounces 16 with 2 area lights needs 69 sampler effects, more than 64" },
		{ "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n"
		  "light rect corner 0 0 0 edge1 1 0 0 edge2 0 1 0 radiance 1 1 1\n",
		  "5:1: more than 4 area lights" },
		{ "background 0 0 0 # fine\n\tbackground 1 1 1\n", "2:2: a second 'background'" },
		{ "size\x01 1 1\n", "1:5: control character 0x01" },
		{ "camera eye 0 0 0 look 0 0 1 fov 40\r\nsize 1 1\r\nsize 2 2\r\n",
		  "3:1: a second 'size' (the first is on line 2)" },
		{ "size 123456789012345678901234567890123456789012345678901234567890123456789 1\n",
		  "1:6: word longer than 64 bytes" },
	};
	size_t k;
	int bad = 0;
	(void)state;
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		trace_scene sc;
		char err[300], want[200];
		int r = trace_scene_parse(&sc, "t", cases[k].text, strlen(cases[k].text), err,
					  sizeof err);
		snprintf(want, sizeof want, "t:%s", cases[k].want);
		if (r != -1 || strncmp(err, want, strlen(want)) != 0)
			fprintf(stderr, "case %zu: got '%s'\n         want '%s...'\n", k, err, want);
		bad |= r != -1 || strncmp(err, want, strlen(want)) != 0;
		assert_null(strchr(err, '\n')); /* one line */
		assert_null(sc.objs);
	}
	assert_false(bad);
}

static void test_parse_nul_and_truncated_error(void **state)
{
	static const char text[] = "size 8 8\nsize\0 8 8\n";
	trace_scene sc;
	char err[300], tiny[12];
	(void)state;
	assert_int_equal(trace_scene_parse(&sc, "t", text, sizeof text - 1, err, sizeof err), -1);
	assert_string_equal(err, "t:2:5: NUL byte in the scene text");
	/* a short error buffer still gets a terminated prefix */
	assert_int_equal(trace_scene_parse(&sc, "t", text, sizeof text - 1, tiny, sizeof tiny), -1);
	assert_true(strlen(tiny) < sizeof tiny);
	/* no text at all, no error buffer: still a clean failure */
	assert_int_equal(trace_scene_parse(&sc, "t", NULL, 0, NULL, 0), -1);
}

static void test_builtins_parse(void **state)
{
	size_t i;
	(void)state;
	assert_int_equal(trace_nbuiltins, 6);
	for (i = 0; i < trace_nbuiltins; i++) {
		size_t len;
		char *t = trace_builtin_text(trace_builtins[i].name, &len);
		trace_scene sc;
		assert_non_null(t);
		assert_int_equal(strlen(t), len);
		parse_ok(&sc, t);
		trace_scene_free(&sc);
		free(t);
	}
	assert_null(trace_builtin_text("nonesuch", NULL));
}

/* ---- the plan follows the scene -------------------------------------------------- */

static void plan_is(const char *text, int all, const char *want)
{
	trace_scene sc;
	trace_plan pl;
	char buf[QRT_PLAN_TEXT_MAX];
	parse_ok(&sc, text);
	assert_int_equal(trace_plan_build(&pl, &sc, all), 0);
	trace_plan_describe(&pl, buf, sizeof buf);
	if (strcmp(buf, want))
		fprintf(stderr, "plan '%s', want '%s'\n", buf, want);
	assert_string_equal(buf, want);
	trace_scene_free(&sc);
}

static void builtin_plan_is(const char *name, int all, const char *want)
{
	size_t len;
	char *t = trace_builtin_text(name, &len);
	assert_non_null(t);
	plan_is(t, all, want);
	free(t);
}

#define CAM "camera eye 0 1 3 look 0 0 0 fov 40\n"
#define MAT "material d lambert color 0.5 0.5 0.5\nmaterial s mirror color 1 1 1\n"

static void test_plan_from_scene(void **state)
{
	(void)state;
	builtin_plan_is("aa", 0, "pixel:2");
	builtin_plan_is("soft", 0, "pixel:2 light0:2");
	builtin_plan_is("dof", 0, "pixel:2 lens:2");
	builtin_plan_is("motion", 0, "pixel:2 time:1");
	builtin_plan_is("glossy", 0, "pixel:2 bsdf0:2");
	builtin_plan_is("all", 0,
			"pixel:2 time:1 lens:2 light0:2 bsdf0:2 light1:2 bsdf1:2 rr1:1 light2:2");
	builtin_plan_is("aa", 1, "pixel:2 time:1 lens:2 light0:2");
	builtin_plan_is("glossy", 1, "pixel:2 time:1 lens:2 light0:2 bsdf0:2 rr0:1 light1:2");
	/* a moving object with a closed shutter: no time */
	plan_is(CAM MAT "shutter 0.5 0.5\nsphere center 0 0 0 radius 1 material d velocity 1 0 0\n",
		0, "pixel:2");
	/* a static scene with an open shutter: no time either */
	plan_is(CAM MAT "shutter 0 1\nsphere center 0 0 0 radius 1 material d velocity 0 0 0\n", 0,
		"pixel:2");
	/* a moving triangle: time */
	plan_is(CAM MAT "triangle v0 0 0 0 v1 1 0 0 v2 0 1 0 material d velocity 0 0 -1\n", 0,
		"pixel:2 time:1");
	/* mirrors only: bounces need no BSDF samples */
	plan_is("camera eye 0 1 3 look 0 0 0 fov 40\nbounces 3\nmaterial s mirror color 1 1 1\n"
		"sphere center 0 0 0 radius 1 material s\n",
		0, "pixel:2");
	/* bounces set the BSDF effects; two area lights, one 2D each per vertex */
	plan_is(CAM MAT "bounces 2\n"
		"light rect corner 0 2 0 edge1 1 0 0 edge2 0 0 1 radiance 1 1 1\n"
		"light rect corner 0 2 2 edge1 1 0 0 edge2 0 0 1 radiance 1 1 1\n",
		0, "pixel:2 light0:2 bsdf0:2 light1_0:2 light1:2 bsdf1:2 light1_1:2 light2:2 light1_2:2");
	/* roulette from bounce 1 of 3 */
	plan_is(CAM MAT "bounces 3\nroulette 1\n", 0,
		"pixel:2 bsdf0:2 bsdf1:2 rr1:1 bsdf2:2 rr2:1");
	/* the aperture: lens; an aperture of 0 is a pinhole */
	plan_is("camera eye 0 1 3 look 0 0 0 fov 40 aperture 0.1\n", 0, "pixel:2 lens:2");
	plan_is("camera eye 0 1 3 look 0 0 0 fov 40 aperture 0\n", 0, "pixel:2");
	/* point lights add nothing */
	plan_is(CAM MAT "light point position 0 3 0 intensity 1 1 1\n", 0, "pixel:2");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_formulas_agree),
		cmocka_unit_test(test_area_light_irradiance),
		cmocka_unit_test(test_point_light_falloff),
		cmocka_unit_test(test_point_light_shadow),
		cmocka_unit_test(test_furnace_exact),
		cmocka_unit_test(test_furnace_roulette),
		cmocka_unit_test(test_draws_match_plan),
		cmocka_unit_test(test_threads_identical),
		cmocka_unit_test(test_plan_all_padded_same_image),
		cmocka_unit_test(test_parse_errors),
		cmocka_unit_test(test_parse_nul_and_truncated_error),
		cmocka_unit_test(test_builtins_parse),
		cmocka_unit_test(test_plan_from_scene),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
