/* SPDX-License-Identifier: MIT */
/* Progressive multi-jittered (0,2) sequences: see qrt/sequences.h. */
#include "qrt/sequences.h"
#include "qrt/mwc.h"
#include "qrti_align.h"
#include "qrti_sampling.h"

/*
 * Christensen, Kensler and Kilpatrick's construction (EGSR 2018): from
 * N = 4^k points to 2N, each new point goes to the subquadrant diagonally
 * opposite its parent's within the parent's cell of the 2^k x 2^k grid;
 * from 2N to 4N, the two new points of a cell take the two remaining
 * subquadrants (which one gets which is random). Inside its subquadrant a
 * point must also avoid every occupied elementary interval of the new
 * total 2^M: a column X and row Y at resolution 2^-M are valid when, for
 * every shape a = 0..M, the cell (X >> (M-a), Y >> a) of the 2^a x 2^(M-a)
 * grid is free. The paper throws random candidates until one is valid; here
 * the valid (X, Y) pairs of the subquadrant are enumerated (columns in random
 * order, then rows in random order) and the first taken, so the cost is
 * bounded and a dead end would be reported, not looped on.
 */

struct pmj {
	uint32_t *X, *Y;   /* 32-bit fixed-point coordinates */
	uint32_t *occ;     /* bitmaps: shape a at occ + a * words(M) */
	unsigned M;        /* current total is 2^M */
	qrt_mwc g;
};

static size_t occ_words(unsigned M)
{
	return ((size_t)1 << M) / 32 + 1;
}

static unsigned log2_ceil(size_t n)
{
	unsigned m = 0;
	while (((size_t)1 << m) < n)
		m++;
	return m;
}

size_t qrt_pmj02_scratch_size(size_t n)
{
	unsigned M;
	if (n == 0 || n > QRT_PMJ02_MAX_POINTS)
		return 0;
	M = log2_ceil(n);
	return 2 * ((size_t)1 << M) * 4 + (M + 1) * occ_words(M) * 4 + QRTI_ALIGN_SLACK;
}

static inline size_t cell_bit(unsigned M, unsigned a, uint32_t X, uint32_t Y)
{
	/* X, Y are column / row at resolution 2^-M */
	uint32_t cx = a ? X >> (M - a) : 0, cy = a < M ? Y >> a : 0;
	return (size_t)a * occ_words(M) * 32 + ((size_t)cy << a) + cx;
}

static int shape_free(const struct pmj *P, unsigned a, uint32_t X, uint32_t Y)
{
	size_t b = cell_bit(P->M, a, X, Y);
	return !(P->occ[b / 32] >> (b % 32) & 1u);
}

static int is_free(const struct pmj *P, uint32_t X, uint32_t Y)
{
	unsigned a;
	for (a = 1; a < P->M; a++) {
		size_t b = cell_bit(P->M, a, X, Y);
		if (P->occ[b / 32] >> (b % 32) & 1u)
			return 0;
	}
	return 1;
}

static void mark(struct pmj *P, uint32_t X, uint32_t Y)
{
	unsigned a;
	for (a = 0; a <= P->M; a++) {
		size_t b = cell_bit(P->M, a, X, Y);
		P->occ[b / 32] |= 1u << (b % 32);
	}
}

/* Places point idx in subquadrant (sx, sy) of side 2^-(q) (origin in units
 * of that side); returns 0 or QRT_ESTATE when no valid position exists. */
static int place(struct pmj *P, size_t idx, uint32_t sx, uint32_t sy, unsigned q)
{
	unsigned M = P->M;
	uint32_t span = UINT32_C(1) << (M - q); /* columns (and rows) per subquadrant */
	uint32_t c0 = sx << (M - q), r0 = sy << (M - q);
	uint32_t ox = qrt_mwc_next(&P->g), oy = qrt_mwc_next(&P->g), a, b;
	uint32_t mask = span - 1;
	uint64_t kx = qrti_hash2(ox, idx), ky = qrti_hash2(oy, idx);
	for (a = 0; a < span; a++) {
		uint32_t X = c0 + qrti_permute(a & mask, span, kx);
		if (!shape_free(P, M, X, 0))
			continue; /* the column is taken: no row can do */
		for (b = 0; b < span; b++) {
			uint32_t Y = r0 + qrti_permute(b & mask, span, ky);
			if (shape_free(P, 0, 0, Y) && is_free(P, X, Y)) {
				uint32_t jx = qrt_mwc_next(&P->g), jy = qrt_mwc_next(&P->g);
				mark(P, X, Y);
				P->X[idx] = M ? (X << (32 - M)) | (M < 32 ? jx >> M : 0) : jx;
				P->Y[idx] = M ? (Y << (32 - M)) | (M < 32 ? jy >> M : 0) : jy;
				return QRT_OK;
			}
		}
	}
	return QRT_ESTATE;
}

/* Starts a new total 2^M: clears the bitmaps and marks the points so far. */
static void restart(struct pmj *P, unsigned M, size_t have)
{
	size_t i, w = (M + 1) * occ_words(M);
	P->M = M;
	for (i = 0; i < w; i++)
		P->occ[i] = 0;
	for (i = 0; i < have; i++)
		mark(P, P->X[i] >> (32 - M), P->Y[i] >> (32 - M));
}

int qrt_pmj02(double *xy, size_t n, uint64_t seed, void *scratch, size_t scratch_bytes)
{
	struct pmj P;
	size_t need = qrt_pmj02_scratch_size(n), N, i, total;
	unsigned Mmax, k;
	int rc;
	if (!xy || need == 0)
		return QRT_EINVAL;
	if (!scratch || scratch_bytes < need)
		return QRT_ENOSPC;
	Mmax = log2_ceil(n);
	total = (size_t)1 << Mmax;
	P.X = (uint32_t *)qrti_align8(scratch);
	P.Y = P.X + total;
	P.occ = P.Y + total;
	qrt_mwc_seed64(&P.g, seed);
	P.X[0] = qrt_mwc_next(&P.g);
	P.Y[0] = qrt_mwc_next(&P.g);
	for (N = 1, k = 0; N < total; k++, N *= 4) {
		/* even: N -> 2N, diagonally opposite subquadrant */
		restart(&P, 2 * k + 1, N);
		for (i = 0; i < N; i++) {
			uint32_t cx = P.X[i] >> (31 - k), cy = P.Y[i] >> (31 - k);
			if ((rc = place(&P, N + i, cx ^ 1u, cy ^ 1u, k + 1)) != 0)
				return rc;
		}
		if (2 * N >= total)
			break;
		/* odd: 2N -> 4N, the two remaining subquadrants of each cell */
		restart(&P, 2 * k + 2, 2 * N);
		for (i = 0; i < N; i++) {
			uint32_t cx = P.X[i] >> (31 - k), cy = P.Y[i] >> (31 - k);
			uint32_t flip = qrt_mwc_next(&P.g) >> 31;
			uint32_t ax = cx ^ flip, ay = cy ^ (flip ^ 1u);
			if ((rc = place(&P, 2 * N + i, ax, ay, k + 1)) != 0)
				return rc;
			if ((rc = place(&P, 3 * N + i, ax ^ 1u, ay ^ 1u, k + 1)) != 0)
				return rc;
		}
	}
	for (i = 0; i < n; i++) {
		xy[2 * i] = (double)P.X[i] * 0x1p-32;
		xy[2 * i + 1] = (double)P.Y[i] * 0x1p-32;
	}
	return QRT_OK;
}
