/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace: the scene format and its parser (see trace.h and
 * docs/tracer.md). One statement per line, words separated by blanks,
 * '#' to the end of the line is a comment:
 *
 *   size 128 128
 *   camera eye 0 1 5 look 0 1 0 up 0 1 0 fov 40 aperture 0.1 focus 5
 *   shutter 0 1
 *   bounces 2
 *   roulette 1
 *   background 0 0 0
 *   material NAME lambert|glossy|mirror color R G B [exponent N] [emit R G B]
 *   sphere center X Y Z radius R material NAME [velocity X Y Z]
 *   plane point X Y Z normal X Y Z material NAME
 *   triangle v0 X Y Z v1 X Y Z v2 X Y Z material NAME [velocity X Y Z]
 *   rect corner X Y Z edge1 X Y Z edge2 X Y Z material NAME [velocity X Y Z]
 *   light point position X Y Z intensity R G B
 *   light rect corner X Y Z edge1 X Y Z edge2 X Y Z radiance R G B
 *
 * Every error names the file, line and column of the word at fault.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trace.h"

#define MAX_WORDS 64
#define MAX_WORD 64

struct tok {
	const char *s;
	size_t n;
	int line, col;
};

struct parser {
	const char *name;
	const char *text;
	size_t len, pos;
	int line;
	struct tok w[MAX_WORDS];
	int nw, cur;
	int eol_col; /* column just past the last word of the line */
	char *err;
	size_t errlen;
	trace_scene *sc;
	int cap_mats, cap_objs, cap_lights;
	int npoint;
	/* line of each one-off statement, 0 when not seen yet */
	int seen_size, seen_camera, seen_shutter, seen_bounces, seen_roulette, seen_bg;
	int roulette_col, bounces_col;
};

#ifdef __GNUC__
__attribute__((format(printf, 4, 5)))
#endif
static int perr(struct parser *P, int line, int col, const char *fmt, ...)
{
	va_list ap;
	int k;
	if (!P->err || P->errlen == 0)
		return -1;
	k = snprintf(P->err, P->errlen, "%s:%d:%d: ", P->name, line, col);
	if (k < 0 || (size_t)k >= P->errlen)
		return -1;
	va_start(ap, fmt);
	vsnprintf(P->err + k, P->errlen - (size_t)k, fmt, ap);
	va_end(ap);
	return -1;
}

/* A word as it may be shown in a message: at most 24 bytes, anything but
 * printable ASCII shown as '?'. */
static const char *show(const struct tok *t, char buf[32])
{
	size_t i, n = t->n < 24 ? t->n : 24;
	for (i = 0; i < n; i++) {
		unsigned char c = (unsigned char)t->s[i];
		buf[i] = (c >= 0x21 && c < 0x7f) ? (char)c : '?';
	}
	if (t->n > n) {
		buf[n++] = '.';
		buf[n++] = '.';
		buf[n++] = '.';
	}
	buf[n] = 0;
	return buf;
}

static int is_word(const struct tok *t, const char *s)
{
	return t->n == strlen(s) && !memcmp(t->s, s, t->n);
}

/* Splits the next line into words. Returns 1 when a line was read, 0 at the
 * end of the text, -1 on an error. */
static int read_line(struct parser *P)
{
	int col = 1, incomment = 0;
	P->nw = 0;
	P->cur = 0;
	if (P->pos >= P->len)
		return 0;
	P->line++;
	while (P->pos < P->len) {
		unsigned char c = (unsigned char)P->text[P->pos];
		if (c == '\n') {
			P->pos++;
			break;
		}
		if (c == 0)
			return perr(P, P->line, col, "NUL byte in the scene text");
		if (incomment || c == ' ' || c == '\t' || c == '\r') {
			P->pos++;
			col++;
			continue;
		}
		if (c < 0x20 || c == 0x7f)
			return perr(P, P->line, col, "control character 0x%02x in the scene text", c);
		if (c == '#') {
			incomment = 1;
			continue;
		}
		/* a word */
		if (P->nw == MAX_WORDS)
			return perr(P, P->line, col, "more than %d words on one line", MAX_WORDS);
		P->w[P->nw].s = P->text + P->pos;
		P->w[P->nw].line = P->line;
		P->w[P->nw].col = col;
		P->w[P->nw].n = 0;
		while (P->pos < P->len) {
			c = (unsigned char)P->text[P->pos];
			if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '#' || c < 0x20 ||
			    c == 0x7f)
				break;
			P->pos++;
			P->w[P->nw].n++;
			col++;
		}
		if (P->w[P->nw].n > MAX_WORD)
			return perr(P, P->line, P->w[P->nw].col, "word longer than %d bytes", MAX_WORD);
		P->nw++;
		P->eol_col = col;
	}
	if (P->nw == 0)
		P->eol_col = 1;
	return 1;
}

static const struct tok *next_word(struct parser *P)
{
	return P->cur < P->nw ? &P->w[P->cur++] : NULL;
}

/* Reports that `what` was expected (for statement or key `after`) where
 * word `got` is, or at the end of the line when got is NULL. */
static int expected(struct parser *P, const struct tok *got, const char *what, const char *after)
{
	char b[32];
	if (!got)
		return perr(P, P->line, P->eol_col, "expected %s for '%s', found the end of the line",
			    what, after);
	return perr(P, got->line, got->col, "expected %s for '%s', found '%s'", what, after,
		    show(got, b));
}

static int to_double(const struct tok *t, double *out)
{
	char buf[MAX_WORD + 1];
	char *end;
	double v;
	memcpy(buf, t->s, t->n);
	buf[t->n] = 0;
	errno = 0;
	v = strtod(buf, &end);
	if (end == buf || *end != 0 || !isfinite(v))
		return -1;
	*out = v;
	return 0;
}

/* A number in [lo, hi] (lo excluded when open_lo). */
static int get_num(struct parser *P, const char *after, double lo, double hi, int open_lo,
		   double *out)
{
	const struct tok *t = next_word(P);
	double v;
	if (!t || to_double(t, &v) != 0)
		return expected(P, t, "a number", after);
	if (v < lo || v > hi || (open_lo && v == lo)) {
		char b[32];
		return perr(P, t->line, t->col, "'%s' for '%s' is out of range: want %s%g, %g]",
			    show(t, b), after, open_lo ? "(" : "[", lo, hi);
	}
	*out = v;
	return 0;
}

static int get_int(struct parser *P, const char *after, long lo, long hi, long *out)
{
	const struct tok *t = next_word(P);
	char buf[MAX_WORD + 1], b[32];
	char *end;
	long v;
	if (!t)
		return expected(P, t, "a whole number", after);
	memcpy(buf, t->s, t->n);
	buf[t->n] = 0;
	errno = 0;
	v = strtol(buf, &end, 10);
	if (end == buf || *end != 0)
		return expected(P, t, "a whole number", after);
	if (errno == ERANGE || v < lo || v > hi)
		return perr(P, t->line, t->col, "'%s' for '%s' is out of range: want %ld..%ld",
			    show(t, b), after, lo, hi);
	*out = v;
	return 0;
}

static int get_vec(struct parser *P, const char *after, double lo, double hi, v3 *out)
{
	double c[3];
	int i;
	for (i = 0; i < 3; i++)
		if (get_num(P, after, lo, hi, 0, &c[i]) != 0)
			return -1;
	*out = v3make(c[0], c[1], c[2]);
	return 0;
}

static int end_of_line(struct parser *P)
{
	const struct tok *t = next_word(P);
	char b[32];
	if (t)
		return perr(P, t->line, t->col, "unexpected '%s' at the end of the statement",
			    show(t, b));
	return 0;
}

/* ---- keyed statements ---------------------------------------------------- */

enum { K_NUM, K_VEC, K_NAME };

struct key {
	const char *name;
	int type;
	int required;
	double lo, hi;
	int open_lo;
};

struct val {
	int set;
	double num;
	v3 vec;
	struct tok tok; /* K_NAME: the word; else the key word */
};

#define NKEYS(k) ((int)(sizeof(k) / sizeof(k)[0]))

/* Reads "key value(s)" pairs to the end of the line, in any order, each at
 * most once; then checks the required ones. */
static int parse_keys(struct parser *P, const struct tok *stmt, const char *what,
		      const struct key *keys, int nkeys, struct val *vals)
{
	const struct tok *t;
	char b[32];
	int i;
	memset(vals, 0, sizeof(*vals) * (size_t)nkeys);
	while ((t = next_word(P)) != NULL) {
		for (i = 0; i < nkeys; i++)
			if (is_word(t, keys[i].name))
				break;
		if (i == nkeys) {
			char list[160];
			size_t k = 0;
			int j;
			for (j = 0; j < nkeys && k + 20 < sizeof list; j++)
				k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", j ? ", " : "",
						      keys[j].name);
			return perr(P, t->line, t->col, "unknown word '%s' in '%s' (known: %s)",
				    show(t, b), what, list);
		}
		if (vals[i].set)
			return perr(P, t->line, t->col, "'%s' given twice in '%s'", keys[i].name, what);
		vals[i].set = 1;
		vals[i].tok = *t;
		switch (keys[i].type) {
		case K_NUM:
			if (get_num(P, keys[i].name, keys[i].lo, keys[i].hi, keys[i].open_lo,
				    &vals[i].num) != 0)
				return -1;
			break;
		case K_VEC:
			if (get_vec(P, keys[i].name, keys[i].lo, keys[i].hi, &vals[i].vec) != 0)
				return -1;
			break;
		default: {
			const struct tok *n = next_word(P);
			if (!n)
				return expected(P, n, "a name", keys[i].name);
			vals[i].tok = *n;
			break;
		}
		}
	}
	for (i = 0; i < nkeys; i++)
		if (keys[i].required && !vals[i].set)
			return perr(P, stmt->line, stmt->col, "'%s' needs '%s'", what, keys[i].name);
	return 0;
}

static int grow(struct parser *P, void **arr, int *cap, int n, size_t elem, int limit,
		const struct tok *at, const char *what)
{
	void *q;
	int nc;
	if (n < *cap)
		return 0;
	if (n >= limit)
		return perr(P, at->line, at->col, "more than %d %s", limit, what);
	nc = *cap ? *cap * 2 : 16;
	if (nc > limit)
		nc = limit;
	q = realloc(*arr, (size_t)nc * elem);
	if (!q)
		return perr(P, at->line, at->col, "out of memory");
	*arr = q;
	*cap = nc;
	return 0;
}

static int find_material(struct parser *P, const struct tok *t)
{
	int i;
	char b[32];
	for (i = 0; i < P->sc->nmats; i++)
		if (is_word(t, P->sc->mats[i].name))
			return i;
	perr(P, t->line, t->col, "unknown material '%s' (define it with 'material' first)",
	     show(t, b));
	return -1;
}

static trace_object *new_object(struct parser *P, const struct tok *at)
{
	trace_scene *sc = P->sc;
	trace_object *o;
	if (grow(P, (void **)&sc->objs, &P->cap_objs, sc->nobjs, sizeof *sc->objs,
		 TRACE_MAX_OBJECTS, at, "objects") != 0)
		return NULL;
	o = &sc->objs[sc->nobjs++];
	memset(o, 0, sizeof *o);
	o->mat = -1;
	o->light = -1;
	return o;
}

/* Edges a, b from a corner: rejects a zero or vanishing area. */
static int flat_shape(struct parser *P, const struct tok *at, const char *what, v3 a, v3 b,
		      v3 *n)
{
	v3 c = v3cross(a, b);
	double la = v3len(a), lb = v3len(b), lc = v3len(c);
	if (!(la > 0) || !(lb > 0) || !(lc > 1e-9 * la * lb) || !(lc > 1e-18))
		return perr(P, at->line, at->col, "degenerate %s: its edges span no area", what);
	*n = v3scale(c, 1.0 / lc);
	return 0;
}

#define MC TRACE_MAX_COORD
#define MP TRACE_MAX_POWER

static int st_camera(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "eye", K_VEC, 1, -MC, MC, 0 },      { "look", K_VEC, 1, -MC, MC, 0 },
		{ "up", K_VEC, 0, -MC, MC, 0 },       { "fov", K_NUM, 1, 0, 179, 1 },
		{ "aperture", K_NUM, 0, 0, MC, 0 },   { "focus", K_NUM, 0, 0, MC, 1 },
	};
	struct val v[NKEYS(keys)];
	trace_camera *c = &P->sc->cam;
	v3 d, r;
	double ld, lr;
	if (P->seen_camera)
		return perr(P, s->line, s->col, "a second 'camera' (the first is on line %d)",
			    P->seen_camera);
	P->seen_camera = s->line;
	if (parse_keys(P, s, "camera", keys, NKEYS(keys), v) != 0)
		return -1;
	c->eye = v[0].vec;
	c->look = v[1].vec;
	c->up = v[2].set ? v[2].vec : v3make(0, 1, 0);
	c->fov = v[3].num;
	c->aperture = v[4].set ? v[4].num : 0;
	d = v3sub(c->look, c->eye);
	ld = v3len(d);
	if (!(ld > 1e-9))
		return perr(P, v[1].tok.line, v[1].tok.col, "camera 'look' is the 'eye' point");
	c->fwd = v3scale(d, 1.0 / ld);
	c->focus = v[5].set ? v[5].num : ld;
	r = v3cross(c->fwd, c->up);
	lr = v3len(r);
	if (!(lr > 1e-6 * v3len(c->up)) || !(lr > 0))
		return perr(P, v[2].set ? v[2].tok.line : s->line, v[2].set ? v[2].tok.col : s->col,
			    "camera 'up' is parallel to the view direction");
	c->right = v3scale(r, 1.0 / lr);
	c->upv = v3cross(c->right, c->fwd);
	c->tanv = tan(c->fov * 0.5 * 3.14159265358979323846 / 180.0);
	return 0;
}

static int st_material(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "color", K_VEC, 1, 0, 1, 0 },
		{ "exponent", K_NUM, 0, 1, MC, 0 },
		{ "emit", K_VEC, 0, 0, MP, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_scene *sc = P->sc;
	trace_material *m;
	const struct tok *name = next_word(P), *kind;
	char b[32];
	size_t i;
	int k;
	if (!name)
		return expected(P, name, "a material name", "material");
	if (name->n >= TRACE_NAME_MAX)
		return perr(P, name->line, name->col, "material name longer than %d bytes",
			    TRACE_NAME_MAX - 1);
	for (i = 0; i < name->n; i++) {
		unsigned char c = (unsigned char)name->s[i];
		if (!(isalpha(c) || c == '_' || (i > 0 && (isdigit(c) || c == '-'))))
			return perr(P, name->line, name->col,
				    "bad material name '%s' (letters, digits, '_' and '-', "
				    "starting with a letter or '_')",
				    show(name, b));
	}
	for (k = 0; k < sc->nmats; k++)
		if (is_word(name, sc->mats[k].name))
			return perr(P, name->line, name->col, "material '%s' defined twice",
				    show(name, b));
	kind = next_word(P);
	if (!kind || !(is_word(kind, "lambert") || is_word(kind, "glossy") ||
		       is_word(kind, "mirror")))
		return expected(P, kind, "lambert, glossy or mirror", "material");
	if (parse_keys(P, s, "material", keys, NKEYS(keys), v) != 0)
		return -1;
	if (is_word(kind, "glossy") && !v[1].set)
		return perr(P, s->line, s->col, "a glossy 'material' needs 'exponent'");
	if (!is_word(kind, "glossy") && v[1].set)
		return perr(P, v[1].tok.line, v[1].tok.col, "'exponent' is for glossy materials only");
	if (grow(P, (void **)&sc->mats, &P->cap_mats, sc->nmats, sizeof *sc->mats,
		 TRACE_MAX_MATERIALS, s, "materials") != 0)
		return -1;
	m = &sc->mats[sc->nmats++];
	memset(m, 0, sizeof *m);
	memcpy(m->name, name->s, name->n);
	m->name[name->n] = 0;
	m->kind = is_word(kind, "lambert") ? TRACE_LAMBERT
		  : is_word(kind, "glossy") ? TRACE_GLOSSY : TRACE_MIRROR;
	m->color = v[0].vec;
	m->exponent = v[1].set ? v[1].num : 0;
	m->emit = v[2].set ? v[2].vec : v3make(0, 0, 0);
	return 0;
}

static int st_sphere(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "center", K_VEC, 1, -MC, MC, 0 },
		{ "radius", K_NUM, 1, 0, MC, 1 },
		{ "material", K_NAME, 1, 0, 0, 0 },
		{ "velocity", K_VEC, 0, -MC, MC, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_object *o;
	int m;
	if (parse_keys(P, s, "sphere", keys, NKEYS(keys), v) != 0)
		return -1;
	if ((m = find_material(P, &v[2].tok)) < 0)
		return -1;
	if (!(o = new_object(P, s)))
		return -1;
	o->kind = TRACE_SPHERE;
	o->mat = m;
	o->p = v[0].vec;
	o->r = v[1].num;
	o->vel = v[3].set ? v[3].vec : v3make(0, 0, 0);
	return 0;
}

static int st_plane(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "point", K_VEC, 1, -MC, MC, 0 },
		{ "normal", K_VEC, 1, -MC, MC, 0 },
		{ "material", K_NAME, 1, 0, 0, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_object *o;
	double ln;
	int m;
	if (parse_keys(P, s, "plane", keys, NKEYS(keys), v) != 0)
		return -1;
	ln = v3len(v[1].vec);
	if (!(ln > 1e-12))
		return perr(P, v[1].tok.line, v[1].tok.col, "plane 'normal' is the zero vector");
	if ((m = find_material(P, &v[2].tok)) < 0)
		return -1;
	if (!(o = new_object(P, s)))
		return -1;
	o->kind = TRACE_PLANE;
	o->mat = m;
	o->p = v[0].vec;
	o->n = v3scale(v[1].vec, 1.0 / ln);
	return 0;
}

static int st_triangle(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "v0", K_VEC, 1, -MC, MC, 0 },       { "v1", K_VEC, 1, -MC, MC, 0 },
		{ "v2", K_VEC, 1, -MC, MC, 0 },       { "material", K_NAME, 1, 0, 0, 0 },
		{ "velocity", K_VEC, 0, -MC, MC, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_object *o;
	v3 a, b, n;
	int m;
	if (parse_keys(P, s, "triangle", keys, NKEYS(keys), v) != 0)
		return -1;
	a = v3sub(v[1].vec, v[0].vec);
	b = v3sub(v[2].vec, v[0].vec);
	if (flat_shape(P, s, "triangle", a, b, &n) != 0)
		return -1;
	if ((m = find_material(P, &v[3].tok)) < 0)
		return -1;
	if (!(o = new_object(P, s)))
		return -1;
	o->kind = TRACE_TRIANGLE;
	o->mat = m;
	o->p = v[0].vec;
	o->a = a;
	o->b = b;
	o->n = n;
	o->vel = v[4].set ? v[4].vec : v3make(0, 0, 0);
	return 0;
}

static int st_rect(struct parser *P, const struct tok *s, int is_light)
{
	static const struct key keys[] = {
		{ "corner", K_VEC, 1, -MC, MC, 0 },   { "edge1", K_VEC, 1, -MC, MC, 0 },
		{ "edge2", K_VEC, 1, -MC, MC, 0 },    { "material", K_NAME, 1, 0, 0, 0 },
		{ "velocity", K_VEC, 0, -MC, MC, 0 },
	};
	static const struct key lkeys[] = {
		{ "corner", K_VEC, 1, -MC, MC, 0 },   { "edge1", K_VEC, 1, -MC, MC, 0 },
		{ "edge2", K_VEC, 1, -MC, MC, 0 },    { "radiance", K_VEC, 1, 0, MP, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_scene *sc = P->sc;
	trace_object *o;
	v3 n;
	int m = -1;
	if (parse_keys(P, s, is_light ? "light rect" : "rect", is_light ? lkeys : keys,
		       is_light ? NKEYS(lkeys) : NKEYS(keys), v) != 0)
		return -1;
	if (flat_shape(P, s, is_light ? "light rect" : "rect", v[1].vec, v[2].vec, &n) != 0)
		return -1;
	if (!is_light && (m = find_material(P, &v[3].tok)) < 0)
		return -1;
	if (is_light) {
		trace_light *l;
		if (sc->nareas == TRACE_MAX_AREA_LIGHTS)
			return perr(P, s->line, s->col, "more than %d area lights",
				    TRACE_MAX_AREA_LIGHTS);
		if (grow(P, (void **)&sc->lights, &P->cap_lights, sc->nlights, sizeof *sc->lights,
			 TRACE_MAX_POINT_LIGHTS + TRACE_MAX_AREA_LIGHTS, s, "lights") != 0)
			return -1;
		if (!(o = new_object(P, s)))
			return -1;
		l = &sc->lights[sc->nlights];
		memset(l, 0, sizeof *l);
		l->kind = TRACE_AREA_LIGHT;
		l->power = v[3].vec;
		l->obj = sc->nobjs - 1;
		l->area = v3len(v3cross(v[1].vec, v[2].vec));
		o->light = sc->nlights;
		sc->area_index[sc->nareas++] = sc->nlights;
		sc->nlights++;
	} else {
		if (!(o = new_object(P, s)))
			return -1;
		o->vel = v[4].set ? v[4].vec : v3make(0, 0, 0);
	}
	o->kind = TRACE_RECT;
	o->mat = m;
	o->p = v[0].vec;
	o->a = v[1].vec;
	o->b = v[2].vec;
	o->n = n;
	return 0;
}

static int st_light(struct parser *P, const struct tok *s)
{
	static const struct key keys[] = {
		{ "position", K_VEC, 1, -MC, MC, 0 },
		{ "intensity", K_VEC, 1, 0, MP, 0 },
	};
	struct val v[NKEYS(keys)];
	trace_scene *sc = P->sc;
	const struct tok *kind = next_word(P);
	trace_light *l;
	if (!kind || !(is_word(kind, "point") || is_word(kind, "rect")))
		return expected(P, kind, "point or rect", "light");
	if (is_word(kind, "rect"))
		return st_rect(P, s, 1);
	if (parse_keys(P, s, "light point", keys, NKEYS(keys), v) != 0)
		return -1;
	if (P->npoint == TRACE_MAX_POINT_LIGHTS)
		return perr(P, s->line, s->col, "more than %d point lights", TRACE_MAX_POINT_LIGHTS);
	if (grow(P, (void **)&sc->lights, &P->cap_lights, sc->nlights, sizeof *sc->lights,
		 TRACE_MAX_POINT_LIGHTS + TRACE_MAX_AREA_LIGHTS, s, "lights") != 0)
		return -1;
	l = &sc->lights[sc->nlights++];
	memset(l, 0, sizeof *l);
	l->kind = TRACE_POINT_LIGHT;
	l->pos = v[0].vec;
	l->power = v[1].vec;
	l->obj = -1;
	P->npoint++;
	return 0;
}

static int once(struct parser *P, const struct tok *s, int *seen)
{
	char b[32];
	if (*seen)
		return perr(P, s->line, s->col, "a second '%s' (the first is on line %d)", show(s, b),
			    *seen);
	*seen = s->line;
	return 0;
}

static int statement(struct parser *P)
{
	const struct tok *s = next_word(P);
	trace_scene *sc = P->sc;
	char b[32];
	long k, h;
	if (is_word(s, "size")) {
		if (once(P, s, &P->seen_size) || get_int(P, "size", 1, TRACE_MAX_SIZE, &k) ||
		    get_int(P, "size", 1, TRACE_MAX_SIZE, &h))
			return -1;
		if (k * h > TRACE_MAX_PIXELS)
			return perr(P, s->line, s->col, "%ld x %ld is more than %ld pixels", k, h,
				    (long)TRACE_MAX_PIXELS);
		sc->width = (int)k;
		sc->height = (int)h;
		return end_of_line(P);
	}
	if (is_word(s, "camera"))
		return st_camera(P, s);
	if (is_word(s, "shutter")) {
		const struct tok *t1;
		if (once(P, s, &P->seen_shutter) || get_num(P, "shutter", -MC, MC, 0, &sc->t0))
			return -1;
		t1 = P->cur < P->nw ? &P->w[P->cur] : NULL;
		if (get_num(P, "shutter", -MC, MC, 0, &sc->t1))
			return -1;
		if (sc->t1 < sc->t0)
			return perr(P, t1->line, t1->col, "shutter closes before it opens");
		return end_of_line(P);
	}
	if (is_word(s, "bounces")) {
		if (once(P, s, &P->seen_bounces) ||
		    get_int(P, "bounces", 0, TRACE_MAX_BOUNCES, &k))
			return -1;
		P->bounces_col = P->w[P->cur - 1].col;
		sc->bounces = (int)k;
		return end_of_line(P);
	}
	if (is_word(s, "roulette")) {
		if (once(P, s, &P->seen_roulette) ||
		    get_int(P, "roulette", 0, TRACE_MAX_BOUNCES, &k))
			return -1;
		P->roulette_col = P->w[P->cur - 1].col;
		sc->roulette = (int)k;
		return end_of_line(P);
	}
	if (is_word(s, "background")) {
		if (once(P, s, &P->seen_bg) || get_vec(P, "background", 0, MP, &sc->background))
			return -1;
		return end_of_line(P);
	}
	if (is_word(s, "material"))
		return st_material(P, s);
	if (is_word(s, "sphere"))
		return st_sphere(P, s);
	if (is_word(s, "plane"))
		return st_plane(P, s);
	if (is_word(s, "triangle"))
		return st_triangle(P, s);
	if (is_word(s, "rect"))
		return st_rect(P, s, 0);
	if (is_word(s, "light"))
		return st_light(P, s);
	return perr(P, s->line, s->col,
		    "unknown statement '%s' (size, camera, shutter, bounces, roulette, background, "
		    "material, sphere, plane, triangle, rect, light)",
		    show(s, b));
}

void trace_scene_free(trace_scene *sc)
{
	if (!sc)
		return;
	free(sc->mats);
	free(sc->objs);
	free(sc->lights);
	sc->mats = NULL;
	sc->objs = NULL;
	sc->lights = NULL;
	sc->nmats = sc->nobjs = sc->nlights = sc->nareas = 0;
}

int trace_scene_parse(trace_scene *sc, const char *name, const char *text, size_t len,
		      char *err, size_t errlen)
{
	struct parser P;
	int r;
	if (err && errlen)
		err[0] = 0;
	memset(sc, 0, sizeof *sc);
	memset(&P, 0, sizeof P);
	P.name = name ? name : "scene";
	P.text = text;
	P.len = text ? len : 0;
	P.err = err;
	P.errlen = errlen;
	P.sc = sc;
	sc->width = 128;
	sc->height = 128;
	sc->t0 = 0;
	sc->t1 = 1;
	sc->roulette = -1;
	while ((r = read_line(&P)) == 1)
		if (P.nw > 0 && statement(&P) != 0) {
			r = -1;
			break;
		}
	if (r == 0 && !P.seen_camera) {
		perr(&P, P.line > 0 ? P.line : 1, 1, "the scene has no 'camera' statement");
		r = -1;
	}
	if (r == 0 && P.seen_roulette && sc->roulette >= sc->bounces) {
		perr(&P, P.seen_roulette, P.roulette_col,
		     "'roulette %d' would start at or after the last bounce (bounces %d)",
		     sc->roulette, sc->bounces);
		r = -1;
	}
	if (r == 0 && TRACE_PLAN_EFFECTS(sc->bounces, sc->nareas) > QRT_PLAN_MAX_EFFECTS) {
		perr(&P, P.seen_bounces ? P.seen_bounces : 1, P.seen_bounces ? P.bounces_col : 1,
		     "bounces %d with %d area lights needs %d sampler effects, more than %d",
		     sc->bounces, sc->nareas, TRACE_PLAN_EFFECTS(sc->bounces, sc->nareas),
		     QRT_PLAN_MAX_EFFECTS);
		r = -1;
	}
	if (r != 0) {
		trace_scene_free(sc);
		return -1;
	}
	return 0;
}
