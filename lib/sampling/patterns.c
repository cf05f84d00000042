/* SPDX-License-Identifier: MIT */
/* Sampling patterns: see qrt/patterns.h. */
#include "qrt/patterns.h"
#include "qrt/mwc.h"
#include "qrti_align.h"
#include "qrti_sampling.h"
#include "poisson_tables.h"


/*
 * (num / (den * 2^32)) for num < den * 2^32 as a double, rounded down
 * (up = 0) or up (up = 1), with integer arithmetic only: the quotient is
 * formed to 96 fraction bits by long division in 32-bit limbs, then cut to
 * 53 significant bits. Floating-point division would round to nearest,
 * which can put (j + u)/nx exactly on (j+1)/nx, outside its cell, and
 * differs between SSE and x87.
 */
static double frac96(uint64_t num, uint32_t den, int up)
{
	uint64_t r = num % den, q2 = num / den, q1, q0, hi, lo, m;
	unsigned L, drop;
	int rest;
	q1 = (r << 32) / den;
	r = (r << 32) % den;
	q0 = (r << 32) / den;
	r = (r << 32) % den;
	hi = q2;
	lo = (q1 << 32) | q0;
	L = hi ? 64 + qrti_bitlen64(hi) : qrti_bitlen64(lo);
	if (L <= 53) {
		m = lo + (up && r != 0);
		return qrti_ldexp_neg(m, 96);
	}
	drop = L - 53;
	if (drop >= 64) {
		m = hi >> (drop - 64);
		rest = lo != 0 || (hi & ((UINT64_C(1) << (drop - 64)) - 1)) != 0;
	} else {
		m = (lo >> drop) | (drop ? hi << (64 - drop) : 0);
		rest = drop && (lo & ((UINT64_C(1) << drop) - 1)) != 0;
	}
	rest = rest || r != 0;
	if (up && rest)
		m++;
	return qrti_ldexp_neg(m, 96 - drop);
}

/* A coordinate in stratum j of n at offset u/2^32: j/n <= x < (j+1)/n. */
static double stratum_point(uint32_t j, uint32_t n, uint32_t u)
{
	double x = frac96(((uint64_t)j << 32) | u, n, 0);
	if (j > 0 && u < n) {
		/* rounding down may have dropped below j/n: raise to the
		 * smallest double >= j/n (u >= n keeps x above j/n anyway) */
		double lo = frac96((uint64_t)j << 32, n, 1);
		if (x < lo)
			x = lo;
	}
	return x;
}

int qrt_cell_point(uint32_t j, uint32_t k, uint32_t nx, uint32_t ny, uint32_t u32,
		   uint32_t v32, double out[2])
{
	if (!out || nx == 0 || ny == 0 || j >= nx || k >= ny)
		return QRT_EINVAL;
	out[0] = stratum_point(j, nx, u32);
	out[1] = stratum_point(k, ny, v32);
	return QRT_OK;
}

int qrt_pattern_random(double *xy, size_t n, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	if (!xy || n == 0)
		return QRT_EINVAL;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < 2 * n; i++)
		xy[i] = qrt_mwc_double(&g);
	return QRT_OK;
}

int qrt_pattern_jitter(double *xy, uint32_t nx, uint32_t ny, uint64_t seed)
{
	qrt_mwc g;
	uint32_t j, k;
	size_t c = 0;
	if (!xy || nx == 0 || ny == 0 || (uint64_t)nx * ny > (UINT64_C(1) << 31))
		return QRT_EINVAL;
	qrt_mwc_seed64(&g, seed);
	for (k = 0; k < ny; k++)
		for (j = 0; j < nx; j++, c++) {
			uint32_t u = qrt_mwc_next(&g), v = qrt_mwc_next(&g);
			xy[2 * c] = stratum_point(j, nx, u);
			xy[2 * c + 1] = stratum_point(k, ny, v);
		}
	return QRT_OK;
}

int qrt_pattern_nrooks(double *xy, size_t n, uint64_t seed)
{
	qrt_mwc g;
	uint64_t key = qrti_hash2(seed, 0x6e726f6f6b73u);
	uint32_t i;
	if (!xy || n == 0 || n > (UINT32_C(1) << 31))
		return QRT_EINVAL;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < (uint32_t)n; i++) {
		uint32_t u = qrt_mwc_next(&g), v = qrt_mwc_next(&g);
		xy[2 * (size_t)i] = stratum_point(i, (uint32_t)n, u);
		xy[2 * (size_t)i + 1] = stratum_point(qrti_permute(i, (uint32_t)n, key),
						      (uint32_t)n, v);
	}
	return QRT_OK;
}

int qrt_pattern_latin(double *pts, size_t n, unsigned d, uint64_t seed)
{
	qrt_mwc g;
	uint32_t i;
	unsigned t;
	if (!pts || n == 0 || n > (UINT32_C(1) << 31) || d == 0 || d > 64)
		return QRT_EINVAL;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < (uint32_t)n; i++)
		for (t = 0; t < d; t++) {
			uint32_t s = t ? qrti_permute(i, (uint32_t)n, qrti_hash2(seed, t)) : i;
			pts[(size_t)i * d + t] = stratum_point(s, (uint32_t)n, qrt_mwc_next(&g));
		}
	return QRT_OK;
}

int qrt_cmj_sample(uint32_t s, uint32_t nx, uint32_t ny, uint64_t seed, double out[2])
{
	uint32_t col, row, sx, sy, N;
	uint64_t h;
	if (!out || nx == 0 || ny == 0 || (uint64_t)nx * ny > (UINT64_C(1) << 31) ||
	    s >= nx * ny)
		return QRT_EINVAL;
	N = nx * ny;
	col = s % nx;
	row = s / nx;
	/* one shuffle of the fine columns inside a coarse column, shared by all
	 * rows, and one of the fine rows, shared by all columns */
	sx = qrti_permute(col, nx, qrti_hash2(seed, 0xc01u));
	sy = qrti_permute(row, ny, qrti_hash2(seed, 0x40bu));
	h = qrti_hash2(seed ^ UINT64_C(0x6a09e667f3bcc909), s);
	out[0] = stratum_point(col * ny + sy, N, (uint32_t)h);
	out[1] = stratum_point(row * nx + sx, N, (uint32_t)(h >> 32));
	return QRT_OK;
}

int qrt_pattern_cmj(double *xy, uint32_t nx, uint32_t ny, uint64_t seed)
{
	uint32_t s;
	int rc;
	if (!xy || nx == 0 || ny == 0 || (uint64_t)nx * ny > (UINT64_C(1) << 31))
		return QRT_EINVAL;
	for (s = 0; s < nx * ny; s++)
		if ((rc = qrt_cmj_sample(s, nx, ny, seed, xy + 2 * (size_t)s)) != 0)
			return rc;
	return QRT_OK;
}

/* ---- Poisson-disk ------------------------------------------------------ */

#define UNIT (UINT32_C(1) << 31) /* coordinates are X / 2^31 */

struct pgrid {
	uint64_t T;      /* accept when dx^2 + dy^2 >= T (integer units) */
	uint32_t rint;   /* ceil(r * 2^31): T = rint^2 */
	uint32_t C;      /* cell side */
	uint32_t G;      /* cells per side */
	uint32_t R;      /* neighbour search reach in cells */
	int torus;
	uint64_t *cell;  /* G*G entries: X << 32 | Y of the cell's point, or EMPTY */
};

#define QRTI_BOUNDARY_K 16u
#define EMPTY UINT64_MAX /* X < 2^31, so no point packs to all ones */

/*
 * The effective radius is r rounded up to a multiple of 2^-31, rint; with
 * integer coordinates the test dx^2 + dy^2 >= rint^2 is exact and implies
 * distance >= r. No floating-point product is involved, so the patterns
 * are identical on SSE and x87.
 */
static int pgrid_setup(struct pgrid *P, double r, int torus)
{
	double rho;
	uint32_t A, C;
	if (!(r >= 0x1p-24 && r <= 0.5))
		return QRT_EINVAL;
	rho = r * 2147483648.0; /* exact: a power-of-two scale */
	A = (uint32_t)rho;
	P->rint = A + ((double)A < rho);
	P->T = (uint64_t)P->rint * P->rint;
	/* the largest cell side C with 2 (C-1)^2 < T, so a cell holds one point */
	C = (uint32_t)(P->rint / 1.4142135623730951);
	while (C > 1 && 2 * (uint64_t)(C - 1) * (C - 1) >= P->T)
		C--;
	while (2 * (uint64_t)C * C < P->T)
		C++;
	P->C = C;
	P->G = (uint32_t)((UNIT + (uint64_t)C - 1) / C);
	P->R = P->rint / C + (torus ? 2 : 1);
	P->torus = torus;
	return QRT_OK;
}

int qrt_poisson_scratch_size(const qrt_poisson_params *p, size_t cap, size_t *bytes)
{
	struct pgrid P;
	uint64_t need;
	int rc;
	if (!p || !bytes ||
	    (p->method != QRT_POISSON_DART && p->method != QRT_POISSON_GRID &&
	     p->method != QRT_POISSON_BOUNDARY) ||
	    (p->method == QRT_POISSON_BOUNDARY && p->attempts > 1024))
		return QRT_EINVAL;
	if ((rc = pgrid_setup(&P, p->radius, p->toroidal != 0)) != 0)
		return rc;
	if (cap > (UINT32_C(1) << 30))
		return QRT_ERANGE;
	need = (uint64_t)P.G * P.G * 8 + QRTI_ALIGN_SLACK;
	if (p->method == QRT_POISSON_GRID)
		need += (uint64_t)cap * 4;
	if (need > (uint64_t)(size_t)-1 || need >> 40)
		return QRT_ERANGE;
	*bytes = (size_t)need;
	return QRT_OK;
}

static inline uint64_t sq_diff(uint32_t a, uint32_t b, int torus)
{
	uint32_t d = a > b ? a - b : b - a;
	if (torus && d > UNIT / 2)
		d = UNIT - d;
	return (uint64_t)d * d;
}

static inline uint32_t coord_int(double v)
{
	return (uint32_t)(v * 2147483648.0);
}

/* 1 when (X, Y) is at least r from every point in the grid. */
static int pgrid_free(const struct pgrid *P, uint32_t X, uint32_t Y)
{
	int64_t cx = X / P->C, cy = Y / P->C, R = P->R, G = P->G, x0, x1, y0, y1, a, b;
	int pass;
	/* cells two or more away on both axes are farther than r: with
	 * 2 C^2 >= T, dx and dy above C give dx^2 + dy^2 > T (not on the
	 * torus, where the narrower last cell breaks the bound) */
	int skip_corners = !P->torus && R == 2;
	if (P->torus && 2 * R + 1 >= G) {
		x0 = y0 = 0;
		x1 = y1 = G - 1;
	} else if (P->torus) {
		x0 = cx - R;
		x1 = cx + R;
		y0 = cy - R;
		y1 = cy + R;
	} else {
		x0 = cx - R < 0 ? 0 : cx - R;
		y0 = cy - R < 0 ? 0 : cy - R;
		x1 = cx + R >= G ? G - 1 : cx + R;
		y1 = cy + R >= G ? G - 1 : cy + R;
	}
	/* pass 0: the 3 x 3 cells around (X, Y), where a conflict is most
	 * likely, so most rejected candidates stop early; pass 1: the rest */
	for (pass = 0; pass < 2; pass++)
		for (b = y0; b <= y1; b++) {
			int64_t yy = b < 0 ? b + G : b >= G ? b - G : b;
			const uint64_t *row = P->cell + yy * G;
			int edge_row = b == cy - 2 || b == cy + 2;
			int near_row = b >= cy - 1 && b <= cy + 1;
			for (a = x0; a <= x1; a++) {
				int64_t xx;
				uint64_t e;
				int near = near_row && a >= cx - 1 && a <= cx + 1;
				if (near != !pass)
					continue;
				if (skip_corners && edge_row && (a == cx - 2 || a == cx + 2))
					continue;
				xx = a < 0 ? a + G : a >= G ? a - G : a;
				e = row[xx];
				if (e != EMPTY) {
					uint64_t D = sq_diff(X, (uint32_t)(e >> 32), P->torus) +
						     sq_diff(Y, (uint32_t)e, P->torus);
					if (D < P->T)
						return 0;
				}
			}
		}
	return 1;
}

static void pgrid_put(struct pgrid *P, double *xy, size_t idx, uint32_t X, uint32_t Y)
{
	xy[2 * idx] = (double)X * 0x1p-31;
	xy[2 * idx + 1] = (double)Y * 0x1p-31;
	P->cell[(size_t)(Y / P->C) * P->G + X / P->C] = ((uint64_t)X << 32) | Y;
}

/* An integer in [0, w) for w <= 2^32 by one multiply (Lemire, without the
 * rejection step: the bias is below w / 2^32 of one count per value and the
 * result is the same on every platform). */
static inline uint32_t below(qrt_mwc *g, uint64_t w)
{
	return (uint32_t)(((uint64_t)qrt_mwc_next(g) * w) >> 32);
}

/* The 20 cells of the 5 x 5 block around a cell, centre and corners left
 * out, nearest first (pgrid_fast_free). */
static const signed char ring_dx[20] = { -1, 1, 0, 0, -1, 1, -1, 1,
					 -2, 2, 0, 0, -2, 2, -2, 2, -1, 1, -1, 1 };
static const signed char ring_dy[20] = { 0, 0, -1, 1, -1, -1, 1, 1,
					 0, 0, -2, 2, -1, -1, 1, 1, -2, -2, 2, 2 };

/*
 * pgrid_free for the boundary method's hot loop. A point in the candidate's
 * own cell is always too close (2 (C-1)^2 < T), so an occupied centre
 * rejects at once. Away from the square's edges (2 <= cell <= G-4 on both
 * axes: every cell in reach has full side C and nothing wraps) the reach is
 * 2 cells without the corners (see pgrid_free) at fixed offsets in the
 * array; elsewhere the general search decides.
 */
static int pgrid_fast_free(const struct pgrid *P, const ptrdiff_t *off, uint32_t X,
			   uint32_t Y)
{
	uint32_t cx = X / P->C, cy = Y / P->C;
	const uint64_t *c = P->cell + (size_t)cy * P->G + cx;
	int i;
	if (*c != EMPTY)
		return 0;
	if (cx < 2 || cy < 2 || cx + 4 > P->G || cy + 4 > P->G)
		return pgrid_free(P, X, Y);
	for (i = 0; i < 20; i++) {
		uint64_t e = c[off[i]];
		if (e != EMPTY) {
			int64_t dx = (int64_t)X - (int64_t)(e >> 32);
			int64_t dy = (int64_t)Y - (int64_t)(uint32_t)e;
			if ((uint64_t)(dx * dx + dy * dy) < P->T)
				return 0;
		}
	}
	return 1;
}

/* Direction t of 1024 around the circle, scaled by 2^30. */
static void unit_dir(uint32_t t, int64_t *c, int64_t *s)
{
	int64_t a = qrti_poisson_cos[t & 255], b = qrti_poisson_cos[256 - (t & 255)];
	switch ((t >> 8) & 3) {
	case 0: *c = a; *s = b; break;
	case 1: *c = -b; *s = a; break;
	case 2: *c = -a; *s = -b; break;
	default: *c = b; *s = -a; break;
	}
}

/*
 * Boundary sampling: every point, in the order it was made, offers k
 * candidates on the circle of radius rho just above r around it, at k equally
 * spaced directions from a random start, and each candidate that is r from
 * everything is kept at once. A point is visited once, so the output order is
 * the work queue and no active list is needed.
 */
static size_t poisson_boundary(struct pgrid *P, qrt_mwc *g, double *xy, size_t n,
			       size_t cap, uint32_t k)
{
	ptrdiff_t off[20];
	size_t q;
	int64_t rho;
	int i;
	for (i = 0; i < 20; i++)
		off[i] = (ptrdiff_t)ring_dy[i] * (ptrdiff_t)P->G + ring_dx[i];
	/* rho (1 - 2^-29) - 1 > rint: the rounded offset stays outside the
	 * parent's disk, so the parent never rejects its own candidates */
	rho = (int64_t)P->rint + (P->rint >> 12) + 4;
	for (q = 0; q < n && n < cap; q++) {
		uint32_t CX = coord_int(xy[2 * q]), CY = coord_int(xy[2 * q + 1]);
		uint32_t start = below(g, 1024), j;
		for (j = 0; j < k && n < cap; j++) {
			int64_t c, s, X, Y;
			unit_dir(start + (j * 1024) / k, &c, &s);
			/* division, not >>: a negative product's shift is
			 * implementation-defined in C99 */
			X = (int64_t)CX + rho * c / (INT64_C(1) << 30);
			Y = (int64_t)CY + rho * s / (INT64_C(1) << 30);
			if (P->torus) {
				X += X < 0 ? (int64_t)UNIT : X >= (int64_t)UNIT ? -(int64_t)UNIT : 0;
				Y += Y < 0 ? (int64_t)UNIT : Y >= (int64_t)UNIT ? -(int64_t)UNIT : 0;
			} else if (X < 0 || Y < 0 || X >= (int64_t)UNIT || Y >= (int64_t)UNIT) {
				continue;
			}
			if (pgrid_fast_free(P, off, (uint32_t)X, (uint32_t)Y))
				pgrid_put(P, xy, n++, (uint32_t)X, (uint32_t)Y);
		}
	}
	return n;
}

int qrt_poisson(const qrt_poisson_params *p, double *xy, size_t cap, size_t n_init,
		size_t *n_out, void *scratch, size_t scratch_bytes)
{
	struct pgrid P;
	size_t need, n, i;
	uint32_t attempts, *active = NULL, nactive = 0;
	qrt_mwc g;
	int rc;
	if (!xy || !n_out || cap == 0 || n_init > cap || (!scratch && scratch_bytes))
		return QRT_EINVAL;
	if ((rc = qrt_poisson_scratch_size(p, cap, &need)) != 0)
		return rc;
	if (!scratch || scratch_bytes < need)
		return QRT_ENOSPC;
	pgrid_setup(&P, p->radius, p->toroidal != 0);
	P.cell = (uint64_t *)qrti_align8(scratch);
	for (i = 0; i < (size_t)P.G * P.G; i++)
		P.cell[i] = EMPTY;
	if (p->method == QRT_POISSON_GRID)
		active = (uint32_t *)(P.cell + (size_t)P.G * P.G);
	attempts = p->attempts ? p->attempts
			       : p->method == QRT_POISSON_DART ? 1000u
			       : p->method == QRT_POISSON_GRID ? 30u : QRTI_BOUNDARY_K;
	qrt_mwc_seed64(&g, p->seed);
	/* the caller's points: exact multiples of 2^-31 in [0,1), r apart */
	for (n = 0; n < n_init; n++) {
		double x = xy[2 * n], y = xy[2 * n + 1];
		uint32_t X, Y;
		if (!(x >= 0.0 && x < 1.0 && y >= 0.0 && y < 1.0))
			return QRT_EINVAL;
		X = coord_int(x);
		Y = coord_int(y);
		if ((double)X != x * 2147483648.0 || (double)Y != y * 2147483648.0)
			return QRT_EINVAL;
		if (!pgrid_free(&P, X, Y))
			return QRT_EINVAL;
		pgrid_put(&P, xy, n, X, Y);
		if (active)
			active[nactive++] = (uint32_t)n;
	}
	if (p->method == QRT_POISSON_DART) {
		uint32_t fails = 0;
		while (n < cap && fails < attempts) {
			uint32_t X = qrt_mwc_next(&g) >> 1, Y = qrt_mwc_next(&g) >> 1;
			if (pgrid_free(&P, X, Y)) {
				pgrid_put(&P, xy, n++, X, Y);
				fails = 0;
			} else {
				fails++;
			}
		}
		*n_out = n;
		return QRT_OK;
	}
	if (n == 0) {
		uint32_t X = qrt_mwc_next(&g) >> 1, Y = qrt_mwc_next(&g) >> 1;
		pgrid_put(&P, xy, n, X, Y);
		if (active)
			active[nactive++] = (uint32_t)n;
		n++;
	}
	if (p->method == QRT_POISSON_BOUNDARY) {
		*n_out = poisson_boundary(&P, &g, xy, n, cap, attempts);
		return QRT_OK;
	}
	while (nactive > 0 && n < cap) {
		uint32_t a, t, found = 0;
		uint32_t ai = below(&g, nactive);
		uint32_t CX, CY;
		uint64_t W = 4 * (uint64_t)P.rint + 1;
		if (W > (UINT64_C(1) << 32))
			W = UINT64_C(1) << 32; /* r = 1/2: offsets up to 2r - 2^-31 */
		a = active[ai];
		CX = coord_int(xy[2 * (size_t)a]);
		CY = coord_int(xy[2 * (size_t)a + 1]);
		for (t = 0; t < attempts && !found; t++) {
			int64_t dx, dy, X, Y;
			uint64_t D;
			do { /* uniform in the annulus [r, 2r]: rejection from the square */
				dx = (int64_t)below(&g, W) - 2 * (int64_t)P.rint;
				dy = (int64_t)below(&g, W) - 2 * (int64_t)P.rint;
				D = (uint64_t)(dx * dx) + (uint64_t)(dy * dy);
			} while (D < P.T || D > 4 * P.T);
			X = (int64_t)CX + dx;
			Y = (int64_t)CY + dy;
			if (P.torus) {
				X = ((X % (int64_t)UNIT) + (int64_t)UNIT) % (int64_t)UNIT;
				Y = ((Y % (int64_t)UNIT) + (int64_t)UNIT) % (int64_t)UNIT;
			} else if (X < 0 || Y < 0 || X >= (int64_t)UNIT || Y >= (int64_t)UNIT) {
				continue;
			}
			if (pgrid_free(&P, (uint32_t)X, (uint32_t)Y)) {
				pgrid_put(&P, xy, n, (uint32_t)X, (uint32_t)Y);
				active[nactive++] = (uint32_t)n++;
				found = 1;
			}
		}
		if (!found)
			active[ai] = active[--nactive];
	}
	*n_out = n;
	return QRT_OK;
}

/* ---- best candidate ------------------------------------------------------- */

static uint32_t bc_grid(size_t n)
{
	uint32_t G = 1;
	while ((uint64_t)(G + 1) * (G + 1) <= n / 2)
		G++;
	return G;
}

size_t qrt_bestcandidate_scratch_size(size_t n)
{
	uint64_t G;
	if (n == 0 || n > (UINT32_C(1) << 26))
		return 0;
	G = bc_grid(n);
	return (size_t)((G * G + n) * 4 + QRTI_ALIGN_SLACK);
}

/* Squared distance from (X, Y) to the nearest point in the grid, searching
 * rings of cells outwards until no closer point can exist. */
static uint64_t bc_nearest(const uint32_t *head, const uint32_t *next, const double *xy,
			   uint32_t G, uint32_t CW, int torus, uint32_t X, uint32_t Y)
{
	uint64_t best = UINT64_MAX;
	int64_t cx = X / CW, cy = Y / CW, t;
	for (t = 0; t <= (int64_t)G; t++) {
		int64_t a, b;
		/* every point outside rings 0..t-1 is at least (t-1)*CW away
		 * (t-2 on the torus, where the last cell is narrower) */
		int64_t lb = t - (torus ? 2 : 1);
		if (lb > 0 && (uint64_t)(lb * (int64_t)CW) * (uint64_t)(lb * (int64_t)CW) > best)
			break;
		for (b = cy - t; b <= cy + t; b++) {
			int64_t step = (b == cy - t || b == cy + t) ? 1 : 2 * t;
			int64_t yy = b;
			if (torus)
				yy = (b % G + G) % G;
			else if (b < 0 || b >= G)
				continue;
			for (a = cx - t; a <= cx + t; a += step ? step : 1) {
				int64_t xx = a;
				uint32_t e;
				if (torus)
					xx = (a % G + G) % G;
				else if (a < 0 || a >= G)
					continue;
				for (e = head[yy * G + xx]; e; e = next[e - 1]) {
					const double *q = xy + 2 * (size_t)(e - 1);
					uint64_t D = sq_diff(X, coord_int(q[0]), torus) +
						     sq_diff(Y, coord_int(q[1]), torus);
					if (D < best)
						best = D;
				}
				if (t == 0)
					break;
			}
		}
	}
	return best;
}

int qrt_bestcandidate(double *xy, size_t n, uint32_t k, int toroidal, uint64_t seed,
		      void *scratch, size_t scratch_bytes)
{
	uint32_t G, CW, *head, *next;
	size_t i, need = qrt_bestcandidate_scratch_size(n);
	qrt_mwc g;
	if (!xy || need == 0)
		return QRT_EINVAL;
	if (!scratch || scratch_bytes < need)
		return QRT_ENOSPC;
	if (k == 0)
		k = 10;
	G = bc_grid(n);
	CW = (uint32_t)((UNIT + G - 1) / G);
	head = (uint32_t *)qrti_align8(scratch);
	next = head + (size_t)G * G;
	for (i = 0; i < (size_t)G * G; i++)
		head[i] = 0;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i < n; i++) {
		uint32_t bx = 0, by = 0, c;
		uint64_t bd = 0;
		for (c = 0; c < (i ? k : 1); c++) {
			uint32_t X = qrt_mwc_next(&g) >> 1, Y = qrt_mwc_next(&g) >> 1;
			uint64_t D = i ? bc_nearest(head, next, xy, G, CW, toroidal != 0, X, Y) : 0;
			if (c == 0 || D > bd) {
				bd = D;
				bx = X;
				by = Y;
			}
		}
		xy[2 * i] = (double)bx * 0x1p-31;
		xy[2 * i + 1] = (double)by * 0x1p-31;
		{
			size_t cell = (size_t)(by / CW) * G + bx / CW;
			next[i] = head[cell];
			head[cell] = (uint32_t)i + 1;
		}
	}
	return QRT_OK;
}
