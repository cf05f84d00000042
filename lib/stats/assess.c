/* SPDX-License-Identifier: MIT */
/* The SP 800-90B non-IID assessment of a sample set, H_original and
 * H_bitstring as NIST's ea_non_iid computes them: see qrt/stats.h. */
#include <string.h>

#include "qrt/stats.h"
#include "qrti_stats.h"

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

static const qrt_sp90b_assess_opts all = { QRT_SP90B_ALL, QRT_SP90B_ALL, NULL, NULL };

/* Scratch of the estimators selected in mask on n samples of `bits` bits;
 * *min_part: the same with MultiMMC and LZ78Y at their 16 KiB minimum. */
static size_t est_need(uint32_t mask, size_t n, unsigned bits, size_t *min_part)
{
	size_t worst = 0, least = 0;
	int e;
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		size_t k;
		if (!(mask >> e & 1u))
			continue;
		if (qrt_sp90b_binary_only(e) && bits != 1)
			continue;
		k = qrt_sp90b_scratch_size(e, n, bits);
		if (k > worst)
			worst = k;
		if (e == QRT_SP90B_MULTI_MMC || e == QRT_SP90B_LZ78Y)
			k = k < 16384u ? k : 16384u;
		if (k > least)
			least = k;
	}
	*min_part = least;
	return worst;
}

/* see qrt/stats.h */
size_t qrt_sp90b_assess_scratch_size(size_t n, unsigned bits,
				     const qrt_sp90b_assess_opts *opts, size_t *minimum)
{
	size_t head, w0, w1, m0, m1, worst, least;
	if (!opts)
		opts = &all;
	if (bits < 1 || bits > 8 || n < 2 || n > (UINT32_MAX - 1024) / 8) {
		if (minimum)
			*minimum = 0;
		return 0;
	}
	/* the mapped samples, then the bitstring */
	head = ALIGN8(n) + (bits > 1 && opts->bitstring ? ALIGN8(n * bits) : 0);
	/* k <= 2 runs the estimators of opts->original on binary samples */
	w0 = est_need(opts->original, n, bits, &m0);
	w1 = est_need(opts->original, n, 1, &m1);
	worst = w0 > w1 ? w0 : w1;
	least = m0 > m1 ? m0 : m1;
	if (bits > 1 && opts->bitstring) {
		w0 = est_need(opts->bitstring, n * bits, 1, &m0);
		worst = w0 > worst ? w0 : worst;
		least = m0 > least ? m0 : least;
	}
	if (minimum)
		*minimum = head + least;
	return head + worst;
}

/* Runs the estimators of mask on t[0..n-1] (values < 2^bits, alphabet k)
 * into rc[], h[]; QRT_ENOSPC if a table outgrew the scratch. */
static int run(const qrt_sp90b_assess_opts *o, int on_bits, uint32_t mask,
	       const uint8_t *t, size_t n, unsigned bits, unsigned k, void *scr,
	       size_t size, int *rc, double *h)
{
	int e, status = QRT_OK;
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		if (!(mask >> e & 1u) || (qrt_sp90b_binary_only(e) && bits != 1))
			continue;
		if (e == QRT_SP90B_LRS && (mask >> QRT_SP90B_TTUPLE & 1u))
			continue; /* computed with t-tuple */
		if (o->progress)
			o->progress(o->user, e, on_bits);
		if (e == QRT_SP90B_TTUPLE && (mask >> QRT_SP90B_LRS & 1u)) {
			qrti_sp90b_tuples(t, n, bits, scr, &h[QRT_SP90B_TTUPLE],
					  &rc[QRT_SP90B_TTUPLE], &h[QRT_SP90B_LRS],
					  &rc[QRT_SP90B_LRS]);
			continue;
		}
		rc[e] = qrti_sp90b_estimate(e, t, n, bits, k, scr, size, &h[e]);
		if (rc[e] == QRT_ENOSPC)
			status = QRT_ENOSPC;
	}
	return status;
}

/* The minimum over the estimators that gave a number; 0 if none did. */
static int lowest(const int *rc, const double *h, double *hmin)
{
	int e, best = -1;
	for (e = 0; e < QRT_SP90B_NEST; e++)
		if (rc[e] == QRT_OK && (best < 0 || h[e] < *hmin)) {
			*hmin = h[e];
			best = e;
		}
	return best;
}

/* see qrt/stats.h */
int qrt_sp90b_assess(const uint8_t *s, size_t n, unsigned bits,
		     const qrt_sp90b_assess_opts *opts, void *scratch,
		     size_t scratch_size, qrt_sp90b_assessment *a)
{
	size_t minimum, head, i, j;
	unsigned char present[256];
	uint8_t map[256], *t, *b = NULL;
	unsigned k = 0, v, lim;
	int e, rc0, rc1 = QRT_OK, lo0, lo1;
	double h0 = 0.0, h1 = 0.0;
	void *scr;

	if (!opts)
		opts = &all;
	if (!a || bits < 1 || bits > 8 || (n > 0 && !s))
		return QRT_EINVAL;
	lim = 1u << bits;
	memset(present, 0, sizeof present);
	for (i = 0; i < n; i++) {
		if (s[i] >= lim)
			return QRT_EINVAL;
		present[s[i]] = 1;
	}
	if (n < 2)
		return QRT_ERANGE;
	qrt_sp90b_assess_scratch_size(n, bits, opts, &minimum);
	if (minimum == 0)
		return QRT_ERANGE; /* more samples than the estimators index */
	if (!scratch || scratch_size < minimum)
		return QRT_ENOSPC;
	memset(a, 0, sizeof *a);
	for (e = 0; e < QRT_SP90B_NEST; e++)
		a->rc[0][e] = a->rc[1][e] = 1; /* not run */
	a->bits = bits;
	a->samples = n;
	a->lowest = -1;
	for (v = 0; v < lim; v++)
		if (present[v])
			map[v] = (uint8_t)k++;
	a->alphabet = k;
	a->h_original = bits;
	a->h_bitstring = 1.0;
	a->h_assessed = bits;
	if (k < 2) {
		/* one value: no entropy (NIST's tool awards none) */
		a->h_original = a->h_assessed = 0.0;
		return QRT_OK;
	}
	head = ALIGN8(n) + (bits > 1 && opts->bitstring ? ALIGN8(n * bits) : 0);
	t = (uint8_t *)scratch;
	for (i = 0; i < n; i++)
		t[i] = map[s[i]];
	scr = (uint8_t *)scratch + head;
	if (k == 2) {
		/* binary after mapping: all estimators on the samples */
		rc0 = run(opts, 0, opts->original, t, n, 1, 2, scr, scratch_size - head,
			  a->rc[0], a->h[0]);
	} else {
		rc0 = run(opts, 0, opts->original, t, n, bits, k, scr, scratch_size - head,
			  a->rc[0], a->h[0]);
		if (opts->bitstring) {
			b = (uint8_t *)scratch + ALIGN8(n);
			for (i = 0; i < n; i++)
				for (j = 0; j < bits; j++)
					b[i * bits + j] = (uint8_t)((s[i] >> (bits - 1 - j)) & 1u);
			a->bitstring = 1;
			rc1 = run(opts, 1, opts->bitstring, b, n * bits, 1, 2, scr,
				  scratch_size - head, a->rc[1], a->h[1]);
		}
	}
	lo0 = lowest(a->rc[0], a->h[0], &h0);
	lo1 = a->bitstring ? lowest(a->rc[1], a->h[1], &h1) : -1;
	if (lo0 >= 0 && h0 < a->h_original)
		a->h_original = h0;
	if (lo1 >= 0 && h1 < a->h_bitstring)
		a->h_bitstring = h1;
	if (lo0 >= 0 && a->h_original <= a->h_assessed) {
		a->h_assessed = a->h_original;
		a->lowest = lo0;
	}
	if (lo1 >= 0 && bits * a->h_bitstring < a->h_assessed) {
		a->h_assessed = bits * a->h_bitstring;
		a->lowest = lo1;
		a->lowest_bitstring = 1;
	}
	return rc0 ? rc0 : rc1;
}
