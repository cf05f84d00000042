/* SPDX-License-Identifier: MIT */
/* Edge discrepancy by a topological sweep of the dual arrangement: see
 * qrt/discrepancy.h (qrt_discrepancy_edge_topo) and docs/discrepancy.md. */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

/*
 * Sites are the distinct point locations and the four corners, sorted by
 * (x, y); site s has weight w[s] (how many points sit there, 0 for a bare
 * corner). Site s is dual to the line Y = x_s X - y_s. For a primal line of
 * slope X the dual lines above the point (X, Y) on s's dual line are the
 * sites strictly below the primal line through s with that slope, so a
 * sweep of the dual arrangement from X = -inf to +inf, keeping the lines in
 * the order they cross a "cut" (top to bottom), knows at every vertex how
 * many points lie below, on and above the primal line through the two
 * sites of the vertex: a prefix sum of weights over the cut.
 *
 * The sweep is Edelsbrunner and Guibas's topological sweep (1989): the cut
 * moves past one vertex at a time in an order consistent with every line's
 * own left-to-right order (not sorted by X), found with the upper and lower
 * horizon trees of the cut in O(1) amortized per vertex, O(n) memory.
 *
 * Degeneracies. Sites with equal x have parallel dual lines (primal lines
 * through them are vertical); they never meet, and vertical lines are
 * evaluated apart, from the sort. Three or more collinear sites give a
 * vertex of three or more dual lines; instead of handling it the sweep runs
 * on an infinitesimally perturbed arrangement, y_s -> y_s + eps_s with
 * eps_0 >> eps_1 >> ... (simulation of simplicity in y only, which keeps
 * x and thus the slopes and parallels). That arrangement is simple, and its
 * vertex (a, b) sees as "below" the sites strictly below the real line ab
 * plus some of the sites on it. Every value computed there is at most the
 * real line's value (area - below / n and (below + on) / n - area both
 * only shrink), and each real line's two values are both attained: at the
 * perturbed vertex on the upper envelope of its cluster nothing of the
 * cluster counts as below, at the one on the lower envelope all of it
 * does. So the maximum over perturbed vertices is the exact maximum over
 * the lines through two sites; areas are always those of the real lines.
 *
 * The corner-bisecting lines (see qrti_edge_bisectors) pass through one
 * site p; their counts are read off p's dual edge that contains their
 * slope while the sweep passes along p's dual line. A bisector through a
 * second site is the pair line of the two and is skipped.
 */

#define NONE UINT32_MAX

/* What the walks read about a line, in one 24-byte record (the working
 * set of the sweep decides its speed once it leaves the L2 cache). */
struct site {
	double xy[2];
	uint32_t ub; /* upper horizon tree: the line that ends this one's segment */
	uint32_t lb; /* lower horizon tree */
};

struct topo {
	struct site *s;
	uint32_t *w;     /* points at each site */
	uint8_t *bis;    /* pending corner bisectors of each site, see below */
	uint32_t *E;     /* the cut, top to bottom: site at each position */
	uint32_t *P;     /* P[i]: weight of positions < i */
	uint32_t *stack; /* positions i whose lines E[i], E[i+1] meet next */
	uint32_t *rep;   /* an input index of each site (n + c for corner c) */
	size_t m;        /* sites */
	double dn;
	double best;     /* times n */
	double sink_lo;  /* see sink_prefilter */
	uint64_t vertices;
	struct qrti_edge_sink *sink;
};

static const double corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };

/* ---- predicates ------------------------------------------------------------ */

static int sgn_diff(double a, double b)
{
	return (a > b) - (a < b);
}

/* The orientation of sites p, q, r with y perturbed as above: the exact
 * sign, or on a tie the sign of the first nonzero coefficient of
 * eps_p (x_r - x_q) + eps_q (x_p - x_r) + eps_r (x_q - x_p) by site index.
 * The floating filter runs inline; this is the rest. */
static int orient_sos_exact(const struct site *s, uint32_t p, uint32_t q, uint32_t r)
{
	const double *a = s[p].xy, *b = s[q].xy, *c = s[r].xy;
	int o = qrt_orient2d(a, b, c), cp, cq, cr;
	if (o)
		return o;
	cp = sgn_diff(c[0], b[0]);
	cq = sgn_diff(a[0], c[0]);
	cr = sgn_diff(b[0], a[0]);
	/* visit p, q, r by increasing index */
	if (p < q && p < r)
		return cp ? cp : (q < r ? (cq ? cq : cr) : (cr ? cr : cq));
	if (q < p && q < r)
		return cq ? cq : (p < r ? (cp ? cp : cr) : (cr ? cr : cp));
	return cr ? cr : (p < q ? (cp ? cp : cq) : (cq ? cq : cp));
}

static inline int orient_sos(const struct site *s, uint32_t p, uint32_t q, uint32_t r)
{
	int o = qrti_orient_filter(s[p].xy, s[q].xy, s[r].xy);
	return o ? o : orient_sos_exact(s, p, q, r);
}

/* Area of the unit square below the line through a and b, a[0] < b[0].
 * Integrates clamp(line, 0, 1) over the shallower coordinate, so the slope
 * used is at most 1 in size and nothing overflows or cancels. */
static inline double clamp_int(double u0, double u1)
{
	/* integral over t in [0,1] of clamp(u0 + (u1 - u0) t, 0, 1) */
	double lo = u0 < u1 ? u0 : u1, hi = u0 < u1 ? u1 : u0;
	if (hi <= 0)
		return 0;
	if (lo >= 1)
		return 1;
	if (lo >= 0)
		return hi <= 1 ? 0.5 * (lo + hi) : 1 - 0.5 * (1 - lo) * (1 - lo) / (hi - lo);
	return hi <= 1 ? 0.5 * hi * hi / (hi - lo) : (hi - 0.5) / (hi - lo);
}

static inline double area_below(const double *a, const double *b)
{
	double dx = b[0] - a[0], dy = b[1] - a[1], k, v;
	if (fabs(dy) <= dx) {
		k = dy / dx;
		return clamp_int(a[1] - k * a[0], a[1] + k * (1 - a[0]));
	}
	k = dx / dy;
	v = clamp_int(a[0] - k * a[1], a[0] + k * (1 - a[1])); /* left of the line */
	return dy > 0 ? 1 - v : v;
}

double qrti_area_below(const double *a, const double *b)
{
	return area_below(a, b);
}

/* The sink's threshold times n, rounded down (a prefilter; the sink
 * compares the value itself). */
static void sink_prefilter(struct topo *t)
{
	t->sink_lo = t->sink ? t->sink->threshold * t->dn * (1 - 0x1p-50) : HUGE_VAL;
}

static void report(struct topo *t, double area, uint32_t below, uint32_t on,
		   uint32_t a, uint32_t b, int corner_id, double v)
{
	v /= t->dn;
	if (v >= t->sink->threshold) {
		t->sink->line(t->sink, t->rep[a], b == NONE ? NONE : t->rep[b], corner_id, area,
			      below, on, v);
		sink_prefilter(t);
	}
}

/* qrti_edge_value, inline and times n: the worst of the line's two sides. */
static inline void consider(struct topo *t, double area, uint32_t below, uint32_t on,
			    uint32_t a, uint32_t b, int corner_id)
{
	double an = area * t->dn, v1 = an - (double)below, v2 = (double)(below + on) - an;
	double v = v1 > v2 ? v1 : v2;
	if (v > t->best)
		t->best = v;
	if (v >= t->sink_lo)
		report(t, area, below, on, a, b, corner_id, v);
}

/* ---- corner bisectors -------------------------------------------------------
 *
 * bis[s]: bits 0-1 and 2-3 the corners of up to two pending bisectors of
 * site s, bits 4-5 how many are pending. A point within 1/2 of a corner c
 * in both coordinates (and on neither of its axes) has the bisector
 * through (c.x + 2u.x, c.y) and (c.x, c.y + 2u.y), u = p - c, of slope
 * -u.y/u.x: negative for corners 0 and 2, positive for 1 and 3. Only the
 * centre (1/2, 1/2) is near two corners of one sign, and there both give
 * the same line, so one per sign is enough: the negative one first. */

static void bisector_ends(const double *p, int c, double *lo, double *hi)
{
	double ux = p[0] - corner[c][0], uy = p[1] - corner[c][1];
	double a[2], b[2];
	a[0] = corner[c][0] + 2 * ux;
	a[1] = corner[c][1];
	b[0] = corner[c][0];
	b[1] = corner[c][1] + 2 * uy;
	if (a[0] < b[0]) {
		memcpy(lo, a, sizeof a);
		memcpy(hi, b, sizeof b);
	} else {
		memcpy(lo, b, sizeof b);
		memcpy(hi, a, sizeof a);
	}
}

static uint8_t bisectors_of(const double *p)
{
	int c, neg = -1, pos = -1;
	for (c = 0; c < 4; c++) {
		double ux = p[0] - corner[c][0], uy = p[1] - corner[c][1];
		if (!(fabs(ux) <= 0.5 && fabs(uy) <= 0.5) || ux == 0 || uy == 0)
			continue;
		if ((c & 1) == 0) {
			if (neg < 0)
				neg = c;
		} else if (pos < 0) {
			pos = c;
		}
	}
	if (neg >= 0 && pos >= 0)
		return (uint8_t)(neg | pos << 2 | 2 << 4);
	if (neg >= 0)
		return (uint8_t)(neg | 1 << 4);
	if (pos >= 0)
		return (uint8_t)(pos | 1 << 4);
	return 0;
}

static void bisector_eval(struct topo *t, uint32_t s, int c, uint32_t below)
{
	double lo[2], hi[2];
	bisector_ends(t->s[s].xy, c, lo, hi);
	consider(t, area_below(lo, hi), below, t->w[s], s, NONE, c);
}

static void bisector_pop(uint8_t *b)
{
	*b = (uint8_t)((((*b >> 4) - 1) << 4) | ((*b >> 2) & 3));
}

/* Site s is at cut position `at` and the sweep reaches its vertex with the
 * other site, where the line has direction (dx, dy), dx > 0: evaluate the
 * pending bisectors of s with a smaller slope than that line (they lie on
 * the dual edge ending here), drop one with the same slope (it is that
 * line). The slope's sign often decides; else sign(dy/dx + uy/ux) =
 * sign(num) sign(ux), num = ux dy + uy dx, certain when the filter passes
 * (dx and dy err by half an ulp, ux and uy are exact); else exactly. */
static void bisectors_before(struct topo *t, uint32_t s, uint32_t q, size_t at, double dx,
			     double dy)
{
	const double *p = t->s[s].xy;
	uint8_t *bs = t->bis + s;
	while (*bs >> 4) {
		int c = *bs & 3, cmp;
		if ((c & 1) == 0 && dy >= 0) {
			cmp = 1; /* bisector slope negative */
		} else if ((c & 1) && dy <= 0) {
			cmp = -1; /* positive */
		} else {
			double ux = p[0] - corner[c][0], uy = p[1] - corner[c][1];
			double t1 = ux * dy, t2 = uy * dx, num = t1 + t2;
			double sum = fabs(t1) + fabs(t2);
			if (sum >= 0x1p-900 && fabs(num) > 0x1p-50 * sum) {
				cmp = (num > 0) == (ux > 0) ? 1 : -1;
			} else {
				const double *o = t->s[q].xy;
				double lo[2], hi[2];
				bisector_ends(p, c, lo, hi);
				cmp = qrt_orient2d(lo, hi, o) * sgn_diff(o[0], p[0]);
			}
		}
		if (cmp < 0)
			return;
		if (cmp > 0)
			bisector_eval(t, s, c, t->P[at]);
		bisector_pop(bs);
	}
}

/* ---- horizon trees ------------------------------------------------------------
 *
 * ub[l]: the line whose segment in the upper horizon tree the segment of l
 * runs into (from below, to the right of the cut), NONE if it runs to
 * infinity; lb[l] likewise from above in the lower horizon tree. A line l
 * meets a line k above it in the cut to the right iff x_l > x_k. */

/* Upper horizon tree: the segment of l, starting at the cut below the line
 * k, follows the bay above it until it hits a segment. The point where l
 * meets k lies before the end of k's segment (where k meets r = ub[k])
 * iff orient(l, k, r) > 0 (slopes x_l > x_k > x_r). */
static uint32_t uht_find(const struct site *s, uint32_t l, uint32_t k)
{
	double xl = s[l].xy[0];
	while (k != NONE) {
		uint32_t r = s[k].ub;
		if (xl > s[k].xy[0] && (r == NONE || orient_sos(s, l, k, r) > 0))
			return k;
		k = r;
	}
	return NONE;
}

/* The mirror image: k below l, they meet ahead iff x_l < x_k, and before
 * the end of k's segment (at k's meeting with r = lb[k]) iff
 * orient(l, k, r) > 0 (x_l < x_k < x_r). */
static uint32_t lht_find(const struct site *s, uint32_t l, uint32_t k)
{
	double xl = s[l].xy[0];
	while (k != NONE) {
		uint32_t r = s[k].lb;
		if (xl < s[k].xy[0] && (r == NONE || orient_sos(s, l, k, r) > 0))
			return k;
		k = r;
	}
	return NONE;
}

static int ready(const struct topo *t, size_t i)
{
	return t->s[t->E[i + 1]].ub == t->E[i] && t->s[t->E[i]].lb == t->E[i + 1];
}

static void sweep(struct topo *t)
{
	size_t m = t->m, i, sp = 0;
	uint32_t *E = t->E;
	struct site *s = t->s;
	const uint32_t *w = t->w;
	uint8_t *bis = t->bis;
	for (i = 0; i < m; i++)
		E[i] = (uint32_t)i; /* (x, y) order is the top-to-bottom order at -inf */
	t->P[0] = 0;
	for (i = 0; i < m; i++)
		t->P[i + 1] = t->P[i] + w[i];
	s[E[0]].ub = NONE;
	for (i = 1; i < m; i++)
		s[E[i]].ub = uht_find(s, E[i], E[i - 1]);
	s[E[m - 1]].lb = NONE;
	for (i = m - 1; i-- > 0;)
		s[E[i]].lb = lht_find(s, E[i], E[i + 1]);
	for (i = 0; i + 1 < m; i++)
		if (ready(t, i))
			t->stack[sp++] = (uint32_t)i;
	while (sp) {
		uint32_t a, b;
		i = t->stack[--sp];
		a = E[i];
		b = E[i + 1]; /* a above b, x_a < x_b: they meet here */
		t->vertices++;
		if ((bis[a] | bis[b]) >> 4) {
			double dx = s[b].xy[0] - s[a].xy[0], dy = s[b].xy[1] - s[a].xy[1];
			if (bis[a] >> 4)
				bisectors_before(t, a, b, i, dx, dy);
			if (bis[b] >> 4)
				bisectors_before(t, b, a, i + 1, dx, dy);
		}
		consider(t, area_below(s[a].xy, s[b].xy), t->P[i], w[a] + w[b], a, b, -1);
		E[i] = b;
		E[i + 1] = a;
		t->P[i + 1] = t->P[i] + w[b];
		/* a keeps its upper segment and b its lower one; b's new upper
		 * segment and a's new lower one start here */
		s[b].ub = i > 0 ? uht_find(s, b, E[i - 1]) : NONE;
		s[a].lb = i + 2 < m ? lht_find(s, a, E[i + 2]) : NONE;
		if (i > 0 && ready(t, i - 1))
			t->stack[sp++] = (uint32_t)(i - 1);
		if (i + 2 < m && ready(t, i + 1))
			t->stack[sp++] = (uint32_t)(i + 1);
	}
	/* bisectors with a slope above every vertex of their site */
	for (i = 0; i < m; i++) {
		uint8_t *bs = bis + E[i];
		while (*bs >> 4) {
			bisector_eval(t, E[i], *bs & 3, t->P[i]);
			bisector_pop(bs);
		}
	}
}

/* ---- set-up --------------------------------------------------------------------- */

struct xy_ctx {
	const double *pts;
	size_t n;
};

static const double *site_of(const struct xy_ctx *c, uint32_t k)
{
	return k < c->n ? c->pts + 2 * (size_t)k : corner[k - c->n];
}

static int cmp_xy(uint32_t a, uint32_t b, const void *vctx)
{
	const double *p = site_of(vctx, a), *q = site_of(vctx, b);
	if (p[0] != q[0])
		return p[0] < q[0] ? -1 : 1;
	return (p[1] > q[1]) - (p[1] < q[1]);
}

size_t qrt_discrepancy_edge_topo_scratch_size(size_t n)
{
	/* per site: a struct site, w, E, P, stack, rep (u32), bis (u8), plus
	 * one P entry; the sort borrows E and stack */
	if (n > QRT_DISCREPANCY_MAX_N)
		return SIZE_MAX;
	return qrti_bytes(n + 5, sizeof(struct site) + 5 * sizeof(uint32_t) + 1,
			  QRTI_SCRATCH_SLACK);
}

int qrti_edge_topo(const double *pts, size_t n, void *scratch, size_t scratch_size,
		   struct qrti_edge_sink *sink, double *out, uint64_t *vertices)
{
	struct topo t;
	struct xy_ctx xc;
	struct site *s;
	uint32_t *idx, *tmp;
	size_t ns = n + 4, i, m, left;
	if (!scratch || scratch_size < qrt_discrepancy_edge_topo_scratch_size(n))
		return QRT_ENOSPC;
	s = qrti_align16(scratch);
	t.E = (uint32_t *)(s + ns);
	t.stack = t.E + ns;
	t.rep = t.stack + ns;
	t.P = t.rep + ns;
	t.w = t.P + ns + 1;
	t.bis = (uint8_t *)(t.w + ns);
	t.s = s;
	t.dn = (double)n;
	t.best = 0;
	t.vertices = 0;
	t.sink = sink;
	sink_prefilter(&t);

	/* sort points and corners by (x, y), merge equal locations */
	idx = t.E;
	tmp = t.stack;
	for (i = 0; i < ns; i++)
		idx[i] = (uint32_t)i;
	xc.pts = pts;
	xc.n = n;
	qrti_sort_cmp(idx, tmp, ns, cmp_xy, &xc);
	m = 0;
	for (i = 0; i < ns; i++) {
		const double *q = site_of(&xc, idx[i]);
		if (m == 0 || q[0] != s[m - 1].xy[0] || q[1] != s[m - 1].xy[1]) {
			s[m].xy[0] = q[0];
			s[m].xy[1] = q[1];
			t.w[m] = 0;
			t.rep[m] = idx[i];
			m++;
		}
		t.w[m - 1] += idx[i] < n;
	}
	t.m = m;
	for (i = 0; i < m; i++)
		t.bis[i] = t.w[i] ? bisectors_of(s[i].xy) : 0;

	/* vertical lines x = c through two or more sites, from the sort */
	left = 0;
	for (i = 0; i < m;) {
		size_t j = i, on = 0;
		double x = s[i].xy[0];
		for (; j < m && s[j].xy[0] == x; j++)
			on += t.w[j];
		if (j - i >= 2)
			consider(&t, x, (uint32_t)left, (uint32_t)on, (uint32_t)i,
				 (uint32_t)(i + 1), -2);
		left += on;
		i = j;
	}
	sweep(&t);
	if (vertices)
		*vertices = t.vertices;
	*out = t.best / t.dn;
	return 0;
}

int qrt_discrepancy_edge_topo(const double *pts, size_t n, void *scratch,
			      size_t scratch_size, double *out)
{
	int rc;
	if (!pts || !out || n == 0)
		return QRT_EINVAL;
	if (n > QRT_DISCREPANCY_MAX_N)
		return QRT_ERANGE;
	if ((rc = qrti_check(pts, n, 2, NULL)))
		return rc;
	return qrti_edge_topo(pts, n, scratch, scratch_size, NULL, out, NULL);
}
