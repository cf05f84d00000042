/* SPDX-License-Identifier: MIT */
/* L2 discrepancies by their closed forms: see qrt/discrepancy.h. */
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

int qrt_discrepancy_l2(enum qrt_l2_kind kind, const double *pts, size_t n,
		       unsigned d, double *disc, double *disc_squared)
{
	struct csum s1 = { 0, 0 }, s2 = { 0, 0 };
	double c0, sq, dn = (double)n;
	size_t i, j;
	unsigned k;
	int rc;
	if (!pts || n == 0 || d == 0 || n > SIZE_MAX / d ||
	    (unsigned)kind > (unsigned)QRT_L2_MIXTURE)
		return QRT_EINVAL;
	if ((rc = qrti_check(pts, n, d, NULL)))
		return rc;
	switch (kind) {
	case QRT_L2_STAR:
		c0 = pow(1.0 / 3.0, (double)d);
		break;
	case QRT_L2_CENTERED:
		c0 = pow(13.0 / 12.0, (double)d);
		break;
	case QRT_L2_WRAPAROUND:
		c0 = -pow(4.0 / 3.0, (double)d);
		break;
	default:
		c0 = pow(19.0 / 12.0, (double)d);
		break;
	}
	if (kind != QRT_L2_WRAPAROUND)
		for (i = 0; i < n; i++) {
			double p = 1;
			for (k = 0; k < d; k++)
				p *= k1(kind, pts[i * d + k]);
			cadd(&s1, p);
		}
	/* the pair sum is symmetric: diagonal once, each off-diagonal pair twice */
	for (i = 0; i < n; i++) {
		const double *a = pts + i * d;
		double p = 1;
		for (k = 0; k < d; k++)
			p *= k2(kind, a[k], a[k]);
		cadd(&s2, p);
		for (j = i + 1; j < n; j++) {
			const double *b = pts + j * d;
			p = 2;
			for (k = 0; k < d; k++)
				p *= k2(kind, a[k], b[k]);
			cadd(&s2, p);
		}
	}
	/* L2-star: k1 carries the 1/2 per dimension, i.e. 2^(1-d) = 2 * 2^-d */
	sq = c0 - 2.0 * cval(&s1) / dn + cval(&s2) / (dn * dn);
	if (sq < 0)
		sq = 0;
	if (disc_squared)
		*disc_squared = sq;
	if (disc)
		*disc = sqrt(sq);
	return 0;
}
