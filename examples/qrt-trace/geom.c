/* SPDX-License-Identifier: MIT */
/* qrt-trace: ray intersection with spheres, planes, triangles and
 * parallelograms, each moved to its place at the ray's time (see trace.h). */
#include "trace.h"

/* Hits closer than this along a ray are ignored; ray origins are also
 * offset off the surface they leave (render.c), so this only catches
 * rounding. */
#define T_MIN 1e-9

static int hit_sphere(const trace_object *o, v3 org, v3 d, double time, double tmax, double *t)
{
	v3 c = v3mad(o->p, o->vel, time);
	v3 oc = v3sub(org, c);
	double b = v3dot(oc, d);
	double cc = v3dot(oc, oc) - o->r * o->r;
	double disc = b * b - cc, s, x;
	if (disc < 0)
		return 0;
	s = sqrt(disc);
	x = -b - s;
	if (x <= T_MIN)
		x = -b + s;
	if (x <= T_MIN || x >= tmax)
		return 0;
	*t = x;
	return 1;
}

/* Triangle (tri = 1: u, v >= 0, u + v <= 1) or parallelogram (u, v in
 * [0, 1]) p + u a + v b, by Moller and Trumbore's method. */
static int hit_flat(const trace_object *o, v3 org, v3 d, double time, double tmax, int tri,
		    double *t)
{
	v3 p = v3mad(o->p, o->vel, time);
	v3 pv = v3cross(d, o->b);
	double det = v3dot(o->a, pv), inv, u, v, x;
	v3 tv, qv;
	if (det == 0)
		return 0;
	inv = 1.0 / det;
	tv = v3sub(org, p);
	u = v3dot(tv, pv) * inv;
	if (u < 0 || u > 1)
		return 0;
	qv = v3cross(tv, o->a);
	v = v3dot(d, qv) * inv;
	if (v < 0 || (tri ? u + v > 1 : v > 1))
		return 0;
	x = v3dot(o->b, qv) * inv;
	if (x <= T_MIN || x >= tmax)
		return 0;
	*t = x;
	return 1;
}

static int hit_plane(const trace_object *o, v3 org, v3 d, double tmax, double *t)
{
	double dn = v3dot(d, o->n), x;
	if (dn == 0)
		return 0;
	x = v3dot(v3sub(o->p, org), o->n) / dn;
	if (!(x > T_MIN) || x >= tmax)
		return 0;
	*t = x;
	return 1;
}

static int hit_one(const trace_object *o, v3 org, v3 d, double time, double tmax, double *t)
{
	switch (o->kind) {
	case TRACE_SPHERE:
		return hit_sphere(o, org, d, time, tmax, t);
	case TRACE_PLANE:
		return hit_plane(o, org, d, tmax, t);
	case TRACE_TRIANGLE:
		return hit_flat(o, org, d, time, tmax, 1, t);
	default:
		return hit_flat(o, org, d, time, tmax, 0, t);
	}
}

int trace_intersect(const trace_scene *sc, v3 org, v3 d, double time, double tmax, trace_hit *h)
{
	int i, best = -1;
	double t, bt = tmax;
	const trace_object *o;
	v3 n;
	for (i = 0; i < sc->nobjs; i++)
		if (hit_one(&sc->objs[i], org, d, time, bt, &t)) {
			bt = t;
			best = i;
		}
	if (best < 0)
		return 0;
	o = &sc->objs[best];
	h->t = bt;
	h->obj = best;
	h->p = v3mad(org, d, bt);
	if (o->kind == TRACE_SPHERE)
		n = v3scale(v3sub(h->p, v3mad(o->p, o->vel, time)), 1.0 / o->r);
	else
		n = o->n;
	h->front = v3dot(d, n) < 0;
	h->n = h->front ? n : v3scale(n, -1.0);
	return 1;
}

int trace_occluded(const trace_scene *sc, v3 org, v3 d, double time, double tmax, int skip)
{
	int i;
	double t;
	for (i = 0; i < sc->nobjs; i++)
		if (i != skip && hit_one(&sc->objs[i], org, d, time, tmax, &t))
			return 1;
	return 0;
}
