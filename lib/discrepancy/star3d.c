/* SPDX-License-Identifier: MIT */
/* Exact star discrepancy in 3-D: see qrt/discrepancy.h (qrt_discrepancy_star3d). */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

/*
 * A sweep in z over the 2-D algorithm. For an open box [0,x) x [0,y) x
 * [0,z) with z fixed, vol - count/n = z x y - #{points with z_i < z in the
 * 2-D box}/n: the 2-D open problem of the points below z with the area
 * scaled by z, whose sup is at x, y from those points' coordinates and 1,
 * which one pass of the kinetic sweep of star.c computes. Likewise the
 * closed boxes [0,x] x [0,y] x [0,z], z < 1, are the 2-D closed problem of
 * the points with z_i <= z. Over z the sup is at a point's z (or 1 for the
 * open boxes), so there are at most n + 1 slabs of each kind, each
 * O(m log^2 m) for its m points: O(n^2 log^2 n) in all.
 *
 * Most slabs need not be swept. Between two slabs z_L < z < z_R of the
 * open kind, the count below z grows with z and the volume term by at most
 * (z - z_L) x y <= z - z_L, so v(z) <= v(z_L) + (z - z_L); and v(z) <=
 * v(z_R) + #{z <= z_i < z_R}/n, since shrinking the box from z_R to z
 * loses at most those points and no volume is gained. For the closed kind
 * v(z) <= v(z_L) + #{z_L < z_i <= z}/n and v(z) <= v(z_R) + (z_R - z). A
 * gap of unswept slabs whose bounds all stay at or below the best value so
 * far is skipped; otherwise its middle slab is swept and both halves are
 * examined again. Every slab that could matter is swept, so the result is
 * exact; how many are swept depends on the points (docs/discrepancy.md).
 */

struct slabs {
	const double *pts;
	size_t n;
	double dn;
	const uint32_t *xo, *yo, *zo; /* all points, sorted by x, y, z */
	uint32_t *sx, *sy;            /* the slab's points, sorted by x, y */
	uint32_t *yrank;
	void *work;
	double *cz;    /* candidate z of each slab, ascending */
	uint32_t *cnt; /* its points: z_i < cz (open) or z_i <= cz (closed) */
	double *val;   /* its value once swept */
	size_t k;      /* slabs */
	int open;
	double best;
	uint64_t swept;
};

static double sweep_slab(struct slabs *s, size_t j)
{
	size_t i, a = 0, b = 0, m = s->cnt[j];
	double z = s->cz[j];
	for (i = 0; i < s->n; i++) {
		double zx = s->pts[3 * (size_t)s->xo[i] + 2], zy = s->pts[3 * (size_t)s->yo[i] + 2];
		if (s->open ? zx < z : zx <= z)
			s->sx[a++] = s->xo[i];
		if (s->open ? zy < z : zy <= z)
			s->sy[b++] = s->yo[i];
	}
	s->swept++;
	/* (an empty open slab still has the box [0,1) x [0,1) x [0,z)) */
	s->val[j] = qrti_star2d_pass(s->pts, 3, s->sx, s->sy, m, z, s->dn, s->open, s->work,
				     s->yrank) / s->dn;
	if (s->val[j] > s->best)
		s->best = s->val[j];
	return s->val[j];
}

/* The largest bound on an unswept slab strictly between swept L and R. */
static double gap_bound(const struct slabs *s, size_t L, size_t R)
{
	double top = -HUGE_VAL;
	size_t j;
	for (j = L + 1; j < R; j++) {
		double from_l, from_r, b;
		if (s->open) {
			from_l = s->val[L] + (s->cz[j] - s->cz[L]);
			from_r = s->val[R] + (double)(s->cnt[R] - s->cnt[j]) / s->dn;
		} else {
			from_l = s->val[L] + (double)(s->cnt[j] - s->cnt[L]) / s->dn;
			from_r = s->val[R] + (s->cz[R] - s->cz[j]);
		}
		b = from_l < from_r ? from_l : from_r;
		if (b > top)
			top = b;
	}
	return top;
}

#define COARSE 16
#define GAP_STACK 128

static void run_slabs(struct slabs *s)
{
	size_t stack[GAP_STACK][2], sp = 0, step, j, prev;
	if (s->k == 0)
		return;
	/* a coarse pass gives a first best value, then the gaps between */
	step = s->k / COARSE > 1 ? s->k / COARSE : 1;
	sweep_slab(s, 0);
	prev = 0;
	for (j = step; prev + 1 < s->k; j += step) {
		size_t at = j < s->k - 1 ? j : s->k - 1;
		sweep_slab(s, at);
		if (at > prev + 1) {
			stack[sp][0] = prev;
			stack[sp][1] = at;
			sp++;
		}
		prev = at;
	}
	while (sp) {
		size_t L = stack[sp - 1][0], R = stack[sp - 1][1], mid;
		sp--;
		if (gap_bound(s, L, R) <= s->best)
			continue;
		mid = L + (R - L) / 2;
		sweep_slab(s, mid);
		/* depth first, so the stack holds one pending gap per level */
		if (R > mid + 1) {
			stack[sp][0] = mid;
			stack[sp][1] = R;
			sp++;
		}
		if (mid > L + 1) {
			stack[sp][0] = L;
			stack[sp][1] = mid;
			sp++;
		}
	}
}

size_t qrt_discrepancy_star3d_scratch_size(size_t n)
{
	size_t w;
	if (n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	/* the 2-D pass's work, then xo, yo, zo, tmp/sx, sy, yrank (u32) and per
	 * slab cz, val (double) and cnt (u32) */
	w = qrti_star2d_work_size(n);
	if (w == SIZE_MAX || n + 1 > (SIZE_MAX - w - 2 * QRTI_SCRATCH_SLACK) / 44)
		return SIZE_MAX;
	return w + 24 * n + 20 * (n + 1) + 2 * QRTI_SCRATCH_SLACK;
}

int qrti_star3d(const double *pts, size_t n, void *scratch, double *out, uint64_t *swept)
{
	struct slabs s;
	unsigned char *p = scratch;
	uint32_t *xo, *yo, *zo, *tmp;
	double *cz, *val, best;
	size_t i, k;
	s.work = p;
	p += qrti_star2d_work_size(n);
	cz = qrti_align16(p);
	val = cz + (n + 1);
	xo = (uint32_t *)(val + (n + 1));
	yo = xo + n;
	zo = yo + n;
	tmp = zo + n;
	s.sy = tmp + n;
	s.yrank = s.sy + n;
	s.cnt = s.yrank + n;
	for (i = 0; i < n; i++)
		xo[i] = yo[i] = zo[i] = (uint32_t)i;
	qrti_sort_by_key(xo, tmp, n, pts, 3);
	qrti_sort_by_key(yo, tmp, n, pts + 1, 3);
	qrti_sort_by_key(zo, tmp, n, pts + 2, 3);
	s.pts = pts;
	s.n = n;
	s.dn = (double)n;
	s.xo = xo;
	s.yo = yo;
	s.zo = zo;
	s.sx = tmp; /* free after the sorts */
	s.cz = cz;
	s.val = val;
	s.best = 0;
	s.swept = 0;

	/* open slabs: each distinct z > 0, and 1; points strictly below */
	k = 0;
	for (i = 0; i < n; i++) {
		double z = pts[3 * (size_t)zo[i] + 2];
		if (z > 0 && (i == 0 || z != pts[3 * (size_t)zo[i - 1] + 2])) {
			cz[k] = z;
			s.cnt[k++] = (uint32_t)i;
		}
	}
	if (k == 0 || cz[k - 1] != 1.0) {
		cz[k] = 1.0;
		s.cnt[k++] = (uint32_t)n;
	}
	s.k = k;
	s.open = 1;
	run_slabs(&s);
	/* closed slabs: each distinct z < 1; points at or below */
	k = 0;
	for (i = 0; i < n; i++) {
		double z = pts[3 * (size_t)zo[i] + 2];
		if (z >= 1.0)
			break;
		if (i + 1 == n || z != pts[3 * (size_t)zo[i + 1] + 2]) {
			cz[k] = z;
			s.cnt[k++] = (uint32_t)(i + 1);
		}
	}
	s.k = k;
	s.open = 0;
	run_slabs(&s);
	best = s.best;
	if (swept)
		*swept = s.swept;
	*out = best;
	return 0;
}

int qrt_discrepancy_star3d(const double *pts, size_t n, void *scratch, size_t scratch_size,
			   double *out)
{
	int rc;
	if (!pts || !out || n == 0)
		return QRT_EINVAL;
	if (n > QRT_DISCREPANCY_MAX_N)
		return QRT_ERANGE;
	if ((rc = qrti_check(pts, n, 3, NULL)))
		return rc;
	if (!scratch || scratch_size < qrt_discrepancy_star3d_scratch_size(n))
		return QRT_ENOSPC;
	return qrti_star3d(pts, n, scratch, out, NULL);
}
