/* SPDX-License-Identifier: MIT */
/* Nelder-Mead pattern optimizer: see qrt/optimize.h. */
#include <math.h>
#include <string.h>

#include "qrt/optimize.h"
#include "qrt/discrepancy.h"
#include "qrt/mwc.h"
#include "qrti_discrepancy.h"

struct run {
	const struct qrt_opt_params *p;
	size_t dim;      /* 2n */
	void *dscratch;  /* discrepancy scratch */
	size_t dsize;
	double *best_x;  /* best pattern so far */
	struct qrt_opt_status st;
	double t0;
	int stop;
};

static size_t disc_size(size_t n, enum qrt_opt_metric m)
{
	return m == QRT_OPT_EDGE ? qrt_discrepancy_edge_topo_scratch_size(n)
				 : qrt_discrepancy_star2d_scratch_size(n);
}

size_t qrt_optimize_scratch_size(size_t n, enum qrt_opt_metric metric)
{
	size_t d = 2 * n;
	if (n == 0 || n > QRT_OPT_MAX_N ||
	    (metric != QRT_OPT_EDGE && metric != QRT_OPT_STAR))
		return SIZE_MAX;
	/* simplex (d+1)*d, values d+1, centroid, 3 trial points, best: 5d */
	return ((d + 1) * d + (d + 1) + 5 * d) * sizeof(double) + disc_size(n, metric) +
	       2 * QRTI_SCRATCH_SLACK;
}

static double now(struct run *r)
{
	return r->p->clock ? r->p->clock(r->p->clock_ctx) - r->t0 : 0;
}

static void report(struct run *r)
{
	if (r->p->progress) {
		r->st.seconds = now(r);
		r->p->progress(r->p->progress_ctx, &r->st);
	}
}

/* The objective of a clamped pattern; checks the budget after each call. */
static double eval(struct run *r, double *x)
{
	double v = 1;
	size_t i;
	int rc;
	for (i = 0; i < r->dim; i++)
		x[i] = x[i] < 0 ? 0 : (x[i] > 1 ? 1 : x[i]);
	rc = r->p->metric == QRT_OPT_EDGE
		     ? qrt_discrepancy_edge_topo(x, r->p->n, r->dscratch, r->dsize, &v)
		     : qrt_discrepancy_star2d(x, r->p->n, r->dscratch, r->dsize, &v);
	if (rc)
		v = HUGE_VAL; /* cannot happen for clamped finite input */
	r->st.evals++;
	if (v < r->st.best) {
		r->st.best = v;
		memcpy(r->best_x, x, r->dim * sizeof *x);
		report(r);
	} else if ((r->st.evals & 255) == 0) {
		report(r);
	}
	if ((r->p->max_evals && r->st.evals >= r->p->max_evals) ||
	    (r->p->max_seconds > 0 && now(r) >= r->p->max_seconds))
		r->stop = 1;
	return v;
}

int qrt_optimize(const struct qrt_opt_params *p, double *pts, void *scratch,
		 size_t scratch_size, struct qrt_opt_status *st)
{
	struct run r;
	size_t d, i, j, need;
	double *S, *f, *c, *xr, *xe, *xc, step0;
	unsigned char *base;
	qrt_mwc g;
	/* adaptive coefficients for high dimension (Gao and Han 2012) */
	double alpha = 1, beta, gamma, delta;
	if (!p || !pts)
		return QRT_EINVAL;
	need = qrt_optimize_scratch_size(p->n, p->metric);
	if (need == SIZE_MAX)
		return QRT_EINVAL;
	if (p->max_evals == 0 && !(p->max_seconds > 0))
		return QRT_EINVAL;
	if (p->max_seconds > 0 && !p->clock)
		return QRT_EINVAL;
	if (!(p->max_seconds >= 0) || !(p->step >= 0 && p->step <= 1))
		return QRT_EINVAL;
	if (p->start && qrt_discrepancy_check(p->start, p->n, 2, NULL))
		return QRT_EINVAL;
	if (!scratch || scratch_size < need)
		return QRT_ENOSPC;
	d = 2 * p->n;
	beta = 1 + 2.0 / (double)d;
	gamma = 0.75 - 1.0 / (2.0 * (double)d);
	delta = 1 - 1.0 / (double)d;
	base = qrti_align16(scratch);
	S = (double *)base;
	f = S + (d + 1) * d;
	c = f + (d + 1);
	xr = c + d;
	xe = xr + d;
	xc = xe + d;
	r.best_x = xc + d;
	r.dscratch = r.best_x + d;
	r.dsize = disc_size(p->n, p->metric) + QRTI_SCRATCH_SLACK;
	r.p = p;
	r.dim = d;
	r.st.evals = 0;
	r.st.restarts = 0;
	r.st.best = HUGE_VAL;
	r.st.seconds = 0;
	r.stop = 0;
	r.t0 = 0;
	r.t0 = p->clock ? p->clock(p->clock_ctx) : 0;
	qrt_mwc_seed64(&g, p->seed);
	step0 = p->step > 0 ? p->step : 0.1;

	for (i = 0; i < d; i++)
		S[i] = p->start ? p->start[i] : qrt_mwc_double(&g);
	memcpy(r.best_x, S, d * sizeof *S);
	for (;;) {
		/* (re)start: a simplex around the best pattern, its size cycling
		 * through step0 / 2^k so both coarse and fine moves get tried */
		double step = step0 / (double)(1u << (r.st.restarts % 6));
		size_t stall = 0;
		double last_best;
		memcpy(S, r.best_x, d * sizeof *S);
		f[0] = eval(&r, S);
		for (i = 1; i <= d && !r.stop; i++) {
			double *v = S + i * d;
			double u = qrt_mwc_double(&g);
			memcpy(v, S, d * sizeof *S);
			v[i - 1] += (u < 0.5 ? -1 : 1) * step * (0.5 + u);
			if (v[i - 1] < 0 || v[i - 1] > 1)
				v[i - 1] = S[i - 1] - (v[i - 1] - S[i - 1]);
			f[i] = eval(&r, v);
		}
		last_best = r.st.best;
		while (!r.stop) {
			size_t b = 0, w = 0, sw;
			double fr;
			for (i = 1; i <= d; i++) {
				if (f[i] < f[b])
					b = i;
				if (f[i] > f[w])
					w = i;
			}
			sw = b;
			for (i = 0; i <= d; i++)
				if (i != w && f[i] >= f[sw])
					sw = i;
			if (f[w] - f[b] <= 1e-12 || stall > 30 * d)
				break; /* flat or stuck: restart */
			for (j = 0; j < d; j++)
				c[j] = 0;
			for (i = 0; i <= d; i++)
				if (i != w)
					for (j = 0; j < d; j++)
						c[j] += S[i * d + j];
			for (j = 0; j < d; j++) {
				c[j] /= (double)d;
				xr[j] = c[j] + alpha * (c[j] - S[w * d + j]);
			}
			fr = eval(&r, xr);
			if (fr < f[b]) {
				double fe;
				for (j = 0; j < d; j++)
					xe[j] = c[j] + beta * (xr[j] - c[j]);
				fe = r.stop ? HUGE_VAL : eval(&r, xe);
				if (fe < fr) {
					memcpy(S + w * d, xe, d * sizeof *xe);
					f[w] = fe;
				} else {
					memcpy(S + w * d, xr, d * sizeof *xr);
					f[w] = fr;
				}
			} else if (fr < f[sw]) {
				memcpy(S + w * d, xr, d * sizeof *xr);
				f[w] = fr;
			} else {
				int outside = fr < f[w];
				double fc;
				for (j = 0; j < d; j++)
					xc[j] = outside ? c[j] + gamma * (xr[j] - c[j])
							: c[j] + gamma * (S[w * d + j] - c[j]);
				fc = r.stop ? HUGE_VAL : eval(&r, xc);
				if (fc < (outside ? fr : f[w])) {
					memcpy(S + w * d, xc, d * sizeof *xc);
					f[w] = fc;
				} else {
					for (i = 0; i <= d && !r.stop; i++) {
						if (i == b)
							continue;
						for (j = 0; j < d; j++)
							S[i * d + j] = S[b * d + j] +
								       delta * (S[i * d + j] - S[b * d + j]);
						f[i] = eval(&r, S + i * d);
					}
				}
			}
			if (r.st.best < last_best) {
				last_best = r.st.best;
				stall = 0;
			} else {
				stall++;
			}
		}
		if (r.stop)
			break;
		r.st.restarts++;
	}
	memcpy(pts, r.best_x, d * sizeof *pts);
	r.st.seconds = now(&r);
	if (st)
		*st = r.st;
	return 0;
}
