/* SPDX-License-Identifier: MIT */
/* Edge-discrepancy optimizer by moves of one point: see qrt/optimize.h
 * (qrt_optimize_local) and docs/discrepancy.md. */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrt/mwc.h"
#include "qrt/optimize.h"
#include "qrti_discrepancy.h"

/*
 * The edge discrepancy is the largest value over O(n^2) candidate lines
 * (qrt/discrepancy.h), of which only those near the top matter. The
 * optimizer tracks a set W of lines with their counts: every line when n
 * is small, else those with a value at least a floor B (every other line
 * is below B), found by the topological sweep. Moving point p to p'
 *  - removes the lines through p (and its corner bisectors),
 *  - changes the count of every other line by at most one: two exact
 *    orientation tests per line of W give its new counts; a line outside
 *    W gains at most 1/n, so B rises by 1/n with each kept move,
 *  - creates the lines through p' and its bisectors, all counted by one
 *    angular sort of the other sites around p' (O(n log n)).
 * A proposal is valued on the "hot" lines only (value within HOT/n of the
 * current maximum D: a line below cannot reach D in one move) by the new
 * maximum D' and a soft maximum F = sum exp(BETA n (v - D)) over them; it
 * is kept when D' <= D and D' < D or F falls. When B comes within HOT/n
 * of D, the topological sweep measures the pattern again and refills W;
 * the best pattern is always one so measured.
 *
 * Values are kept in units of points (n times the discrepancy), so a
 * line's value is max(n A - left, left + on - n A) with no division.
 *
 * Proposals (step h = `step` / sqrt(n)): a point within h of a hot line,
 * on its side with too many points, moved across it (40%); a point that
 * defines a hot line moved by h/4 (30%); any point moved by h (30%); hot
 * lines are picked by their share of F.
 *
 * Exact collinearity breaks the bookkeeping (the sweep reports a line
 * through three sites as several partial lines), so the start is moved by
 * a tiny seeded jitter into general position, and a proposal that puts p'
 * on a line through two other sites, or on the square's boundary, is
 * refused.
 */

#define HOT 1.5     /* lines within HOT points of the maximum: valued per proposal */
#define WARM 12.0   /* lines tracked when not all are: within WARM points, if room */
#define BETA 5.0    /* softness of the soft maximum, per point */
#define MAX_KEPT 64 /* kept moves between two sweeps, at most (when not all tracked) */

/* A tracked line, 24 bytes: through sites a and b (points < n, corner
 * n + c), directed a -> b, or the bisector of point a at corner b - n - 4
 * (directed from its end with the larger x). */
struct wline {
	uint32_t a, b;
	uint32_t left, on; /* points strictly left of it, on it */
	double an;         /* n times the area left of it */
};

struct lopt {
	const struct qrt_opt_local_params *p;
	size_t n;
	double dn;
	double *cur;      /* the pattern */
	double *best;     /* the best exactly measured one */
	void *topo;       /* topological sweep scratch */
	size_t topo_size;
	struct wline *W;  /* tracked lines */
	size_t nw, cap;
	int all;          /* W holds every line */
	struct wline *H;  /* copies of the hot lines (a proposal reads them all) */
	double *hw;       /* running sums of their weights exp(BETA (v - D)) */
	size_t nh;
	struct wline *nl; /* a proposal's lines through p' */
	size_t nnl;
	uint32_t *idx, *tmp; /* angular sort */
	uint8_t *lower;
	double D;         /* the current maximum, in points (exact while B < D) */
	double F;         /* soft maximum of the hot lines, relative to D */
	double B;         /* every line outside W is below this, in points */
	unsigned kept_since;
	qrt_mwc g;
	struct qrt_opt_local_status st;
	double t0;
};

static const double corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };

static double now(const struct lopt *o)
{
	return o->p->clock ? o->p->clock(o->p->clock_ctx) - o->t0 : 0;
}

static inline double value(double an, uint32_t left, uint32_t on)
{
	double v1 = an - (double)left, v2 = (double)(left + on) - an;
	return v1 > v2 ? v1 : v2;
}

static inline double wval(const struct wline *w)
{
	return value(w->an, w->left, w->on);
}

static inline double weight(const struct lopt *o, double v)
{
	return exp(BETA * (v - o->D));
}

/* Area left of the directed line a->b. */
static double left_area(const double *a, const double *b)
{
	if (a[0] < b[0])
		return 1 - qrti_area_below(a, b);
	if (a[0] > b[0])
		return qrti_area_below(b, a);
	return b[1] > a[1] ? a[0] : 1 - a[0]; /* vertical */
}

static inline int orient(const double *a, const double *b, const double *c)
{
	int s = qrti_orient_filter(a, b, c);
	return s ? s : qrt_orient2d(a, b, c);
}

static inline const double *site(const struct lopt *o, uint32_t k)
{
	return k < o->n ? o->cur + 2 * (size_t)k : corner[k - o->n];
}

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

/* The two points that direct line w: pointers into the pattern, or for a
 * bisector its ends computed into ea, eb. */
static inline void ends(const struct lopt *o, const struct wline *w, const double **A,
			const double **B, double *ea, double *eb)
{
	if (w->b >= o->n + 4) {
		bisector_ends(o->cur + 2 * (size_t)w->a, (int)(w->b - o->n - 4), eb, ea);
		*A = ea;
		*B = eb;
	} else {
		*A = site(o, w->a);
		*B = site(o, w->b);
	}
}

/* ---- the tracked set, from an exact sweep ------------------------------------ */

struct collector {
	struct qrti_edge_sink sink;
	struct lopt *o;
	double top;     /* largest value seen, in points */
	double dropped; /* largest value dropped for want of room, in points */
};

static void compact(struct lopt *o, double floor)
{
	size_t i, m = 0;
	for (i = 0; i < o->nw; i++)
		if (wval(o->W + i) >= floor)
			o->W[m++] = o->W[i];
	o->nw = m;
}

static void on_line(struct qrti_edge_sink *s, uint32_t a, uint32_t b, int c, double area,
		    uint32_t below, uint32_t on, double v)
{
	struct collector *col = (struct collector *)s;
	struct lopt *o = col->o;
	struct wline *w;
	v *= o->dn;
	if (v > col->top)
		col->top = v;
	if (o->nw == o->cap) {
		/* full: raise the floor half way to the top, but keep what the
		 * next moves need */
		double floor = 0.5 * (s->threshold * o->dn + col->top);
		if (floor > col->top - (HOT + 2))
			floor = col->top - (HOT + 2);
		if (floor > s->threshold * o->dn) {
			compact(o, floor);
			s->threshold = floor / o->dn;
		}
		if (v < floor || o->nw == o->cap) {
			if (v > col->dropped)
				col->dropped = v;
			return;
		}
	}
	w = o->W + o->nw++;
	w->an = area * o->dn;
	w->left = below;
	w->on = on;
	if (c >= 0) { /* bisector of point a: directed hi -> lo, left is below */
		w->a = a;
		w->b = (uint32_t)(o->n + 4 + (size_t)c);
	} else {
		const double *pa = site(o, a), *pb = site(o, b);
		int swap = c == -2 ? pa[1] > pb[1]  /* vertical, "below" is left: upwards */
				   : pa[0] < pb[0]; /* else larger x first: left is below */
		w->a = swap ? b : a;
		w->b = swap ? a : b;
	}
}

/* The hot lines of W (D known) and their running weight sums. */
static void rebuild_hot(struct lopt *o)
{
	size_t i;
	double floor = o->D - HOT;
	o->nh = 0;
	o->F = 0;
	for (i = 0; i < o->nw; i++) {
		double v = wval(o->W + i);
		if (v >= floor) {
			o->F += weight(o, v);
			o->hw[o->nh] = o->F;
			o->H[o->nh++] = o->W[i];
		}
	}
}

static void find_max(struct lopt *o)
{
	size_t i;
	o->D = 0;
	for (i = 0; i < o->nw; i++) {
		double v = wval(o->W + i);
		if (v > o->D)
			o->D = v;
	}
}

/* The exact sweep: D, and W refilled with as many of the top lines as it
 * holds (all of them when every line fits). */
static void measure(struct lopt *o, int known)
{
	struct collector c;
	double d, floor, start;
	c.o = o;
	c.top = 0;
	c.dropped = -1;
	if (o->all) {
		start = -1; /* every line */
	} else {
		if (!known) {
			qrti_edge_topo(o->cur, o->n, o->topo, o->topo_size, NULL, &d, NULL);
			o->D = d * o->dn;
			o->st.sweeps++;
		}
		start = o->D - (WARM + 1);
	}
	c.sink.threshold = start / o->dn;
	c.sink.line = on_line;
	o->nw = 0;
	qrti_edge_topo(o->cur, o->n, o->topo, o->topo_size, &c.sink, &d, NULL);
	o->st.sweeps++;
	floor = o->all ? -1 : d * o->dn - WARM;
	if (start > floor) {
		/* the tracked maximum was above the truth by over a point: cannot
		 * happen while the bookkeeping is exact; sweep again from it */
		o->D = d * o->dn;
		measure(o, 1);
		return;
	}
	/* the sink may have raised its threshold to stay within room */
	if (c.sink.threshold * o->dn > floor)
		floor = c.sink.threshold * o->dn;
	if (c.dropped > floor)
		floor = c.dropped;
	compact(o, floor);
	o->B = floor;
	o->kept_since = 0;
	find_max(o);
	rebuild_hot(o);
	if (d < o->st.best) {
		o->st.best = d;
		memcpy(o->best, o->cur, 2 * o->n * sizeof *o->cur);
	}
	o->st.current = d;
}

/* ---- a proposal ---------------------------------------------------------------
 *
 * Around q = p' every other site s has a folded direction (s - q, or q - s
 * in the lower half-plane); sorted by it (exact orientation tests), a site
 * is strictly left of the line with folded direction k iff it is "upper"
 * and after k or "lower" and before k, so one pass counts every line. */

struct angctx {
	const struct lopt *o;
	const double *q;
	int degenerate;
};

static int cmp_angle(uint32_t a, uint32_t b, const void *vctx)
{
	struct angctx *c = (struct angctx *)vctx;
	int s = orient(c->q, site(c->o, a), site(c->o, b));
	if (s == 0)
		c->degenerate = 1;
	if (c->o->lower[a] != c->o->lower[b])
		s = -s;
	return -s;
}

static void new_line(struct lopt *o, uint32_t a, uint32_t b, uint32_t left, uint32_t on,
		     double an, double *Dmax, double *F)
{
	double v = value(an, left, on);
	if (v > *Dmax)
		*Dmax = v;
	if (v >= o->D - HOT)
		*F += weight(o, v);
	if (v >= o->B) {
		struct wline *l = o->nl + o->nnl++;
		l->a = a;
		l->b = b;
		l->left = left;
		l->on = on;
		l->an = an;
	}
}

/* Values the move of point p to q on the hot lines and the lines through
 * q: 0 and the new *Dn, *Fn, or -1 when q is degenerate. */
static int propose(struct lopt *o, uint32_t p, const double *q, double *Dn, double *Fn)
{
	const double *po = o->cur + 2 * (size_t)p;
	size_t n = o->n, k, m = 0, up_total = 0, up_before = 0, low_before = 0;
	double Dmax = 0, F = o->F, hot_floor = o->D - HOT;
	struct angctx ac;
	int c;
	/* F: the current soft maximum, less the weights of the hot lines the
	 * move changes, plus their new weights (most lines are not crossed) */
	for (k = 0; k < o->nh; k++) {
		const struct wline *w = o->H + k;
		double v, ea[2], eb[2];
		const double *A, *B;
		int so, sn;
		if (w->a == p || w->b == p) {
			F -= o->hw[k] - (k ? o->hw[k - 1] : 0); /* gone */
			continue;
		}
		ends(o, w, &A, &B, ea, eb);
		so = orient(A, B, po);
		sn = orient(A, B, q);
		if (so == sn) {
			v = wval(w);
		} else {
			v = value(w->an, w->left - (so > 0) + (sn > 0), w->on - (so == 0) + (sn == 0));
			F -= o->hw[k] - (k ? o->hw[k - 1] : 0);
			if (v >= hot_floor)
				F += weight(o, v);
		}
		if (v > Dmax)
			Dmax = v;
	}
	/* the lines through q */
	ac.o = o;
	ac.q = q;
	ac.degenerate = 0;
	for (k = 0; k < n + 4; k++) {
		const double *s;
		if (k == p)
			continue;
		s = site(o, (uint32_t)k);
		if (s[0] == q[0] && s[1] == q[1])
			return -1;
		o->lower[k] = (uint8_t)!(s[1] > q[1] || (s[1] == q[1] && s[0] > q[0]));
		if (!o->lower[k] && k < n)
			up_total++;
		o->idx[m++] = (uint32_t)k;
	}
	qrti_sort_cmp(o->idx, o->tmp, m, cmp_angle, &ac);
	if (ac.degenerate)
		return -1;
	o->nnl = 0;
	for (k = 0; k < m; k++) {
		uint32_t s = o->idx[k], w = s < n, lo = o->lower[s];
		uint32_t left = (uint32_t)((up_total - up_before - (lo ? 0 : w)) + low_before);
		const double *a = lo ? site(o, s) : q, *b = lo ? q : site(o, s);
		new_line(o, lo ? s : p, lo ? p : s, left, 1 + w, left_area(a, b) * o->dn, &Dmax,
			 &F);
		if (lo)
			low_before += w;
		else
			up_before += w;
	}
	/* q's corner bisectors, counted directly */
	for (c = 0; c < 4; c++) {
		double ux = q[0] - corner[c][0], uy = q[1] - corner[c][1], lo[2], hi[2];
		uint32_t left = 0, on = 1;
		size_t i;
		if (!(fabs(ux) <= 0.5 && fabs(uy) <= 0.5) || ux == 0 || uy == 0)
			continue;
		bisector_ends(q, c, lo, hi);
		for (i = 0; i < n; i++) {
			int s;
			if (i == p)
				continue;
			s = orient(hi, lo, o->cur + 2 * i);
			left += s > 0;
			on += s == 0;
		}
		new_line(o, p, (uint32_t)(n + 4 + (size_t)c), left, on, left_area(hi, lo) * o->dn,
			 &Dmax, &F);
	}
	*Dn = Dmax;
	*Fn = F;
	return 0;
}

/* Keeps the move of p to q: all of W recounted, p's lines replaced. */
static void keep(struct lopt *o, uint32_t p, const double *q)
{
	double *po = o->cur + 2 * (size_t)p, D = 0;
	size_t i, m = 0;
	for (i = 0; i < o->nw; i++) {
		struct wline *w = o->W + i, *t = o->W + m;
		const double *A, *B;
		double ea[2], eb[2], v;
		int so, sn;
		if (w->a == p || w->b == p)
			continue;
		ends(o, w, &A, &B, ea, eb);
		so = orient(A, B, po);
		sn = orient(A, B, q);
		*t = *w;
		t->left += (uint32_t)((sn > 0) - (so > 0));
		t->on += (uint32_t)((sn == 0) - (so == 0));
		v = wval(t);
		if (v > D)
			D = v;
		m++;
	}
	o->nw = m;
	po[0] = q[0];
	po[1] = q[1];
	/* lines outside W may each have gained a point */
	if (!o->all)
		o->B += 1;
	for (i = 0; i < o->nnl; i++) {
		double v = wval(o->nl + i);
		if (v >= o->B) {
			if (o->nw == o->cap) {
				o->B = HUGE_VAL; /* no room: measure again below */
				break;
			}
			o->W[o->nw++] = o->nl[i];
			if (v > D)
				D = v;
		}
	}
	o->D = D;
	o->st.accepted++;
	o->kept_since++;
	rebuild_hot(o);
	o->st.current = o->D / o->dn;
	if (o->B >= o->D - HOT || o->kept_since >= (o->all ? 4096u : MAX_KEPT))
		measure(o, 1);
}

static double gauss(qrt_mwc *g)
{
	/* Box-Muller; u1 in (0, 1] */
	double u1 = 1 - qrt_mwc_double(g), u2 = qrt_mwc_double(g);
	return sqrt(-2 * log(u1)) * cos(6.283185307179586 * u2);
}

/* A hot line, with probability by its share of the soft maximum. */
static const struct wline *pick_hot(struct lopt *o)
{
	double r = qrt_mwc_double(&o->g) * o->F;
	size_t lo = 0, hi = o->nh;
	if (o->nh == 0)
		return NULL;
	while (lo + 1 < hi) { /* the first k with hw[k] > r */
		size_t mid = lo + (hi - lo) / 2;
		if (o->hw[mid - 1] > r)
			hi = mid;
		else
			lo = mid;
	}
	return o->H + lo;
}

/* A proposal: which point, and where to. Returns 0 when there is none. */
static int make_move(struct lopt *o, uint32_t *p, double *q)
{
	double h = o->p->step / sqrt(o->dn);
	uint32_t u = qrt_mwc_u32(&o->g) % 10;
	const struct wline *w = u < 7 ? pick_hot(o) : NULL;
	if (w && u < 4) {
		/* a point near the line on its crowded side, moved across */
		const double *A, *B;
		double ea[2], eb[2], dx, dy, len, nx, ny, pd = 0;
		/* the value is the count term: too many points left, take one there */
		int from_left = wval(w) > w->an - (double)w->left;
		uint32_t pick = UINT32_MAX, seen = 0;
		size_t i;
		ends(o, w, &A, &B, ea, eb);
		dx = B[0] - A[0];
		dy = B[1] - A[1];
		len = sqrt(dx * dx + dy * dy);
		nx = -dy / len;
		ny = dx / len;
		for (i = 0; i < o->n; i++) {
			const double *s = o->cur + 2 * i;
			double d = (s[0] - A[0]) * nx + (s[1] - A[1]) * ny; /* > 0: left */
			if ((uint32_t)i == w->a || (uint32_t)i == w->b)
				continue;
			if ((from_left ? d > 0 : d < 0) && fabs(d) < h) {
				seen++;
				if (qrt_mwc_u32(&o->g) % seen == 0) {
					pick = (uint32_t)i;
					pd = d;
				}
			}
		}
		if (pick == UINT32_MAX)
			return 0;
		*p = pick;
		{
			double jump = -(pd + (pd > 0 ? 1 : -1) * h * 0.5 * qrt_mwc_double(&o->g));
			double t = 0.5 * h * gauss(&o->g);
			q[0] = o->cur[2 * pick] + jump * nx + t * ny;
			q[1] = o->cur[2 * pick + 1] + jump * ny - t * nx;
		}
	} else if (w && w->a < o->n) {
		/* a point that defines the line, moved a little */
		*p = (w->b < o->n && (qrt_mwc_u32(&o->g) & 1)) ? w->b : w->a;
		q[0] = o->cur[2 * *p] + 0.25 * h * gauss(&o->g);
		q[1] = o->cur[2 * *p + 1] + 0.25 * h * gauss(&o->g);
	} else {
		*p = (uint32_t)(qrt_mwc_u32(&o->g) % o->n);
		q[0] = o->cur[2 * *p] + h * gauss(&o->g);
		q[1] = o->cur[2 * *p + 1] + h * gauss(&o->g);
	}
	/* inside the open square, off its boundary */
	return q[0] > 0x1p-30 && q[0] < 1 - 0x1p-30 && q[1] > 0x1p-30 && q[1] < 1 - 0x1p-30;
}

/* ---- the public entry points ------------------------------------------------------ */

static size_t all_lines(size_t n)
{
	return (n + 4) * (n + 3) / 2 + 2 * n + 8;
}

/* Room for the tracked lines: every line up to about 1100 points (then no
 * line is untracked and no sweep is needed), else 256 per point (a
 * pattern of 4096 points has about 120000 lines within 6 points of its
 * maximum at the start, many more as it improves); or the caller's. */
static size_t capacity(size_t n, size_t max_lines)
{
	if (max_lines)
		return max_lines < all_lines(n) ? max_lines : all_lines(n);
	return all_lines(n) <= 640000 ? all_lines(n) : 256 * n + 4096;
}

size_t qrt_optimize_local_scratch_size(size_t n, size_t max_lines)
{
	size_t cap;
	if (n < 2 || n > QRT_OPT_LOCAL_MAX_N)
		return SIZE_MAX;
	cap = capacity(n, max_lines);
	if (cap > (SIZE_MAX / 2) / (2 * sizeof(struct wline) + sizeof(double)))
		return SIZE_MAX;
	/* cur, best; W, and room as large for the hot copies H with their
	 * weights hw; the lines through q; idx, tmp (u32), lower (u8) per
	 * site; the sweep */
	return 4 * n * sizeof(double) + cap * (2 * sizeof(struct wline) + sizeof(double)) +
	       (n + 8) * sizeof(struct wline) + (n + 4) * (2 * sizeof(uint32_t) + 1) +
	       qrt_discrepancy_edge_topo_scratch_size(n) + 4 * QRTI_SCRATCH_SLACK;
}

int qrt_optimize_local(const struct qrt_opt_local_params *p, double *pts, void *scratch,
		       size_t scratch_size, struct qrt_opt_local_status *st)
{
	struct lopt o;
	unsigned char *base;
	size_t n, i, cap;
	if (!p || !pts || !p->start)
		return QRT_EINVAL;
	n = p->n;
	if (qrt_optimize_local_scratch_size(n, p->max_lines) == SIZE_MAX)
		return QRT_EINVAL;
	if (p->max_lines && p->max_lines < 16)
		return QRT_EINVAL;
	if (p->max_moves == 0 && !(p->max_seconds > 0))
		return QRT_EINVAL;
	if (!(p->max_seconds >= 0) || (p->max_seconds > 0 && !p->clock))
		return QRT_EINVAL;
	if (!(p->step > 0 && p->step <= 4))
		return QRT_EINVAL;
	if (qrt_discrepancy_check(p->start, n, 2, NULL))
		return QRT_EINVAL;
	if (!scratch || scratch_size < qrt_optimize_local_scratch_size(n, p->max_lines))
		return QRT_ENOSPC;
	cap = capacity(n, p->max_lines);
	base = qrti_align16(scratch);
	o.cur = (double *)base;
	o.best = o.cur + 2 * n;
	o.W = (struct wline *)(o.best + 2 * n);
	o.H = o.W + cap;
	o.hw = (double *)(o.H + cap);
	o.nl = (struct wline *)qrti_align16(o.hw + cap);
	o.idx = (uint32_t *)(o.nl + n + 8);
	o.tmp = o.idx + n + 4;
	o.lower = (uint8_t *)(o.tmp + n + 4);
	o.topo = o.lower + n + 4;
	o.topo_size = qrt_discrepancy_edge_topo_scratch_size(n) + QRTI_SCRATCH_SLACK;
	o.p = p;
	o.n = n;
	o.dn = (double)n;
	o.cap = cap;
	o.all = cap >= all_lines(n);
	o.nw = 0;
	memset(&o.st, 0, sizeof o.st);
	o.st.best = HUGE_VAL;
	o.t0 = p->clock ? p->clock(p->clock_ctx) : 0;
	qrt_mwc_seed64(&o.g, p->seed);
	/* the start, jittered by at most 2^-36 into general position and
	 * kept inside the open square */
	for (i = 0; i < 2 * n; i++) {
		double v = p->start[i] + (qrt_mwc_double(&o.g) - 0.5) * 0x1p-35;
		o.cur[i] = v < 0x1p-30 ? 0x1p-30 : (v > 1 - 0x1p-30 ? 1 - 0x1p-30 : v);
	}
	measure(&o, 0);
	for (;;) {
		uint32_t pt;
		double q[2], Dn, Fn;
		if ((p->max_moves && o.st.moves >= p->max_moves) ||
		    (p->max_seconds > 0 && (o.st.moves & 15) == 0 && now(&o) >= p->max_seconds))
			break;
		o.st.moves++;
		if (!make_move(&o, &pt, q) || propose(&o, pt, q, &Dn, &Fn))
			continue;
		if (Dn <= o.D && (Dn < o.D || Fn < o.F * (1 - 1e-12))) {
			keep(&o, pt, q);
			if (p->progress) {
				o.st.seconds = now(&o);
				o.st.pts = o.cur;
				p->progress(p->progress_ctx, &o.st);
			}
		}
	}
	if (o.kept_since)
		measure(&o, 1);
	memcpy(pts, o.best, 2 * n * sizeof *pts);
	o.st.seconds = now(&o);
	o.st.pts = NULL;
	if (st)
		*st = o.st;
	return 0;
}
