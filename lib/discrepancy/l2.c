/* SPDX-License-Identifier: MIT */
/* L2 discrepancies by their closed forms: see qrt/discrepancy.h. */
#include <float.h>
#include <math.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

/* Neumaier's compensated sum: the closed forms subtract O(1) sums to get an
 * O(1/n) result, so plain summation would lose digits as n grows. */
struct csum {
	double s, c;
};

static void cadd(struct csum *a, double v)
{
	double t = a->s + v;
	if (fabs(a->s) >= fabs(v))
		a->c += (a->s - t) + v;
	else
		a->c += (v - t) + a->s;
	a->s = t;
}

static double cval(const struct csum *a) { return a->s + a->c; }

/* One-point and pair kernels (Hickernell 1998; Zhou, Fang, Ning 2013;
 * Warnock 1972), the same expressions SciPy's _qmc_cy.pyx evaluates. */
static double k1(enum qrt_l2_kind kind, double x)
{
	double a = fabs(x - 0.5);
	switch (kind) {
	case QRT_L2_STAR:
		return (1.0 - x * x) / 2.0;
	case QRT_L2_CENTERED:
		return 1.0 + 0.5 * a - 0.5 * a * a;
	case QRT_L2_MIXTURE:
		return 5.0 / 3.0 - 0.25 * a - 0.25 * a * a;
	default:
		return 0;
	}
}

static double k2(enum qrt_l2_kind kind, double x, double y)
{
	double a = fabs(x - 0.5), b = fabs(y - 0.5), c = fabs(x - y);
	switch (kind) {
	case QRT_L2_STAR:
		return 1.0 - (x > y ? x : y);
	case QRT_L2_CENTERED:
		return 1.0 + 0.5 * a + 0.5 * b - 0.5 * c;
	case QRT_L2_WRAPAROUND:
		return 1.5 - c * (1.0 - c);
	default:
		return 15.0 / 8.0 - 0.25 * a - 0.25 * b - 0.75 * c + 0.5 * c * c;
	}
}

/* ---- numbers with a separate exponent ---------------------------------------
 *
 * In d dimensions the closed forms are differences of products of d factors
 * (c0 = (13/12)^d, (19/12)^d, (4/3)^d or 3^-d, and one product per point or
 * pair): they overflow from d of about 1600 to 9000, and L2-star's
 * underflow from d of about 700, while the discrepancy itself is still a
 * double. So each product is kept as m * 2^e (m renormalised with frexp)
 * and the compensated sums carry an exponent of their own. Every factor is
 * 0 or in [2^-55, 2] (1 - x for a double x < 1 is at least 2^-53), so 16
 * factors never leave the double range between renormalisations. */
#define RENORM_EVERY 16

struct xnum {
	double m;
	long long e; /* value m * 2^e */
};

static void xnorm(struct xnum *x)
{
	int ex;
	if (x->m == 0)
		return;
	x->m = frexp(x->m, &ex);
	x->e += ex;
}

/* ldexp with a shift that may not fit an int: anything beyond 2200 bits is
 * past the double range either way */
static double ldexp_ll(double m, long long e)
{
	if (e > 2200)
		e = 2200;
	if (e < -2200)
		e = -2200;
	return ldexp(m, (int)e);
}

/* Neumaier sum of numbers m * 2^e, in units of 2^E with E the largest
 * exponent added so far. */
struct xsum {
	struct csum c;
	long long E;
	int empty;
};

static void xadd(struct xsum *a, double m, long long e)
{
	if (e == a->E && !a->empty) { /* the usual case: no shift */
		cadd(&a->c, m);
		return;
	}
	if (m == 0)
		return;
	if (a->empty) {
		a->E = e;
		a->empty = 0;
	} else if (e > a->E) {
		a->c.s = ldexp_ll(a->c.s, a->E - e);
		a->c.c = ldexp_ll(a->c.c, a->E - e);
		a->E = e;
	}
	cadd(&a->c, ldexp_ll(m, e - a->E));
}

/* base^d by squaring, with the exponent kept apart */
static struct xnum xpow(double base, unsigned d)
{
	struct xnum r = { 1, 0 }, b = { 0, 0 };
	b.m = base;
	xnorm(&b);
	while (d) {
		if (d & 1) {
			r.m *= b.m;
			r.e += b.e;
			xnorm(&r);
		}
		d >>= 1;
		if (d) {
			b.m *= b.m;
			b.e *= 2;
			xnorm(&b);
		}
	}
	return r;
}

/* One product as m * 2^e, from its factors f(k), k < d. */
#define XPRODUCT(out, init, d, factor)                                        \
	do {                                                                  \
		unsigned k_ = 0, end_;                                        \
		(out).m = (init);                                             \
		(out).e = 0;                                                  \
		if ((d) <= RENORM_EVERY) {                                    \
			for (; k_ < (d); k_++)                                \
				(out).m *= (factor);                          \
			break;                                                \
		}                                                             \
		for (;;) {                                                    \
			end_ = (d) - k_ > RENORM_EVERY ? k_ + RENORM_EVERY : (d); \
			for (; k_ < end_; k_++)                               \
				(out).m *= (factor);                          \
			if (k_ == (d))                                        \
				break;                                        \
			xnorm(&(out));                                        \
		}                                                             \
	} while (0)

/* v = m * 2^e as a double in the normal range, or QRT_ERANGE */
static int xto_double(double m, long long e, double *v)
{
	int ex;
	if (m == 0) {
		*v = 0;
		return 0;
	}
	m = frexp(m, &ex);
	e += ex; /* v = m * 2^e, m in [0.5, 1) */
	if (e > DBL_MAX_EXP || e - 1 < DBL_MIN_EXP - 1)
		return QRT_ERANGE;
	*v = ldexp(m, (int)e);
	return 0;
}

int qrt_discrepancy_l2(enum qrt_l2_kind kind, const double *pts, size_t n,
		       unsigned d, double *disc, double *disc_squared)
{
	struct xsum s1 = { { 0, 0 }, 0, 1 }, s2 = { { 0, 0 }, 0, 1 };
	struct xsum tot = { { 0, 0 }, 0, 1 };
	struct xnum c0, p;
	double dn = (double)n, sqm, vd = 0, vs = 0;
	long long sqe;
	size_t i, j;
	int rc, ex;
	if (!pts || n == 0 || d == 0 || n > SIZE_MAX / d ||
	    (unsigned)kind > (unsigned)QRT_L2_MIXTURE)
		return QRT_EINVAL;
	if ((rc = qrti_check(pts, n, d, NULL)))
		return rc;
	switch (kind) {
	case QRT_L2_STAR:
		c0 = xpow(1.0 / 3.0, d);
		break;
	case QRT_L2_CENTERED:
		c0 = xpow(13.0 / 12.0, d);
		break;
	case QRT_L2_WRAPAROUND:
		c0 = xpow(4.0 / 3.0, d);
		c0.m = -c0.m;
		break;
	default:
		c0 = xpow(19.0 / 12.0, d);
		break;
	}
	if (kind != QRT_L2_WRAPAROUND)
		for (i = 0; i < n; i++) {
			const double *a = pts + i * d;
			XPRODUCT(p, 1.0, d, k1(kind, a[k_]));
			xadd(&s1, p.m, p.e);
		}
	/* the pair sum is symmetric: diagonal once, each off-diagonal pair twice */
	for (i = 0; i < n; i++) {
		const double *a = pts + i * d;
		XPRODUCT(p, 1.0, d, k2(kind, a[k_], a[k_]));
		xadd(&s2, p.m, p.e);
		for (j = i + 1; j < n; j++) {
			const double *b = pts + j * d;
			XPRODUCT(p, 2.0, d, k2(kind, a[k_], b[k_]));
			xadd(&s2, p.m, p.e);
		}
	}
	/* sq = c0 - 2 s1 / n + s2 / n^2 (L2-star: k1 carries the 1/2 per
	 * dimension, i.e. 2^(1-d) = 2 * 2^-d) */
	xadd(&tot, c0.m, c0.e);
	if (!s1.empty) {
		xadd(&tot, -2.0 * s1.c.s / dn, s1.E);
		xadd(&tot, -2.0 * s1.c.c / dn, s1.E);
	}
	if (!s2.empty) {
		xadd(&tot, s2.c.s / dn / dn, s2.E);
		xadd(&tot, s2.c.c / dn / dn, s2.E);
	}
	sqm = tot.empty ? 0 : cval(&tot.c);
	sqe = tot.E;
	if (!(sqm > 0)) /* rounding made it negative */
		sqm = 0;
	if (disc_squared && (rc = xto_double(sqm, sqe, &vs)))
		return rc;
	if (disc && sqm > 0) {
		/* sqrt(m 2^e) with e even */
		sqm = frexp(sqm, &ex);
		sqe += ex;
		if (sqe % 2) {
			sqm *= 2;
			sqe -= 1;
		}
		if ((rc = xto_double(sqrt(sqm), sqe / 2, &vd)))
			return rc;
	}
	if (disc_squared)
		*disc_squared = vs;
	if (disc)
		*disc = vd;
	return 0;
}
