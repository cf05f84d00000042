/* SPDX-License-Identifier: MIT */
/* Edge (halfplane) discrepancy: see qrt/discrepancy.h and docs/discrepancy.md. */
#include <math.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

static const double corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };

double qrti_left_area(const double *a, const double *b)
{
	/* Clip the square (counter-clockwise) to the closed left halfplane.
	 * Which corners are in comes from the exact predicate; a crossing on
	 * an edge is placed by the rounded signed distances, clamped to the
	 * edge, so the area is continuous in the line. The crossings depend
	 * only on the direction of the line, so (dx, dy) is first scaled by a
	 * power of two (exact) to a largest component in [0.5, 1): with
	 * subnormal differences the products dy * (cx - ax) would underflow
	 * and put the crossing on a corner. */
	double poly[8][2], dx = b[0] - a[0], dy = b[1] - a[1], area = 0;
	double dist[4], big = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
	int side[4], i, m = 0, ex;
	if (big > 0) {
		(void)frexp(big, &ex);
		dx = ldexp(dx, -ex);
		dy = ldexp(dy, -ex);
	}
	for (i = 0; i < 4; i++) {
		side[i] = qrt_orient2d(a, b, corner[i]);
		dist[i] = dx * (corner[i][1] - a[1]) - dy * (corner[i][0] - a[0]);
	}
	for (i = 0; i < 4; i++) {
		int j = (i + 1) & 3;
		if (side[i] >= 0) {
			poly[m][0] = corner[i][0];
			poly[m][1] = corner[i][1];
			m++;
		}
		if ((side[i] > 0 && side[j] < 0) || (side[i] < 0 && side[j] > 0)) {
			double t = dist[i] / (dist[i] - dist[j]);
			if (!(t >= 0))
				t = 0;
			if (t > 1)
				t = 1;
			poly[m][0] = corner[i][0] + t * (corner[j][0] - corner[i][0]);
			poly[m][1] = corner[i][1] + t * (corner[j][1] - corner[i][1]);
			m++;
		}
	}
	for (i = 0; i < m; i++) {
		int j = (i + 1) % m;
		area += poly[i][0] * poly[j][1] - poly[j][0] * poly[i][1];
	}
	area *= 0.5;
	if (area < 0)
		area = 0;
	if (area > 1)
		area = 1;
	return area;
}

double qrti_edge_value(double area, size_t left, size_t on, size_t n)
{
	/* Translating the line a little puts all of its points on either
	 * side; the right side's terms are these two with signs swapped. */
	double dn = (double)n;
	double v1 = area - (double)left / dn;
	double v2 = (double)(left + on) / dn - area;
	return v1 > v2 ? v1 : v2;
}

double qrti_edge_line(const double *pts, size_t n, const double *a, const double *b)
{
	size_t i, left = 0, on = 0;
	for (i = 0; i < n; i++) {
		int s = qrt_orient2d(a, b, pts + 2 * i);
		left += (size_t)(s > 0);
		on += (size_t)(s == 0);
	}
	return qrti_edge_value(qrti_left_area(a, b), left, on, n);
}

/* Rotating a line about a point p changes the area on one side at the rate
 * (r1^2 - r2^2)/2, r1 and r2 the distances from p to the square's boundary
 * along the line; so the only interior extremum of the rotation is the line
 * that p bisects. For a chord cutting corner c that line runs from
 * (c.x + 2(p.x - c.x), c.y) to (c.x, c.y + 2(p.y - c.y)): both ends are
 * exact doubles (Sterbenz) and p is their exact midpoint. (A chord between
 * opposite sides is bisected only when p is on the midline, where the area
 * is constant under rotation and the extremes are at pair lines.) */
double qrti_edge_bisectors(const double *pts, size_t n)
{
	double best = 0;
	size_t i;
	int c;
	for (i = 0; i < n; i++) {
		const double *p = pts + 2 * i;
		for (c = 0; c < 4; c++) {
			double ux = p[0] - corner[c][0], uy = p[1] - corner[c][1];
			double a[2], b[2], v;
			if (!(fabs(ux) <= 0.5 && fabs(uy) <= 0.5) || ux == 0 || uy == 0)
				continue;
			a[0] = corner[c][0] + 2 * ux;
			a[1] = corner[c][1];
			b[0] = corner[c][0];
			b[1] = corner[c][1] + 2 * uy;
			v = qrti_edge_line(pts, n, a, b);
			if (v > best)
				best = v;
		}
	}
	return best;
}

static int check_edge(const double *pts, size_t n, double *out)
{
	if (!pts || !out || n == 0)
		return QRT_EINVAL;
	if (n > QRT_DISCREPANCY_MAX_N)
		return QRT_ERANGE;
	return qrti_check(pts, n, 2, NULL);
}

/* Site k < n is point k, site n + c is corner c. */
static const double *site(const double *pts, size_t n, uint32_t k)
{
	return k < n ? pts + 2 * (size_t)k : corner[k - n];
}

int qrt_discrepancy_edge_brute(const double *pts, size_t n, double *out)
{
	size_t i, j, ns = n + 4;
	double best;
	int rc = check_edge(pts, n, out);
	if (rc)
		return rc;
	best = qrti_edge_bisectors(pts, n);
	for (i = 0; i < ns; i++) {
		const double *a = site(pts, n, (uint32_t)i);
		for (j = i + 1; j < ns; j++) {
			const double *b = site(pts, n, (uint32_t)j);
			double v;
			if (a[0] == b[0] && a[1] == b[1])
				continue;
			v = qrti_edge_line(pts, n, a, b);
			if (v > best)
				best = v;
		}
	}
	*out = best;
	return 0;
}

/* ---- angular sweep ----------------------------------------------------------
 *
 * Around pivot p every other site q has the direction q - p; folding the
 * lower half-plane onto the upper one (q - p -> p - q) maps each line through
 * p to one folded direction in [0, pi). A site q is strictly left of the
 * line with folded direction theta iff it is "upper" and beyond theta, or
 * "lower" and before theta; so sorting the folded directions (exact
 * orientation tests) and sweeping gives every line's count in O(1). */

struct sweep_ctx {
	const double *pts;
	size_t n;
	const double *p;
	const unsigned char *lower;
};

static int cmp_angle(uint32_t a, uint32_t b, const void *vctx)
{
	const struct sweep_ctx *c = vctx;
	int s = qrt_orient2d(c->p, site(c->pts, c->n, a), site(c->pts, c->n, b));
	if (c->lower[a] != c->lower[b])
		s = -s;
	return -s; /* b counter-clockwise of a: a first */
}

size_t qrt_discrepancy_edge_scratch_size(size_t n)
{
	if (n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	return qrti_bytes(n + 4, 2 * sizeof(uint32_t) + 1, QRTI_SCRATCH_SLACK);
}

int qrt_discrepancy_edge(const double *pts, size_t n, void *scratch,
			 size_t scratch_size, double *out)
{
	uint32_t *idx, *tmp;
	unsigned char *lower;
	size_t ns = n + 4, piv;
	double best;
	struct sweep_ctx ctx;
	int rc = check_edge(pts, n, out);
	if (rc)
		return rc;
	if (!scratch || scratch_size < qrt_discrepancy_edge_scratch_size(n))
		return QRT_ENOSPC;
	idx = qrti_align16(scratch);
	tmp = idx + ns;
	lower = (unsigned char *)(tmp + ns);
	ctx.pts = pts;
	ctx.n = n;
	ctx.lower = lower;
	best = qrti_edge_bisectors(pts, n);
	for (piv = 0; piv < ns; piv++) {
		const double *p = site(pts, n, (uint32_t)piv);
		size_t m = 0, k, same = 0, up_total = 0;
		size_t up_before = 0, low_before = 0;
		for (k = 0; k < ns; k++) {
			const double *q = site(pts, n, (uint32_t)k);
			size_t w = k < n;
			if (q[0] == p[0] && q[1] == p[1]) {
				same += w; /* on every line through p */
				continue;
			}
			lower[k] = (unsigned char)!(q[1] > p[1] || (q[1] == p[1] && q[0] > p[0]));
			if (!lower[k])
				up_total += w;
			idx[m++] = (uint32_t)k;
		}
		ctx.p = p;
		qrti_sort_cmp(idx, tmp, m, cmp_angle, &ctx);
		k = 0;
		while (k < m) {
			size_t g = k, up_at = 0, low_at = 0, left;
			const double *q = site(pts, n, idx[k]);
			double area, v;
			while (g < m && (g == k ||
					 qrt_orient2d(p, q, site(pts, n, idx[g])) == 0)) {
				size_t w = idx[g] < n;
				if (lower[idx[g]])
					low_at += w;
				else
					up_at += w;
				g++;
			}
			left = (up_total - up_before - up_at) + low_before;
			/* the line directed along the folded direction */
			area = lower[idx[k]] ? qrti_left_area(q, p) : qrti_left_area(p, q);
			v = qrti_edge_value(area, left, up_at + low_at + same, n);
			if (v > best)
				best = v;
			up_before += up_at;
			low_before += low_at;
			k = g;
		}
	}
	*out = best;
	return 0;
}
