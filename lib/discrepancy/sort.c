/* SPDX-License-Identifier: MIT */
/* Sorting and input checks for the discrepancy code: see qrti_discrepancy.h. */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

/* Bottom-up merge sort, ping-ponging between the two arrays. Runs of 16 are
 * first sorted by insertion. */
#define RUN 16

struct keyctx {
	const double *key;
	size_t stride;
};

static int cmp_key(uint32_t a, uint32_t b, const void *ctx)
{
	const struct keyctx *k = ctx;
	double x = k->key[(size_t)a * k->stride], y = k->key[(size_t)b * k->stride];
	return x < y ? -1 : (x > y ? 1 : 0);
}

void qrti_sort_cmp(uint32_t *idx, uint32_t *tmp, size_t n, qrti_cmp_fn cmp,
		   const void *ctx)
{
	uint32_t *src = idx, *dst = tmp, *t;
	size_t i, j, w;
	for (i = 0; i < n; i += RUN) {
		size_t end = i + RUN < n ? i + RUN : n;
		for (j = i + 1; j < end; j++) {
			uint32_t v = idx[j];
			size_t k = j;
			while (k > i && cmp(v, idx[k - 1], ctx) < 0) {
				idx[k] = idx[k - 1];
				k--;
			}
			idx[k] = v;
		}
	}
	for (w = RUN; w < n; w *= 2) {
		for (i = 0; i < n; i += 2 * w) {
			size_t mid = i + w < n ? i + w : n;
			size_t end = i + 2 * w < n ? i + 2 * w : n;
			size_t a = i, b = mid, o = i;
			while (a < mid && b < end)
				dst[o++] = cmp(src[b], src[a], ctx) < 0 ? src[b++] : src[a++];
			while (a < mid)
				dst[o++] = src[a++];
			while (b < end)
				dst[o++] = src[b++];
		}
		t = src;
		src = dst;
		dst = t;
	}
	if (src != idx)
		memcpy(idx, src, n * sizeof *idx);
}

void qrti_sort_by_key(uint32_t *idx, uint32_t *tmp, size_t n, const double *key,
		      size_t stride)
{
	struct keyctx k;
	k.key = key;
	k.stride = stride;
	qrti_sort_cmp(idx, tmp, n, cmp_key, &k);
}

int qrti_check(const double *pts, size_t n, unsigned d, size_t *bad)
{
	size_t i, m;
	if (n == 0 || d == 0)
		return QRT_EINVAL;
	m = n * d;
	for (i = 0; i < m; i++)
		if (!isfinite(pts[i])) {
			if (bad)
				*bad = i;
			return QRT_ENUMERIC;
		}
	for (i = 0; i < m; i++)
		if (!(pts[i] >= 0.0 && pts[i] <= 1.0)) {
			if (bad)
				*bad = i;
			return QRT_EINVAL;
		}
	return 0;
}

int qrt_discrepancy_check(const double *pts, size_t n, unsigned d, size_t *bad_index)
{
	if (!pts || n == 0 || d == 0 || n > SIZE_MAX / d)
		return QRT_EINVAL;
	return qrti_check(pts, n, d, bad_index);
}
