/* SPDX-License-Identifier: MIT */
/* Threshold-accepting lower bound on the star discrepancy in any dimension:
 * see qrt/discrepancy.h (qrt_discrepancy_star_ta). */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrt/mwc.h"
#include "qrti_discrepancy.h"

/*
 * After Gnewuch, Wahlstrom and Winzen (SIAM J. Numer. Anal. 50, 2012): a
 * random walk on the grid of corners whose coordinates are the points'
 * coordinates (and 1), in two searches, one for vol - open count
 * (delta) and one for closed count - vol (delta-bar). A step changes a few
 * coordinates of the current corner by a few grid places; the move is
 * accepted unless the value drops by more than a threshold that falls
 * linearly to 0 over the run (threshold accepting, Dueck and Scheuer), and
 * the neighbourhood shrinks with it. Each corner is valued at its
 * "snapped" box, the best box with the same points: for delta the open box
 * grows coordinate by coordinate (in a random order) until a point would
 * enter, for delta-bar the closed box shrinks to the largest coordinates
 * of the points it holds. Every value is that of a real box, counted
 * exactly, so the result is a lower bound on D*; docs/discrepancy.md says
 * how often it reaches the exact value.
 */

struct ta {
	const double *pts;
	size_t n;
	unsigned d;
	double dn;
	double *grid;   /* grid[j*(n+1) + i]: distinct coordinates of dim j, then 1 */
	uint32_t *len;  /* grid entries of each dim (1 included) */
	uint32_t *cur;  /* the walk's corner, as grid indices */
	uint32_t *nb;   /* the neighbour tried */
	uint32_t *perm; /* snapping order */
	double *x;      /* a corner's coordinates while it is valued */
	uint8_t *vc;    /* per point: coordinates outside the box */
	uint32_t *vs;   /* per point: sum of those coordinates' dims */
	qrt_mwc g;
	int closed;     /* which search */
	double best;
};

static uint32_t below(qrt_mwc *g, uint32_t n)
{
	uint32_t v = 0;
	(void)qrt_mwc_bounded(g, n, &v);
	return v;
}

/* The value of the open box grown from corner idx until no coordinate can
 * grow without letting a point in. A point is outside [0, x) by the
 * coordinates k with q_k >= x_k (vc of them, with dims summing to vs);
 * one outside by dim j alone bounds how far x_j can grow. */
static double open_value(struct ta *t, const uint32_t *idx)
{
	const double *p = t->pts;
	size_t n = t->n, i, stride = n + 1;
	unsigned d = t->d, j, k, r;
	double vol = 1;
	size_t count = 0;
	for (j = 0; j < d; j++) {
		t->x[j] = t->grid[j * stride + idx[j]];
		t->perm[j] = j;
	}
	for (j = d; j > 1; j--) { /* random order */
		uint32_t s = below(&t->g, j), tmp = t->perm[j - 1];
		t->perm[j - 1] = t->perm[s];
		t->perm[s] = tmp;
	}
	for (i = 0; i < n; i++) {
		const double *q = p + i * d;
		t->vc[i] = 0;
		t->vs[i] = 0;
		for (k = 0; k < d; k++)
			if (q[k] >= t->x[k]) {
				t->vc[i]++;
				t->vs[i] += k;
			}
	}
	for (r = 0; r < d; r++) {
		double c = 1;
		j = t->perm[r];
		for (i = 0; i < n; i++)
			if (t->vc[i] == 1 && t->vs[i] == j && p[i * d + j] < c)
				c = p[i * d + j];
		/* points outside by j (and more) that are now inside in j */
		for (i = 0; i < n; i++) {
			double qj = p[i * d + j];
			if (qj >= t->x[j] && qj < c) {
				t->vc[i]--;
				t->vs[i] -= j;
			}
		}
		t->x[j] = c;
	}
	for (j = 0; j < d; j++)
		vol *= t->x[j];
	for (i = 0; i < n; i++)
		count += t->vc[i] == 0;
	return vol - (double)count / t->dn;
}

/* The value of the closed box at corner idx shrunk to the largest
 * coordinates of the points it holds (the same points, less volume). */
static double closed_value(struct ta *t, const uint32_t *idx)
{
	const double *p = t->pts;
	size_t n = t->n, i, stride = n + 1, count = 0;
	unsigned d = t->d, j;
	double vol = 1;
	for (j = 0; j < d; j++)
		t->x[j] = t->grid[j * stride + idx[j]];
	for (i = 0; i < n; i++) {
		const double *q = p + i * d;
		for (j = 0; j < d && q[j] <= t->x[j]; j++)
			;
		if (j < d)
			continue;
		if (count++ == 0)
			memcpy(t->x + d, q, d * sizeof *q);
		else
			for (j = 0; j < d; j++)
				if (q[j] > t->x[d + j])
					t->x[d + j] = q[j];
	}
	if (count == 0)
		return 0;
	for (j = 0; j < d; j++)
		vol *= t->x[d + j];
	return (double)count / t->dn - vol;
}

static double value(struct ta *t, const uint32_t *idx)
{
	double v = t->closed ? closed_value(t, idx) : open_value(t, idx);
	if (v > t->best)
		t->best = v;
	return v;
}

/* Grid entries a search may use in dim j: closed boxes stay below 1. */
static uint32_t span(const struct ta *t, unsigned j)
{
	return t->closed ? t->len[j] - 1 : t->len[j];
}

/* A neighbour of cur: mc coordinates (1..min(d, 3)) moved by 1..k places. */
static void neighbour(struct ta *t, double frac)
{
	unsigned d = t->d, mc = 1 + below(&t->g, d < 3 ? d : 3), c;
	memcpy(t->nb, t->cur, d * sizeof *t->nb);
	for (c = 0; c < mc; c++) {
		unsigned j = below(&t->g, d);
		uint32_t m = span(t, j);
		uint32_t k = (uint32_t)(frac * (double)m);
		int64_t step, v;
		if (k < 1)
			k = 1;
		step = (int64_t)below(&t->g, k) + 1;
		if (qrt_mwc_u32(&t->g) & 1)
			step = -step;
		v = (int64_t)t->nb[j] + step;
		t->nb[j] = (uint32_t)(v < 0 ? 0 : (v >= (int64_t)m ? m - 1 : v));
	}
}

/* A random start, biased to large boxes: index ~ m u^(1/d). */
static void start(struct ta *t)
{
	unsigned j;
	for (j = 0; j < t->d; j++) {
		uint32_t m = span(t, j);
		double u = pow(qrt_mwc_double(&t->g), 1.0 / (double)t->d);
		uint32_t i = (uint32_t)(u * (double)m);
		t->cur[j] = i < m ? i : m - 1;
	}
}

static void search(struct ta *t, uint64_t iters)
{
	uint64_t it, probes = (uint64_t)sqrt((double)iters) + 8;
	double v, t0 = 0;
	/* the first threshold: the mean change of the value over random
	 * steps of the largest neighbourhood */
	for (it = 0; it < probes; it++) {
		start(t);
		v = value(t, t->cur);
		neighbour(t, 0.125);
		t0 += fabs(value(t, t->nb) - v);
	}
	t0 /= (double)probes;
	start(t);
	v = value(t, t->cur);
	for (it = 0; it < iters; it++) {
		double left = 1 - (double)it / (double)iters, w;
		neighbour(t, 0.125 * left);
		w = value(t, t->nb);
		if (w >= v - t0 * left) {
			uint32_t *sw = t->cur;
			t->cur = t->nb;
			t->nb = sw;
			v = w;
		}
	}
}

size_t qrt_discrepancy_star_ta_scratch_size(size_t n, unsigned d)
{
	size_t per;
	if (n == 0 || d == 0 || d > QRT_DISCREPANCY_TA_MAX_DIM || n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	/* grid d (n+1) doubles; per point vc (u8), vs and two sort arrays
	 * (u32); per dim len, cur, nb, perm (u32) and x (2 doubles) */
	per = (size_t)d * sizeof(double) + 1 + 3 * sizeof(uint32_t);
	if (n + 1 > (SIZE_MAX / 2) / per)
		return SIZE_MAX;
	return (n + 1) * per + (size_t)d * (4 * sizeof(uint32_t) + 2 * sizeof(double)) +
	       QRTI_SCRATCH_SLACK;
}

int qrt_discrepancy_star_ta(const double *pts, size_t n, unsigned d,
			    const struct qrt_star_ta_params *p, void *scratch,
			    size_t scratch_size, double *out)
{
	struct ta t;
	uint32_t *idx, *tmp;
	size_t i;
	unsigned j, trial;
	int rc;
	if (!pts || !out || !p || n == 0 || d == 0)
		return QRT_EINVAL;
	if (d > QRT_DISCREPANCY_TA_MAX_DIM || n > QRT_DISCREPANCY_MAX_N)
		return QRT_ERANGE;
	if (p->iterations == 0 || p->trials == 0)
		return QRT_EINVAL;
	if ((rc = qrti_check(pts, n, d, NULL)))
		return rc;
	if (!scratch || scratch_size < qrt_discrepancy_star_ta_scratch_size(n, d))
		return QRT_ENOSPC;
	t.grid = qrti_align16(scratch);
	t.x = t.grid + (size_t)d * (n + 1);
	t.len = (uint32_t *)(t.x + 2 * (size_t)d);
	t.cur = t.len + d;
	t.nb = t.cur + d;
	t.perm = t.nb + d;
	t.vs = t.perm + d;
	idx = t.vs + (n + 1);
	tmp = idx + (n + 1);
	t.vc = (uint8_t *)(tmp + (n + 1));
	t.pts = pts;
	t.n = n;
	t.d = d;
	t.dn = (double)n;
	t.best = 0;
	/* the grid: each dim's distinct coordinates, ascending, then 1 */
	for (j = 0; j < d; j++) {
		double *row = t.grid + (size_t)j * (n + 1);
		uint32_t m = 0;
		for (i = 0; i < n; i++)
			idx[i] = (uint32_t)i;
		qrti_sort_by_key(idx, tmp, n, pts + j, d);
		for (i = 0; i < n; i++) {
			double v = pts[(size_t)idx[i] * d + j];
			if (m == 0 || v != row[m - 1])
				row[m++] = v;
		}
		if (row[m - 1] != 1.0)
			row[m++] = 1.0;
		t.len[j] = m;
	}
	qrt_mwc_seed64(&t.g, p->seed);
	for (trial = 0; trial < p->trials; trial++) {
		t.closed = 0;
		search(&t, p->iterations);
		t.closed = 1;
		for (j = 0; j < d && t.len[j] > 1; j++)
			;
		if (j == d) /* else some coordinate is 1 everywhere: no closed box */
			search(&t, p->iterations);
	}
	*out = t.best;
	return 0;
}
