/* SPDX-License-Identifier: MIT */
/*
 * scenes/fan.h - the spinning-fan scene of slides 37-41: B blades rotating
 * about the image centre during the shutter interval t in [0, 1); a pixel's
 * value is the fraction of pixel area x shutter time covered by blades.
 *
 * Geometry (pixel units, relative to the rotation centre (cx, cy)): blade k
 * at time t is the convex quadrilateral with vertices at polar (r0, a),
 * (r1, a), (r1, a + width), (r0, a + width), a = phase + 2 pi k / B +
 * omega t: two edges along rays from the centre and two chords. Blades are
 * disjoint (B * width < 2 pi), so coverage areas add.
 *
 * The exact reference (fan_ref_pixel): for a fixed t, the area of pixel
 * and blade is exact (the square clipped by the blade's four half-planes,
 * shoelace formula). As a function of t that area is analytic except where
 * the clipped polygon changes shape: when a blade edge line passes a pixel
 * corner, or a blade vertex crosses a pixel edge line. Those times have
 * closed forms (acos/asin); between them Gauss-Legendre converges
 * geometrically (fan_ref_adaptive checks two orders on every piece and
 * bisects where they disagree). The tests compare with brute-force counting
 * and with a plain midpoint rule in time.
 *
 * The scene declares which dimensions it needs: x, y and t when omega != 0;
 * a fan that does not move (omega = 0) needs no time dimension (dims = 2).
 * The code is in fan.c, linked by the spinfan program and the tests.
 */
#ifndef SCENES_FAN_H
#define SCENES_FAN_H

#include <math.h>
#include <stdint.h>

#include "qrt/common.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define FAN_MAX_BLADES 16u
#define FAN_MAX_SIDE 16384u
/* Breakpoints per blade and pixel: 4 edges x 4 corners + 4 vertices x 4
 * lines, 2 solutions each, per turn of the fan; turns <= FAN_MAX_TURNS. */
#define FAN_MAX_TURNS 4u
#define FAN_MAX_EVENTS (64u * (FAN_MAX_TURNS + 1u))

typedef struct fan_scene {
	uint32_t w, h;      /* pixels */
	double cx, cy;      /* rotation centre, pixel units from the image corner */
	unsigned blades;
	double r0, r1;      /* inner and outer radius (pixels) */
	double width;       /* angular width of a blade (radians) */
	double phase;       /* angle of blade 0's leading ray at t = 0 */
	double omega;       /* rotation over the shutter interval (radians, >= 0) */
	unsigned dims;      /* sampled dimensions: 3 (x, y, t) or 2 if omega = 0 */
	/* blade 0 at t = 0, derived: vertex polar angles and edge normals */
	double vr[4], va[4];   /* vertex radius and angle (blade 0, t = 0) */
	double ena[4], ed[4];  /* edge normal angle and offset: n . p = ed */
	double elo[4], ehi[4]; /* distance from the centre along edge e: range */
	double enx[4], eny[4]; /* cos, sin of ena */
	double kc, ks;         /* cos, sin of the blade spacing 2 pi / blades */
} fan_scene;

/* Breakpoints found with this much slack are kept: an extra breakpoint
 * costs one more quadrature interval, a missing one costs accuracy. */
#define FAN_EVENT_SLACK 1e-9

/** What fan_scene_init() builds. */
typedef struct fan_params {
	unsigned blades;  /* 1 .. FAN_MAX_BLADES */
	double width;     /* angular width of a blade, radians, below pi */
	double turn;      /* rotation during the shutter, radians, >= 0 */
	double r0, r1;    /* inner and outer radius, fractions of the shorter side */
} fan_params;

/* The talk's fan's blade count: the smallest for which the derivation holds
 * in the whole frame (docs/experiments.md): 0.75 cos(90/B deg) >= sqrt(2)/2. */
#define FAN_TALK_BLADES 5u

/* Largest outer radius, in image sides. */
#define FAN_MAX_RADIUS 4.0

/**
 * The talk's fan (docs/experiments.md derives it): `blades` equal blades
 * and gaps (width pi / blades), from 0.02 to 0.75 of the side, turning one
 * blade width during the shutter. Every point between r0 and r1 cos(width/2)
 * is then covered for a fraction of the shutter that is a triangle wave in
 * its angle, uniform over [0, 1] across the image; for blades >= 5 that
 * holds in the whole frame but the few pixels within r0 of the centre.
 */
void fan_params_talk(fan_params *p, unsigned blades);

/**
 * The smaller fan of the first version of the experiment: 3 blades 40
 * degrees wide from 0.1 to 0.45 of the side, turning 60 degrees.
 */
void fan_params_small(fan_params *p);

/**
 * A fan for a w x h image, centred on the image centre (a pixel corner when
 * w, h are even), blade 0's leading edge on the +x axis at t = 0.
 * QRT_EINVAL for a size of 0 or above FAN_MAX_SIDE, a blade count outside
 * 1..FAN_MAX_BLADES, a width not in (0, pi) or blades that would overlap, a
 * turn outside [0, 2 pi FAN_MAX_TURNS], radii not 0 < r0 < r1 <=
 * FAN_MAX_RADIUS, NaN anywhere.
 */
int fan_scene_init(fan_scene *s, uint32_t w, uint32_t h, const fan_params *p);

/** Angle of blade k at time t. */
double fan_blade_angle(const fan_scene *s, unsigned k, double t);

/** 1 if point (x, y) (pixel units from the image corner) is on a blade at t. */
int fan_covered(const fan_scene *s, double x, double y, double t);

/** Exact area of pixel (px, py) covered by blade k at time t. */
double fan_blade_area(const fan_scene *s, uint32_t px, uint32_t py,
		      unsigned k, double t);

/**
 * The times in (0, 1) where blade k's area in pixel (px, py) is not
 * analytic, unsorted; returns the count (at most FAN_MAX_EVENTS).
 */
unsigned fan_events(const fan_scene *s, uint32_t px, uint32_t py,
		    unsigned k, double *ev);

/** 1 if blade k can never touch pixel (px, py): outside the blade's annulus. */
int fan_blade_misses(const fan_scene *s, uint32_t px, uint32_t py);

/**
 * The exact pixel value: covered area x time / (pixel area x shutter), by
 * n-point Gauss-Legendre (nodes x, weights wt on [-1, 1]) on each interval
 * between breakpoints. *nevents (if not NULL) gets the breakpoint count.
 */
double fan_ref_pixel(const fan_scene *s, uint32_t px, uint32_t py,
		     unsigned n, const double *x, const double *wt,
		     unsigned *nevents);

/** Gauss-Legendre node pairs for fan_ref_adaptive(): n1 < n2 points. */
typedef struct fan_quad {
	unsigned n1, n2;
	const double *x1, *w1, *x2, *w2;
} fan_quad;

/**
 * 0 when blade k's wedge, swept over the whole shutter, misses pixel
 * (px, py), so its area there is 0 at every time; 1 when it may touch it.
 */
int fan_blade_sweeps(const fan_scene *s, uint32_t px, uint32_t py, unsigned k);

/**
 * The exact pixel value as fan_ref_pixel(), with each smooth piece
 * integrated adaptively (q->n2-point GL checked against q->n1-point GL,
 * bisected until they agree to tol per unit time). *err gets the summed
 * n1/n2 differences, *bad the pieces that did not converge (0 expected),
 * *nevents the breakpoint count; each may be NULL.
 */
double fan_ref_adaptive(const fan_scene *s, uint32_t px, uint32_t py,
			const fan_quad *q, double tol, double *err,
			unsigned *bad, unsigned *nevents);

/* Gauss-Legendre orders of the reference: GL16 per piece, checked by GL8. */
#define FAN_REF_GL1 8u
#define FAN_REF_GL2 16u

/** What fan_reference_image() found. */
typedef struct fan_ref_info {
	double max_err;          /* largest pixel sum of |GL16 - GL8| */
	unsigned long unconverged; /* pieces at the bisection depth limit */
	unsigned long events, max_events; /* breakpoints: all, most in a pixel */
	size_t partly, touched;  /* pixels with 0 < v < 1, with v > 0 */
	double mean;             /* mean pixel value */
	uint32_t bad_x, bad_y;   /* QRT_ERANGE from a value outside [0, 1] */
	double bad_value;
} fan_ref_info;

/**
 * The reference image ref[py * w + px] by fan_ref_adaptive() (GL16 checked
 * by GL8 to 1e-13 per unit time). QRT_ERANGE when a pixel value falls
 * outside [0, 1] or the quadrature did not converge (info says which);
 * no reference is a reference then.
 */
int fan_reference_image(const fan_scene *s, double *ref, fan_ref_info *info);

#endif /* SCENES_FAN_H */
