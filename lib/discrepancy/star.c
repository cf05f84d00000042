/* SPDX-License-Identifier: MIT */
/* Star discrepancy in 1, 2 and d dimensions: see qrt/discrepancy.h. */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

static int check_n(const double *p, size_t n, double *out)
{
	if (!p || !out || n == 0)
		return QRT_EINVAL;
	if (n > QRT_DISCREPANCY_MAX_N)
		return QRT_ERANGE;
	return 0;
}

/* ---- 1D ------------------------------------------------------------------ */

/* With x sorted: the open term t - #{x < t}/n is largest at the first copy
 * of each value (and at t = 1), the closed term #{x <= t}/n - t at the last
 * copy of each value below 1; visiting every index covers both. */
static double star1d_sorted(const double *x, size_t n, size_t stride,
			    const uint32_t *order)
{
	double best = 0, dn = (double)n;
	size_t i, below1 = 0;
	for (i = 0; i < n; i++) {
		double v = order ? x[(size_t)order[i] * stride] : x[i * stride];
		double open = v - (double)i / dn;
		if (open > best)
			best = open;
		if (v < 1.0) {
			double closed = (double)(i + 1) / dn - v;
			if (closed > best)
				best = closed;
			below1 = i + 1;
		}
	}
	if (1.0 - (double)below1 / dn > best)
		best = 1.0 - (double)below1 / dn;
	return best;
}

size_t qrt_discrepancy_star1d_scratch_size(size_t n)
{
	if (n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	return qrti_bytes(n, 2 * sizeof(uint32_t), QRTI_SCRATCH_SLACK);
}

int qrt_discrepancy_star1d(const double *x, size_t n, void *scratch,
			   size_t scratch_size, double *out)
{
	uint32_t *idx, *tmp;
	size_t i;
	int rc = check_n(x, n, out);
	if (rc)
		return rc;
	if ((rc = qrti_check(x, n, 1, NULL)))
		return rc;
	if (!scratch || scratch_size < qrt_discrepancy_star1d_scratch_size(n))
		return QRT_ENOSPC;
	idx = qrti_align16(scratch);
	tmp = idx + n;
	for (i = 0; i < n; i++)
		idx[i] = (uint32_t)i;
	qrti_sort_by_key(idx, tmp, n, x, 1);
	*out = star1d_sorted(x, n, 1, idx);
	return 0;
}

int qrt_discrepancy_star1d_sorted(const double *x, size_t n, double *out)
{
	size_t i;
	int rc = check_n(x, n, out);
	if (rc)
		return rc;
	if ((rc = qrti_check(x, n, 1, NULL)))
		return rc;
	for (i = 1; i < n; i++)
		if (x[i] < x[i - 1])
			return QRT_EINVAL;
	*out = star1d_sorted(x, n, 1, NULL);
	return 0;
}

/* ---- 2D: sweep over x, kinetic segment tree over y -------------------------
 *
 * Leaf j of the tree holds the line v_j(t) = s_j * t + b_j, with t = n*x the
 * sweep time. For the open boxes s_j = y_j (the distinct y values and 1) and
 * b_j = -#{inserted points with y < y_j}; for the closed boxes s_j = -y_j
 * and b_j = +#{inserted with y <= y_j}. Inserting a point adds -1 or +1 to a
 * suffix of leaves; max_j v_j(t) / n is the worst box at this x.
 *
 * Each internal node keeps the leaf that is largest at the current time and
 * the earliest future time ("melt") at which some leaf below overtakes it.
 * Adding a constant to a whole subtree changes neither, so range adds are
 * lazy; advancing time revisits only nodes whose melt has passed. This is a
 * kinetic segment tree: O(log^2 n) amortized per insertion.
 *
 * Melt times are rounded; a melt computed slightly late leaves a leaf in
 * charge that is behind by a rounding error of n*x*y (about 1e-16 after the
 * division by n), one computed early only costs a revisit.
 *
 * Nodes are laid out in preorder: the left child of node k covering
 * [lo, hi) is k + 1, the right child k + 2*(mid - lo), 2m - 1 nodes in all.
 */

/* 24 bytes: the melt time is a float rounded down (a melt that is early
 * only costs a revisit) and the pending add an integer count. */
struct kst_node {
	double s;     /* slope of the leaf in charge */
	double b;     /* its intercept, this node's lazies applied */
	float melt;   /* earliest time a leaf below may overtake it */
	int32_t lazy; /* pending add for the children */
};

static float melt_down(double x)
{
	float f;
	if (!(x < 3.0e38))
		return HUGE_VALF;
	f = (float)x;
	if ((double)f > x)
		f = nextafterf(f, -HUGE_VALF);
	return f;
}

struct kst {
	struct kst_node *nd;
	const double *slope; /* of each leaf */
	double t;
};

static void kst_pull(struct kst_node *nd, size_t node, size_t l, size_t r, double t)
{
	const struct kst_node *L = nd + l, *R = nd + r, *w, *o;
	double vl = L->s * t + L->b, vr = R->s * t + R->b;
	float m;
	if (vl > vr || (vl == vr && L->s >= R->s)) {
		w = L;
		o = R;
	} else {
		w = R;
		o = L;
	}
	m = L->melt < R->melt ? L->melt : R->melt;
	if (o->s > w->s) {
		double x = (w->b - o->b) / (o->s - w->s);
		if (x < m)
			m = melt_down(x);
	}
	nd[node].s = w->s;
	nd[node].b = w->b;
	nd[node].melt = m;
}

static void kst_push(struct kst_node *nd, size_t node, size_t l, size_t r)
{
	int32_t z = nd[node].lazy;
	if (z != 0) {
		nd[l].b += z;
		nd[l].lazy += z;
		nd[r].b += z;
		nd[r].lazy += z;
		nd[node].lazy = 0;
	}
}

static void kst_build(struct kst *k, size_t node, size_t lo, size_t hi)
{
	size_t mid, l, r;
	k->nd[node].lazy = 0;
	if (hi - lo == 1) {
		k->nd[node].s = k->slope[lo];
		k->nd[node].b = 0;
		k->nd[node].melt = HUGE_VALF;
		return;
	}
	mid = lo + (hi - lo) / 2;
	l = node + 1;
	r = node + 2 * (mid - lo);
	kst_build(k, l, lo, mid);
	kst_build(k, r, mid, hi);
	kst_pull(k->nd, node, l, r, k->t);
}

static void kst_add(struct kst *k, size_t node, size_t lo, size_t hi, size_t from,
		    int32_t z)
{
	size_t mid, l, r;
	if (hi <= from)
		return;
	if (from <= lo) {
		k->nd[node].b += z;
		k->nd[node].lazy += z;
		return;
	}
	mid = lo + (hi - lo) / 2;
	l = node + 1;
	r = node + 2 * (mid - lo);
	kst_push(k->nd, node, l, r);
	kst_add(k, l, lo, mid, from, z);
	kst_add(k, r, mid, hi, from, z);
	kst_pull(k->nd, node, l, r, k->t);
}

static void kst_heaten(struct kst *k, size_t node, size_t lo, size_t hi)
{
	size_t mid, l, r;
	if (k->nd[node].melt > k->t)
		return;
	mid = lo + (hi - lo) / 2;
	l = node + 1;
	r = node + 2 * (mid - lo);
	kst_push(k->nd, node, l, r);
	kst_heaten(k, l, lo, mid);
	kst_heaten(k, r, mid, hi);
	kst_pull(k->nd, node, l, r, k->t);
}

static double kst_max_at(struct kst *k, size_t m, double t)
{
	k->t = t;
	kst_heaten(k, 0, 0, m);
	return k->nd[0].s * t + k->nd[0].b;
}

size_t qrti_star2d_work_size(size_t m)
{
	/* 2(m+1) tree nodes, m+1 leaf slopes */
	return qrti_bytes(m + 1, 2 * sizeof(struct kst_node) + sizeof(double), QRTI_SCRATCH_SLACK);
}

double qrti_star2d_pass(const double *pts, size_t stride, const uint32_t *xo,
			const uint32_t *yo, size_t m, double scale, double dn, int open,
			void *work, uint32_t *yrank)
{
	struct kst k;
	double *slope, best = 0;
	size_t i, nl = 0;
	k.nd = qrti_align16(work);
	slope = (double *)(k.nd + 2 * (m + 1));
	/* leaves: distinct y (open: and 1; closed: only y < 1) */
	for (i = 0; i < m; i++) {
		double y = pts[stride * yo[i] + 1];
		if (!open && y >= 1.0)
			break;
		if (nl == 0 || y != pts[stride * yo[i - 1] + 1])
			slope[nl++] = open ? scale * y : -(scale * y);
		yrank[yo[i]] = (uint32_t)(nl - 1);
	}
	if (open && (nl == 0 || pts[stride * yo[m - 1] + 1] != 1.0))
		slope[nl++] = scale;
	if (nl == 0)
		return 0; /* closed: every y is 1, no closed box holds a point */
	k.slope = slope;
	k.t = 0;
	kst_build(&k, 0, 0, nl);
	i = 0;
	while (i < m) {
		double x = pts[stride * xo[i]];
		size_t j = i;
		if (x >= 1.0)
			break;
		if (open) {
			double v = kst_max_at(&k, nl, dn * x);
			if (v > best)
				best = v;
		}
		for (; j < m && pts[stride * xo[j]] == x; j++) {
			size_t q = xo[j];
			if (open)
				kst_add(&k, 0, 0, nl, yrank[q] + 1, -1);
			else if (pts[stride * q + 1] < 1.0)
				kst_add(&k, 0, 0, nl, yrank[q], 1);
		}
		if (!open) {
			double v = kst_max_at(&k, nl, dn * x);
			if (v > best)
				best = v;
		}
		i = j;
	}
	if (open) {
		double v = kst_max_at(&k, nl, dn);
		if (v > best)
			best = v;
	}
	return best;
}

size_t qrt_discrepancy_star2d_scratch_size(size_t n)
{
	size_t w;
	if (n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	/* the pass's work area, then xorder, yorder, tmp, yrank (u32) */
	w = qrti_star2d_work_size(n);
	if (w == SIZE_MAX || n > (SIZE_MAX - w - QRTI_SCRATCH_SLACK) / (4 * sizeof(uint32_t)))
		return SIZE_MAX;
	return w + 4 * sizeof(uint32_t) * n + QRTI_SCRATCH_SLACK;
}

int qrt_discrepancy_star2d(const double *pts, size_t n, void *scratch,
			   size_t scratch_size, double *out)
{
	uint32_t *xo, *yo, *tmp, *yrank;
	double dn = (double)n, open, closed;
	size_t i, w;
	unsigned char *p;
	int rc = check_n(pts, n, out);
	if (rc)
		return rc;
	if ((rc = qrti_check(pts, n, 2, NULL)))
		return rc;
	if (!scratch || scratch_size < qrt_discrepancy_star2d_scratch_size(n))
		return QRT_ENOSPC;
	w = qrti_star2d_work_size(n);
	p = scratch;
	xo = (uint32_t *)qrti_align16(p + w);
	yo = xo + n;
	tmp = yo + n;
	yrank = tmp + n;
	for (i = 0; i < n; i++)
		xo[i] = yo[i] = (uint32_t)i;
	qrti_sort_by_key(xo, tmp, n, pts, 2);
	qrti_sort_by_key(yo, tmp, n, pts + 1, 2);
	open = qrti_star2d_pass(pts, 2, xo, yo, n, 1.0, dn, 1, p, yrank);
	closed = qrti_star2d_pass(pts, 2, xo, yo, n, 1.0, dn, 0, p, yrank);
	*out = (open > closed ? open : closed) / dn;
	return 0;
}

/* ---- any d, brute force ------------------------------------------------------ */

int qrt_discrepancy_star_brute(const double *pts, size_t n, unsigned d, double *out)
{
	size_t idx[QRT_DISCREPANCY_BRUTE_MAX_DIM];
	double c[QRT_DISCREPANCY_BRUTE_MAX_DIM];
	double best = 0, dn = (double)n;
	unsigned k;
	int rc = check_n(pts, n, out);
	if (rc)
		return rc;
	if (d == 0)
		return QRT_EINVAL;
	if (d > QRT_DISCREPANCY_BRUTE_MAX_DIM || n > SIZE_MAX / d)
		return QRT_ERANGE;
	if ((rc = qrti_check(pts, n, d, NULL)))
		return rc;
	/* Corner coordinate k is pts[idx[k]*d + k] for idx[k] < n, else 1. */
	for (k = 0; k < d; k++)
		idx[k] = 0;
	for (;;) {
		double vol = 1;
		size_t i, open = 0, closed = 0;
		int all_inner = 1;
		for (k = 0; k < d; k++) {
			c[k] = idx[k] < n ? pts[idx[k] * d + k] : 1.0;
			vol *= c[k];
			if (idx[k] == n || c[k] >= 1.0)
				all_inner = 0;
		}
		for (i = 0; i < n; i++) {
			const double *q = pts + i * d;
			int in_open = 1, in_closed = 1;
			for (k = 0; k < d; k++) {
				if (!(q[k] < c[k]))
					in_open = 0;
				if (!(q[k] <= c[k])) {
					in_closed = 0;
					break;
				}
			}
			open += (size_t)in_open;
			closed += (size_t)in_closed;
		}
		if (vol - (double)open / dn > best)
			best = vol - (double)open / dn;
		if (all_inner && (double)closed / dn - vol > best)
			best = (double)closed / dn - vol;
		for (k = 0; k < d; k++) {
			if (++idx[k] <= n)
				break;
			idx[k] = 0;
		}
		if (k == d)
			break;
	}
	*out = best;
	return 0;
}
