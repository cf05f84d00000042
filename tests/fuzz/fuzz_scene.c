/* SPDX-License-Identifier: MIT */
/*
 * The tracer's scene parser (trace_scene_parse, examples/qrt-trace/scene.c)
 * on raw bytes. Checks, besides the sanitizers (memory, leaks, UB):
 *
 * - a scene it accepts is valid by the format's own rules (docs/tracer.md),
 *   checked here field by field: sizes and counts within the limits, every
 *   number in its documented range, unit normals at right angles to the
 *   edges, a right-handed orthonormal camera frame, material and light
 *   indices that point where they should, names as the format allows them,
 *   and a plan (the scene's and --plan all) that the sampler takes;
 * - such a scene renders (2x2 pixels, 1 sample, one thread) to finite,
 *   non-negative radiance in every pixel and channel;
 * - a refusal is one line "NAME:LINE:COLUMN: message", with LINE a line of
 *   the input (lines end at LF, CR or CR LF, as the parser counts them; an empty input
 *   has the one empty line 1) and COLUMN in 1 .. that line's length + 1,
 *   and leaves nothing allocated;
 * - parsing the same bytes again gives the same result: the same scene, bit
 *   for bit, or the same message; with a short message buffer (errlen from
 *   0 to the message's length) the same verdict and a prefix of the message.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt-trace/trace.h"

#define NAME "fuzz.scene"

static void fail(const char *what, const char *text, size_t len)
{
	fprintf(stderr, "fuzz_scene: %s\n(%zu bytes of input)\n", what, len);
	(void)text;
	abort();
}

#define CHECK(cond, what)                                                                   \
	do {                                                                                \
		if (!(cond))                                                                \
			fail(what, text, len);                                              \
	} while (0)

/* ---- the scene as bytes, field by field (no padding), for comparison ---- */

struct buf {
	unsigned char *p;
	size_t n, cap;
};

static void put(struct buf *b, const void *x, size_t n)
{
	if (b->n + n > b->cap) {
		size_t c = b->cap ? b->cap * 2 : 4096;
		while (c < b->n + n)
			c *= 2;
		b->p = realloc(b->p, c);
		if (!b->p)
			abort();
		b->cap = c;
	}
	memcpy(b->p + b->n, x, n);
	b->n += n;
}

#define PUT(b, x) put(b, &(x), sizeof(x))

static void put_v3(struct buf *b, v3 v)
{
	PUT(b, v.x);
	PUT(b, v.y);
	PUT(b, v.z);
}

static void serialize(struct buf *b, const trace_scene *sc)
{
	int i;
	const trace_camera *c = &sc->cam;
	PUT(b, sc->width);
	PUT(b, sc->height);
	put_v3(b, c->eye);
	put_v3(b, c->look);
	put_v3(b, c->up);
	PUT(b, c->fov);
	PUT(b, c->aperture);
	PUT(b, c->focus);
	put_v3(b, c->fwd);
	put_v3(b, c->right);
	put_v3(b, c->upv);
	PUT(b, c->tanv);
	PUT(b, sc->t0);
	PUT(b, sc->t1);
	PUT(b, sc->bounces);
	PUT(b, sc->roulette);
	put_v3(b, sc->background);
	PUT(b, sc->nmats);
	for (i = 0; i < sc->nmats; i++) {
		const trace_material *m = &sc->mats[i];
		put(b, m->name, sizeof m->name);
		PUT(b, m->kind);
		put_v3(b, m->color);
		PUT(b, m->exponent);
		put_v3(b, m->emit);
	}
	PUT(b, sc->nobjs);
	for (i = 0; i < sc->nobjs; i++) {
		const trace_object *o = &sc->objs[i];
		PUT(b, o->kind);
		PUT(b, o->mat);
		PUT(b, o->light);
		put_v3(b, o->p);
		put_v3(b, o->a);
		put_v3(b, o->b);
		put_v3(b, o->n);
		PUT(b, o->r);
		put_v3(b, o->vel);
	}
	PUT(b, sc->nlights);
	PUT(b, sc->nareas);
	for (i = 0; i < sc->nlights; i++) {
		const trace_light *l = &sc->lights[i];
		PUT(b, l->kind);
		put_v3(b, l->pos);
		put_v3(b, l->power);
		PUT(b, l->obj);
		PUT(b, l->area);
	}
	for (i = 0; i < sc->nareas; i++)
		PUT(b, sc->area_index[i]);
}

/* ---- validity of an accepted scene, from the documented format ---------- */

static int in(double x, double lo, double hi)
{
	return x >= lo && x <= hi; /* false for NaN */
}

static int v3in(v3 v, double lo, double hi)
{
	return in(v.x, lo, hi) && in(v.y, lo, hi) && in(v.z, lo, hi);
}

static int v3zero(v3 v)
{
	return v.x == 0 && v.y == 0 && v.z == 0;
}

static int unit(v3 v)
{
	return fabs(v3len(v) - 1) < 1e-12;
}

static void validate(const trace_scene *sc, const char *text, size_t len)
{
	const trace_camera *c = &sc->cam;
	const double MC = TRACE_MAX_COORD, MP = TRACE_MAX_POWER;
	int i, j, npoint = 0, nareas = 0;
	trace_plan pl;
	char desc[QRT_PLAN_TEXT_MAX];

	CHECK(sc->width >= 1 && sc->width <= TRACE_MAX_SIZE, "width");
	CHECK(sc->height >= 1 && sc->height <= TRACE_MAX_SIZE, "height");
	CHECK((long)sc->width * sc->height <= TRACE_MAX_PIXELS, "pixels");

	CHECK(v3in(c->eye, -MC, MC) && v3in(c->look, -MC, MC) && v3in(c->up, -MC, MC),
	      "camera coordinates");
	CHECK(c->fov > 0 && c->fov <= 179, "fov");
	CHECK(in(c->aperture, 0, MC), "aperture");
	CHECK(c->focus > 0 && c->focus <= MC, "focus");
	CHECK(unit(c->fwd) && unit(c->right) && unit(c->upv), "camera frame not unit");
	CHECK(fabs(v3dot(c->fwd, c->right)) < 1e-12 && fabs(v3dot(c->fwd, c->upv)) < 1e-12 &&
		      fabs(v3dot(c->right, c->upv)) < 1e-12,
	      "camera frame not orthogonal");
	/* right = view x up: right-handed, and up on the side of 'up' */
	CHECK(v3dot(v3cross(c->right, c->upv), c->fwd) < -1 + 1e-12, "camera frame handedness");
	CHECK(v3dot(c->upv, c->up) > 0, "camera up flipped");
	CHECK(v3dot(c->fwd, v3sub(c->look, c->eye)) > 0, "camera looks away from 'look'");
	CHECK(isfinite(c->tanv) && c->tanv > 0 &&
		      fabs(c->tanv - tan(c->fov * 3.14159265358979323846 / 360)) <= 1e-12 * c->tanv,
	      "tan(fov / 2)");

	CHECK(in(sc->t0, -MC, MC) && in(sc->t1, -MC, MC) && sc->t0 <= sc->t1, "shutter");
	CHECK(sc->bounces >= 0 && sc->bounces <= TRACE_MAX_BOUNCES, "bounces");
	CHECK(sc->roulette == -1 || (sc->roulette >= 0 && sc->roulette < sc->bounces),
	      "roulette");
	CHECK(v3in(sc->background, 0, MP), "background");

	CHECK(sc->nmats >= 0 && sc->nmats <= TRACE_MAX_MATERIALS, "material count");
	CHECK(sc->nmats == 0 || sc->mats, "materials");
	for (i = 0; i < sc->nmats; i++) {
		const trace_material *m = &sc->mats[i];
		size_t k, n = strnlen(m->name, sizeof m->name);
		CHECK(n >= 1 && n < sizeof m->name, "material name length");
		for (k = 0; k < n; k++) {
			char ch = m->name[k];
			int alpha = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
			int more = (ch >= '0' && ch <= '9') || ch == '-';
			CHECK(alpha || (k > 0 && more), "material name character");
		}
		for (j = 0; j < i; j++)
			CHECK(strcmp(m->name, sc->mats[j].name) != 0, "material defined twice");
		CHECK(m->kind == TRACE_LAMBERT || m->kind == TRACE_GLOSSY || m->kind == TRACE_MIRROR,
		      "material kind");
		CHECK(v3in(m->color, 0, 1), "material color");
		CHECK(m->kind == TRACE_GLOSSY ? in(m->exponent, 1, MC) : m->exponent == 0,
		      "material exponent");
		CHECK(v3in(m->emit, 0, MP), "material emit");
	}

	CHECK(sc->nobjs >= 0 && sc->nobjs <= TRACE_MAX_OBJECTS, "object count");
	CHECK(sc->nobjs == 0 || sc->objs, "objects");
	for (i = 0; i < sc->nobjs; i++) {
		const trace_object *o = &sc->objs[i];
		CHECK(v3in(o->p, -MC, MC) && v3in(o->vel, -MC, MC), "object coordinates");
		if (o->light >= 0) {
			CHECK(o->kind == TRACE_RECT && o->mat == -1, "area light's rectangle");
			CHECK(o->light < sc->nlights && sc->lights[o->light].kind == TRACE_AREA_LIGHT &&
				      sc->lights[o->light].obj == i,
			      "area light's rectangle and its light");
			CHECK(v3zero(o->vel), "a moving area light");
		} else {
			CHECK(o->light == -1, "object light index");
			CHECK(o->mat >= 0 && o->mat < sc->nmats, "object material");
		}
		switch (o->kind) {
		case TRACE_SPHERE:
			CHECK(o->r > 0 && o->r <= MC, "sphere radius");
			break;
		case TRACE_PLANE:
			CHECK(unit(o->n), "plane normal");
			CHECK(v3zero(o->vel), "a moving plane");
			break;
		case TRACE_TRIANGLE:
		case TRACE_RECT: {
			v3 x = v3cross(o->a, o->b);
			double lx = v3len(x);
			CHECK(v3in(o->a, -2 * MC, 2 * MC) && v3in(o->b, -2 * MC, 2 * MC), "edges");
			CHECK(lx > 0 && unit(o->n), "flat shape normal");
			CHECK(v3dot(x, o->n) > lx * (1 - 1e-12), "normal along a x b");
			if (o->kind == TRACE_RECT)
				CHECK(v3in(o->a, -MC, MC) && v3in(o->b, -MC, MC), "rect edges");
			break;
		}
		default:
			CHECK(0, "object kind");
		}
	}

	CHECK(sc->nlights >= 0 && (sc->nlights == 0 || sc->lights), "lights");
	CHECK(sc->nareas >= 0 && sc->nareas <= TRACE_MAX_AREA_LIGHTS, "area light count");
	for (i = 0; i < sc->nlights; i++) {
		const trace_light *l = &sc->lights[i];
		CHECK(v3in(l->power, 0, MP), "light power");
		if (l->kind == TRACE_POINT_LIGHT) {
			npoint++;
			CHECK(v3in(l->pos, -MC, MC) && l->obj == -1, "point light");
		} else {
			const trace_object *o;
			CHECK(l->kind == TRACE_AREA_LIGHT, "light kind");
			CHECK(nareas < sc->nareas && sc->area_index[nareas] == i, "area index");
			nareas++;
			CHECK(l->obj >= 0 && l->obj < sc->nobjs, "area light object");
			o = &sc->objs[l->obj];
			CHECK(o->light == i, "area light object's light");
			CHECK(l->area > 0 && fabs(l->area - v3len(v3cross(o->a, o->b))) <=
						      1e-12 * l->area,
			      "area light area");
		}
	}
	CHECK(nareas == sc->nareas, "area lights counted");
	CHECK(npoint <= TRACE_MAX_POINT_LIGHTS, "point light count");

	CHECK(TRACE_PLAN_EFFECTS(sc->bounces, sc->nareas) <= QRT_PLAN_MAX_EFFECTS, "plan size");
	for (i = 0; i < 2; i++) {
		CHECK(trace_plan_build(&pl, sc, i) == 0, "the plan is refused");
		trace_plan_describe(&pl, desc, sizeof desc);
		CHECK(strncmp(desc, "pixel:2", 7) == 0, "the plan does not start with the pixel");
	}
}

/* A tiny render of an accepted scene: finite, non-negative radiance. */
static void render(const trace_scene *sc, const char *text, size_t len)
{
	trace_plan pl;
	trace_render R;
	float rgb[2 * 2 * 3], se[2 * 2 * 3];
	char err[200];
	size_t k;
	CHECK(trace_plan_build(&pl, sc, 0) == 0, "plan");
	memset(&R, 0, sizeof R);
	R.sc = sc;
	R.pl = &pl;
	R.width = R.height = 2;
	R.spp = 1;
	R.threads = 1;
	R.technique = QRT_TECH_SOBOL;
	R.seed = 1;
	R.rgb = rgb;
	R.se = se;
	CHECK(trace_render_run(&R, err, sizeof err) == 0, "render failed");
	for (k = 0; k < sizeof rgb / sizeof rgb[0]; k++)
		if (!(isfinite(rgb[k]) && rgb[k] >= 0)) {
			fprintf(stderr, "pixel value %d: %g\n", (int)k, (double)rgb[k]);
			fail("a render of an accepted scene is not finite and >= 0", text, len);
		}
}

/* ---- a refusal: one line, NAME:LINE:COLUMN inside the input ------------- */

static void check_error(const char *err, const char *text, size_t len)
{
	const char *p = err + strlen(NAME);
	char *end;
	long line, col, nlines = 1, cur = 1;
	size_t i, start = 0, linelen;
	CHECK(strncmp(err, NAME ":", strlen(NAME) + 1) == 0, "message without the name");
	CHECK(strchr(err, '\n') == NULL, "message of more than one line");
	line = strtol(p + 1, &end, 10);
	CHECK(end > p + 1 && *end == ':', "message without a line");
	p = end;
	col = strtol(p + 1, &end, 10);
	CHECK(end > p + 1 && end[0] == ':' && end[1] == ' ' && end[2] != 0,
	      "message without a column or text");
	/* lines end at LF, CR or CR LF, as the parser reads them; a last line
	 * without an end still counts, a line end at the very end starts none */
	for (i = 0; i < len; i++) {
		size_t e = i;
		if (text[i] == '\r' && i + 1 < len && text[i + 1] == '\n')
			e = i + 1;
		if (text[i] != '\n' && text[i] != '\r')
			continue;
		if (e + 1 < len)
			nlines++;
		if (cur < line) {
			cur++;
			start = e + 1;
		}
		i = e;
	}
	CHECK(line >= 1 && line <= nlines, "error line outside the input");
	for (linelen = 0; start + linelen < len && text[start + linelen] != '\n' &&
			  text[start + linelen] != '\r';
	     linelen++)
		;
	CHECK(col >= 1 && (size_t)col <= linelen + 1, "error column outside its line");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *text = (const char *)data;
	size_t len = size;
	trace_scene a, b;
	char e1[512], e2[512], e3[512];
	int r1, r2, r3;
	size_t k, n;

	r1 = trace_scene_parse(&a, NAME, text, len, e1, sizeof e1);
	r2 = trace_scene_parse(&b, NAME, text, len, e2, sizeof e2);
	CHECK(r1 == 0 || r1 == -1, "return value");
	CHECK(r1 == r2, "two parses disagree on the verdict");
	if (r1 == 0) {
		struct buf x = { 0 }, y = { 0 };
		CHECK(e1[0] == 0, "a message on success");
		serialize(&x, &a);
		serialize(&y, &b);
		CHECK(x.n == y.n && memcmp(x.p, y.p, x.n) == 0, "two parses give different scenes");
		free(x.p);
		free(y.p);
		validate(&a, text, len);
		render(&a, text, len);
		/* no message buffer at all */
		trace_scene_free(&b);
		CHECK(trace_scene_parse(&b, NAME, text, len, NULL, 0) == 0, "success without err");
		trace_scene_free(&a);
		trace_scene_free(&b);
		return 0;
	}
	CHECK(strcmp(e1, e2) == 0, "two parses give different messages");
	CHECK(a.mats == NULL && a.objs == NULL && a.lights == NULL, "a refusal left memory");
	check_error(e1, text, len);
	/* a short buffer: the same verdict, a prefix of the message (errlen
	 * 0 .. strlen + 1, a few of them per input to keep it fast) */
	n = strlen(e1);
	for (k = 0; k <= n + 1; k += 1 + n / 7) {
		memset(e3, 'x', sizeof e3);
		r3 = trace_scene_parse(&b, NAME, text, len, e3, k);
		CHECK(r3 == -1, "a short message buffer changes the verdict");
		if (k > 0) {
			size_t m = strnlen(e3, k);
			CHECK(m < k, "message not terminated inside its buffer");
			CHECK(strncmp(e3, e1, m) == 0, "a short buffer's message is not a prefix");
		} else {
			CHECK(e3[0] == 'x', "errlen 0: the buffer was written");
		}
	}
	CHECK(trace_scene_parse(&b, NAME, text, len, NULL, 0) == -1, "refusal without err");
	return 0;
}
