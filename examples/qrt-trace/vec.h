/* SPDX-License-Identifier: MIT */
/* qrt-trace: 3-vectors in double precision. */
#ifndef TRACE_VEC_H
#define TRACE_VEC_H

#include <math.h>

typedef struct v3 {
	double x, y, z;
} v3;

static inline v3 v3make(double x, double y, double z)
{
	v3 r;
	r.x = x;
	r.y = y;
	r.z = z;
	return r;
}
static inline v3 v3add(v3 a, v3 b) { return v3make(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline v3 v3sub(v3 a, v3 b) { return v3make(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline v3 v3mul(v3 a, v3 b) { return v3make(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline v3 v3scale(v3 a, double s) { return v3make(a.x * s, a.y * s, a.z * s); }
/* a + b * s */
static inline v3 v3mad(v3 a, v3 b, double s)
{
	return v3make(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}
static inline double v3dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline v3 v3cross(v3 a, v3 b)
{
	return v3make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3len(v3 a) { return sqrt(v3dot(a, a)); }
/* a / |a|; the caller makes sure |a| > 0. */
static inline v3 v3norm(v3 a) { return v3scale(a, 1.0 / v3len(a)); }
static inline double v3max(v3 a)
{
	double m = a.x > a.y ? a.x : a.y;
	return m > a.z ? m : a.z;
}

/* An orthonormal basis (t, b, n) around the unit vector n (Frisvad's
 * construction with the Duff et al. 2017 fix for n.z < 0). */
static inline void v3basis(v3 n, v3 *t, v3 *b)
{
	double s = n.z >= 0 ? 1.0 : -1.0;
	double a = -1.0 / (s + n.z);
	double c = n.x * n.y * a;
	*t = v3make(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
	*b = v3make(c, s + n.y * n.y * a, -n.y);
}

#endif
