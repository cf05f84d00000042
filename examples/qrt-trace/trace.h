/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace: a distribution ray tracer in the manner of Cook, Porter and
 * Carpenter, "Distributed Ray Tracing" (SIGGRAPH 1984): one Monte Carlo
 * estimate per pixel over pixel area, shutter time, lens area, area-light
 * area and BSDF directions, each drawn from the renderer sampler
 * (qrt/sampler.h) as a declared effect. See docs/tracer.md.
 *
 * The scene parser (trace_scene_parse) and the plan (trace_plan_build) are
 * separate from the program so that tests and fuzz harnesses can call them.
 */
#ifndef TRACE_H
#define TRACE_H

#include <stddef.h>
#include <stdint.h>

#include "qrt/sampler.h"
#include "vec.h"

/* Hard limits of the scene format (each is checked by the parser). */
#define TRACE_MAX_BOUNCES 16      /* bounces K: path vertices 0..K */
#define TRACE_MAX_AREA_LIGHTS 4   /* each adds one 2D effect per vertex */
#define TRACE_MAX_OBJECTS 100000
#define TRACE_MAX_MATERIALS 1000
#define TRACE_MAX_POINT_LIGHTS 1000
#define TRACE_MAX_SIZE 16384      /* image width or height */
#define TRACE_MAX_PIXELS (1L << 26)
#define TRACE_MAX_COORD 1e6       /* |coordinate|, radius, distance */
#define TRACE_MAX_POWER 1e6       /* emission, intensity, radiance */
#define TRACE_NAME_MAX 32         /* material name, including the NUL */

enum trace_mat_kind { TRACE_LAMBERT, TRACE_GLOSSY, TRACE_MIRROR };

typedef struct trace_material {
	char name[TRACE_NAME_MAX];
	int kind;        /* enum trace_mat_kind */
	v3 color;        /* albedo / specular reflectance, each in [0, 1] */
	double exponent; /* glossy: Phong exponent n >= 1 */
	v3 emit;         /* emitted radiance (counted on every hit, never sampled) */
} trace_material;

enum trace_obj_kind { TRACE_SPHERE, TRACE_PLANE, TRACE_TRIANGLE, TRACE_RECT };

typedef struct trace_object {
	int kind;   /* enum trace_obj_kind */
	int mat;    /* index into materials; -1 for an area light's rectangle */
	int light;  /* area light index for its rectangle, else -1 */
	v3 p;       /* sphere centre, plane point, triangle vertex 0, rect corner */
	v3 a, b;    /* triangle/rect edges from p; unused otherwise */
	v3 n;       /* plane, triangle, rect: unit normal (a x b normalized) */
	double r;   /* sphere radius */
	v3 vel;     /* world units per unit of shutter time; 0 for static */
} trace_object;

enum trace_light_kind { TRACE_POINT_LIGHT, TRACE_AREA_LIGHT };

typedef struct trace_light {
	int kind;
	v3 pos;      /* point light: position */
	v3 power;    /* point light: intensity (per steradian); area: radiance */
	int obj;     /* area light: its rectangle object (one-sided, along n) */
	double area; /* area light: |a x b| */
} trace_light;

typedef struct trace_camera {
	v3 eye, look, up;
	double fov;      /* vertical field of view, degrees, in (0, 180) */
	double aperture; /* lens radius; 0 is a pinhole */
	double focus;    /* focus distance along the view direction */
	/* derived by the parser: */
	v3 fwd, right, upv; /* orthonormal, right-handed image frame */
	double tanv;        /* tan(fov / 2) */
} trace_camera;

typedef struct trace_scene {
	int width, height;  /* default image size (`size`) */
	trace_camera cam;
	double t0, t1;      /* shutter interval */
	int bounces;        /* K: BSDF-sampled bounces after the camera hit */
	int roulette;       /* first bounce with Russian roulette; -1: none */
	v3 background;      /* radiance of rays that leave the scene */
	trace_material *mats;
	int nmats;
	trace_object *objs;
	int nobjs;
	trace_light *lights;
	int nlights, nareas; /* all lights; area lights among them */
	int area_index[TRACE_MAX_AREA_LIGHTS]; /* light index of each area light */
} trace_scene;

/*
 * Parses a scene from text[0..len) (not NUL-terminated; a NUL byte is an
 * error). name is used in messages. On success returns 0 and *sc owns heap
 * memory (trace_scene_free). On failure returns -1, frees everything it
 * allocated, and writes one line "name:line:column: message" into
 * err[0..errlen). Never exits, never prints.
 */
int trace_scene_parse(trace_scene *sc, const char *name, const char *text, size_t len,
		      char *err, size_t errlen);
void trace_scene_free(trace_scene *sc);

/* The built-in scenes (examples/qrt-trace/scenes/NAME.scene, compiled in). */
typedef struct trace_builtin {
	const char *name;
	const char *const *lines; /* NULL-terminated */
} trace_builtin;
extern const trace_builtin trace_builtins[];
extern const size_t trace_nbuiltins;
/* The text of a built-in scene, malloc'ed (free it); NULL if no such name. */
char *trace_builtin_text(const char *name, size_t *len);

/*
 * The dimension plan (a qrt_plan, qrt/sampler.h): which effects a render
 * draws. Each field is the effect's handle in pl->qp, or -1 when not
 * declared. From the scene (all = 0): pixel always; time when something
 * moves during a shutter of non-zero length; lens when the aperture is
 * non-zero; at each path vertex v = 0..K one light effect per area light
 * ("lightV", then "light1_V", ... for further lights); bsdfV for v < K when
 * a Lambertian or glossy material exists; rrV for roulette <= v < K. With
 * all = 1 every effect is declared and drawn whether used or not (at least
 * one light effect per vertex even without area lights).
 */
typedef struct trace_plan {
	qrt_plan qp;
	int all;
	int pixel, time, lens;
	int light[TRACE_MAX_BOUNCES + 1][TRACE_MAX_AREA_LIGHTS];
	int nlight; /* light effects per vertex (nareas, or >= 1 with all) */
	int bsdf[TRACE_MAX_BOUNCES];
	int rr[TRACE_MAX_BOUNCES];
} trace_plan;

/* Effects of the largest plan (--plan all) of a scene with K bounces and L
 * area lights; the parser refuses scenes above QRT_PLAN_MAX_EFFECTS. */
#define TRACE_PLAN_EFFECTS(K, L) (3 + ((K) + 1) * ((L) > 1 ? (L) : 1) + 2 * (K))

/* 0, or the negative QRT_E... code of a failed qrt_plan_add (which the
 * parser's limits rule out). */
int trace_plan_build(trace_plan *pl, const trace_scene *sc, int all);
/* "pixel:2 time:1 ..." into buf (QRT_PLAN_TEXT_MAX bytes); returns buf. */
char *trace_plan_describe(const trace_plan *pl, char *buf, size_t n);

/* Ray-scene intersection (geom.c). */
typedef struct trace_hit {
	double t;
	int obj;
	v3 p, n; /* point; unit geometric normal facing the incoming ray */
	int front; /* 1 when the ray hit the side the stored normal points to */
} trace_hit;

int trace_intersect(const trace_scene *sc, v3 o, v3 d, double time, double tmax,
		    trace_hit *h);
/* 1 when anything but object `skip` (-1: none) lies on o + t d, 0 < t < tmax. */
int trace_occluded(const trace_scene *sc, v3 o, v3 d, double time, double tmax, int skip);

/* One render (render.c). */
typedef struct trace_render {
	const trace_scene *sc;
	const trace_plan *pl;
	int width, height;
	uint32_t spp;
	int threads;           /* >= 1 */
	int technique;         /* enum qrt_technique */
	uint64_t seed;
	int progress;          /* draw a progress bar on stderr */
	/* outputs, width * height * 3 floats, row 0 at the top; se may be
	 * NULL (the standard error of each pixel's mean, 0 when spp = 1) */
	float *rgb, *se;
	uint64_t draws;        /* out: sampler dimensions drawn in all */
} trace_render;

/* Renders; 0, or -1 with a one-line reason in err. Every random number
 * comes from qrt_sampler_get1d/get2d of an effect of the plan. The image
 * depends on the scene, plan, size, spp, technique and seed only: never on
 * the thread count. */
int trace_render_run(trace_render *R, char *err, size_t errlen);

/* Threads (thread.c): runs fn(arg[k]) for k < n on n threads and waits. */
typedef struct trace_mutex trace_mutex;
int trace_threads_run(int n, void (*fn)(void *), void **arg);
trace_mutex *trace_mutex_new(void);
void trace_mutex_lock(trace_mutex *m);
void trace_mutex_unlock(trace_mutex *m);
void trace_mutex_free(trace_mutex *m);

#endif
