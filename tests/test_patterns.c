/* SPDX-License-Identifier: MIT */
/* Tests for the sampling patterns (lib/sampling/patterns.c). Cell membership is
 * decided exactly with fma(); Poisson-disk distances are checked on all
 * pairs with exact integer arithmetic written here, independently of the
 * library's; best-candidate is replayed by a brute-force search. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/poisson_kat.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* Exactly j/n <= x < (j+1)/n? fma rounds once, so its sign is exact. */
static int in_stratum(double x, uint32_t j, uint32_t n)
{
	return fma(x, (double)n, -(double)j) >= 0.0 &&
	       fma(x, (double)n, -(double)j - 1.0) < 0.0;
}

/* The stratum of x among n, decided exactly. */
static uint32_t stratum(double x, uint32_t n)
{
	uint32_t s = (uint32_t)(x * n);
	if (s >= n)
		s = n - 1;
	if (s > 0 && !in_stratum(x, s, n) && in_stratum(x, s - 1, n))
		s--;
	else if (s + 1 < n && !in_stratum(x, s, n) && in_stratum(x, s + 1, n))
		s++;
	assert_true(in_stratum(x, s, n));
	return s;
}

static void random_pattern(void **state)
{
	double a[200], b[200];
	int i;
	(void)state;
	assert_int_equal(qrt_pattern_random(a, 100, 9), 0);
	assert_int_equal(qrt_pattern_random(b, 100, 9), 0);
	assert_memory_equal(a, b, sizeof a);
	for (i = 0; i < 200; i++)
		assert_true(a[i] >= 0.0 && a[i] < 1.0);
	assert_int_equal(qrt_pattern_random(b, 100, 10), 0);
	assert_true(memcmp(a, b, sizeof a) != 0);
	assert_int_equal(qrt_pattern_random(a, 0, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_random(NULL, 3, 1), QRT_EINVAL);
}

/* Offsets 0 and 2^32-1 in every kind of stratum: the point stays in its
 * cell, including where (j + 1 - 2^-32)/n rounds to nearest onto (j+1)/n,
 * and u = 0 lands exactly on a border that is a double. */
static void cell_borders(void **state)
{
	uint32_t ns[] = { 1, 2, 3, 5, 7, 10, 49, 1000, 65536, 2147483647u, 4294967295u };
	uint32_t us[] = { 0, 1, 2, 0x7fffffffu, 0x80000000u, 0xfffffffeu, 0xffffffffu };
	size_t a, b, c;
	(void)state;
	for (a = 0; a < N_OF(ns); a++) {
		uint32_t n = ns[a];
		uint32_t js[] = { 0, 1, n / 3, n / 2, n - 2, n - 1 };
		for (b = 0; b < N_OF(js); b++) {
			uint32_t j = js[b] < n ? js[b] : 0;
			for (c = 0; c < N_OF(us); c++) {
				double p[2];
				assert_int_equal(qrt_cell_point(j, j, n, n, us[c], us[c], p), 0);
				if (!in_stratum(p[0], j, n))
					print_error("n=%u j=%u u=%u: %a\n", n, j, us[c], p[0]);
				assert_true(in_stratum(p[0], j, n));
				assert_true(p[0] < 1.0 && p[1] == p[0]);
			}
		}
	}
	/* borders that are doubles are hit exactly */
	{
		double p[2];
		assert_int_equal(qrt_cell_point(3, 0, 8, 1, 0, 0, p), 0);
		assert_true(p[0] == 0.375 && p[1] == 0.0);
		assert_int_equal(qrt_cell_point(1, 1, 2, 4, 0, 0, p), 0);
		assert_true(p[0] == 0.5 && p[1] == 0.25);
		assert_int_equal(qrt_cell_point(0, 0, 1, 1, 0xffffffffu, 0xffffffffu, p), 0);
		assert_true(p[0] < 1.0 && p[0] == 1.0 - 0x1p-32);
		assert_int_equal(qrt_cell_point(2, 0, 2, 1, 0, 0, p), QRT_EINVAL);
		assert_int_equal(qrt_cell_point(0, 0, 0, 1, 0, 0, p), QRT_EINVAL);
	}
}

static void jitter_pattern(void **state)
{
	uint32_t dims[][2] = { { 1, 1 }, { 3, 5 }, { 4, 4 }, { 7, 1 }, { 1, 9 }, { 33, 17 } };
	static double xy[2 * 33 * 17];
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(dims); a++) {
		uint32_t nx = dims[a][0], ny = dims[a][1], c;
		assert_int_equal(qrt_pattern_jitter(xy, nx, ny, a), 0);
		for (c = 0; c < nx * ny; c++) {
			assert_true(in_stratum(xy[2 * c], c % nx, nx));
			assert_true(in_stratum(xy[2 * c + 1], c / nx, ny));
		}
	}
	assert_int_equal(qrt_pattern_jitter(xy, 0, 3, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_jitter(xy, 65536, 65536, 1), QRT_EINVAL);
}

static void nrooks_and_latin(void **state)
{
	size_t ns[] = { 1, 2, 7, 100, 1000, 4099 };
	static double pts[4099 * 5];
	static unsigned char seen[4099];
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(ns); a++) {
		uint32_t n = (uint32_t)ns[a], i;
		unsigned t;
		assert_int_equal(qrt_pattern_nrooks(pts, n, 3), 0);
		memset(seen, 0, n);
		for (i = 0; i < n; i++) {
			assert_true(in_stratum(pts[2 * i], i, n));
			seen[stratum(pts[2 * i + 1], n)]++;
		}
		for (i = 0; i < n; i++)
			assert_int_equal(seen[i], 1);
		assert_int_equal(qrt_pattern_latin(pts, n, 5, 8), 0);
		for (t = 0; t < 5; t++) {
			memset(seen, 0, n);
			for (i = 0; i < n; i++)
				seen[stratum(pts[5 * i + t], n)]++;
			for (i = 0; i < n; i++)
				assert_int_equal(seen[i], 1);
		}
	}
	assert_int_equal(qrt_pattern_latin(pts, 5, 0, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_latin(pts, 5, 65, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_nrooks(pts, 0, 1), QRT_EINVAL);
}

static void cmj_pattern(void **state)
{
	uint32_t dims[][2] = { { 1, 1 }, { 4, 4 }, { 3, 5 }, { 7, 1 }, { 16, 9 } };
	static double xy[2 * 144];
	static unsigned char fx[144], fy[144];
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(dims); a++) {
		uint32_t nx = dims[a][0], ny = dims[a][1], N = nx * ny, s;
		assert_int_equal(qrt_pattern_cmj(xy, nx, ny, 77), 0);
		memset(fx, 0, N);
		memset(fy, 0, N);
		for (s = 0; s < N; s++) {
			double p[2];
			/* jittered: sample s in coarse cell (s % nx, s / nx) */
			assert_true(in_stratum(xy[2 * s], s % nx, nx));
			assert_true(in_stratum(xy[2 * s + 1], s / nx, ny));
			/* N-rooks on the N x N fine grid */
			fx[stratum(xy[2 * s], N)]++;
			fy[stratum(xy[2 * s + 1], N)]++;
			assert_int_equal(qrt_cmj_sample(s, nx, ny, 77, p), 0);
			assert_true(p[0] == xy[2 * s] && p[1] == xy[2 * s + 1]);
		}
		for (s = 0; s < N; s++) {
			assert_int_equal(fx[s], 1);
			assert_int_equal(fy[s], 1);
		}
	}
	{
		double p[2];
		assert_int_equal(qrt_cmj_sample(16, 4, 4, 1, p), QRT_EINVAL);
	}
}

/* ---- Poisson-disk -------------------------------------------------------- */

static void mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
	uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
	uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
	uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
	*lo = (p00 & 0xffffffffu) | (mid << 32);
	*hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

/* Exactly D >= (r * 2^31)^2 for an integer D < 2^63? With rho = r 2^31 =
 * M 2^(e-53), rho^2 = M^2 / 2^k, k = 106 - 2e; D >= rho^2 iff D > floor or
 * D == floor with no remainder. */
static int at_least_r(uint64_t D, double r)
{
	int e;
	double f = frexp(r * 2147483648.0, &e);
	uint64_t M = (uint64_t)ldexp(f, 53), hi, lo, q;
	int k = 106 - 2 * e, rem;
	mul64(M, M, &hi, &lo);
	assert_true(k >= 44 && k < 128);
	if (k >= 64) {
		q = hi >> (k - 64);
		rem = lo != 0 || (k > 64 && (hi & ((UINT64_C(1) << (k - 64)) - 1)) != 0);
	} else {
		q = (lo >> k) | (hi << (64 - k));
		rem = (lo & ((UINT64_C(1) << k) - 1)) != 0;
		assert_true((hi >> k) == 0);
	}
	return D > q || (D == q && !rem);
}

static void check_min_distance(const double *xy, size_t n, double r, int torus)
{
	size_t a, b;
	for (a = 0; a < n; a++) {
		double xa = xy[2 * a] * 2147483648.0, ya = xy[2 * a + 1] * 2147483648.0;
		assert_true(xy[2 * a] >= 0.0 && xy[2 * a] < 1.0);
		assert_true(xy[2 * a + 1] >= 0.0 && xy[2 * a + 1] < 1.0);
		assert_true(xa == floor(xa) && ya == floor(ya));
		for (b = a + 1; b < n; b++) {
			int64_t dx = (int64_t)xa - (int64_t)(xy[2 * b] * 2147483648.0);
			int64_t dy = (int64_t)ya - (int64_t)(xy[2 * b + 1] * 2147483648.0);
			if (dx < 0)
				dx = -dx;
			if (dy < 0)
				dy = -dy;
			if (torus) {
				if (dx > (INT64_C(1) << 30))
					dx = (INT64_C(1) << 31) - dx;
				if (dy > (INT64_C(1) << 30))
					dy = (INT64_C(1) << 31) - dy;
			}
			if (!at_least_r((uint64_t)(dx * dx + dy * dy), r))
				print_error("pair %zu %zu too close\n", a, b);
			assert_true(at_least_r((uint64_t)(dx * dx + dy * dy), r));
		}
	}
}

static double *run_poisson(double r, int method, int torus, size_t cap, size_t n_init,
			   double *xy, size_t *n, uint64_t seed)
{
	qrt_poisson_params p;
	size_t bytes;
	void *scratch;
	p.radius = r;
	p.method = method;
	p.toroidal = torus;
	p.attempts = 0;
	p.seed = seed;
	assert_int_equal(qrt_poisson_scratch_size(&p, cap, &bytes), 0);
	scratch = malloc(bytes);
	assert_non_null(scratch);
	assert_int_equal(qrt_poisson(&p, xy, cap, n_init, n, scratch, bytes), 0);
	free(scratch);
	return xy;
}

static void poisson_min_distance(void **state)
{
	double rs[] = { 0.5, 0.3, 0.1, 0.05, 0.0317, 0.02, 1.0 / 64 };
	static double xy[2 * 20000], xy2[2 * 20000];
	size_t a;
	int method, torus;
	(void)state;
	for (a = 0; a < N_OF(rs); a++)
		for (method = 0; method < 3; method++)
			for (torus = 0; torus < 2; torus++) {
				size_t n, n2;
				run_poisson(rs[a], method, torus, 20000, 0, xy, &n, a + 1);
				assert_true(n >= 1);
				check_min_distance(xy, n, rs[a], torus);
				/* deterministic */
				run_poisson(rs[a], method, torus, 20000, 0, xy2, &n2, a + 1);
				assert_true(n2 == n);
				assert_memory_equal(xy, xy2, n * 2 * sizeof(double));
				/* cap respected, prefix property of darts */
				run_poisson(rs[a], method, torus, n > 3 ? n / 2 : 1, 0, xy2, &n2,
					    a + 1);
				assert_true(n2 == (n > 3 ? n / 2 : 1));
				if (method == QRT_POISSON_DART)
					assert_memory_equal(xy, xy2, n2 * 2 * sizeof(double));
			}
}

/* Caller points on the borders of the square (and of every power-of-two
 * grid): kept as given, the pattern grows around them, the wrap-around
 * distance counts on the torus. */
static void poisson_border_points(void **state)
{
	static double xy[2 * 4000];
	double init[] = { 0.0, 0.0, 0.5, 0.5, 0.25, 0.75, 1.0 - 0x1p-31, 0.25, 0.75, 0.0 };
	int method, torus;
	(void)state;
	for (method = 0; method < 3; method++)
		for (torus = 0; torus < 2; torus++) {
			size_t n;
			qrt_poisson_params p = { 0.05, 0, 0, 0, 5 };
			size_t bytes;
			void *scratch;
			memcpy(xy, init, sizeof init);
			run_poisson(0.05, method, torus, 4000, 4, xy, &n, 3);
			assert_memory_equal(xy, init, 8 * sizeof(double));
			check_min_distance(xy, n, 0.05, torus);
			/* (0, 0.25) and (1 - 2^-31, 0.25) are 2^-31 apart on the
			 * torus and almost 1 apart in the plane */
			p.method = method;
			p.toroidal = torus;
			assert_int_equal(qrt_poisson_scratch_size(&p, 4000, &bytes), 0);
			scratch = malloc(bytes);
			memcpy(xy, init, sizeof init);
			xy[2] = 0.0;
			xy[3] = 0.25; /* (0, 0.25) and (1 - 2^-31, 0.25) */
			xy[4] = 1.0 - 0x1p-31;
			xy[5] = 0.25;
			assert_int_equal(qrt_poisson(&p, xy, 4000, 3, &n, scratch, bytes),
					 torus ? QRT_EINVAL : 0);
			/* too close in the plane */
			xy[0] = 0.5;
			xy[1] = 0.5;
			xy[2] = 0.5 + 0x1p-31;
			xy[3] = 0.5;
			assert_int_equal(qrt_poisson(&p, xy, 4000, 2, &n, scratch, bytes),
					 QRT_EINVAL);
			/* not a multiple of 2^-31, or outside [0,1) */
			xy[0] = 0.1;
			assert_int_equal(qrt_poisson(&p, xy, 4000, 1, &n, scratch, bytes),
					 QRT_EINVAL);
			xy[0] = 1.0;
			assert_int_equal(qrt_poisson(&p, xy, 4000, 1, &n, scratch, bytes),
					 QRT_EINVAL);
			assert_int_equal(qrt_poisson(&p, xy, 4000, 0, &n, scratch, 16), QRT_ENOSPC);
			free(scratch);
		}
}

static void poisson_errors(void **state)
{
	qrt_poisson_params p = { -0.1, 0, 0, 0, 0 };
	size_t bytes;
	(void)state;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.radius = 0.0;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.radius = 0.0 / 0.0;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.radius = 0.51;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.radius = 0.1;
	p.method = 7;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.method = QRT_POISSON_BOUNDARY;
	p.attempts = 1025;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), QRT_EINVAL);
	p.attempts = 1024;
	assert_int_equal(qrt_poisson_scratch_size(&p, 10, &bytes), 0);
}

/* Caller points exactly r apart (a 3-4-5 triangle, r = 5 * 2^-11) are
 * accepted, one 2^-31 step closer they are not, for every method. */
static void poisson_exact_radius(void **state)
{
	static double xy[2 * 3000];
	int method, torus;
	(void)state;
	for (method = 0; method < 3; method++)
		for (torus = 0; torus < 2; torus++) {
			qrt_poisson_params p = { 5 * 0x1p-11, 0, 0, 0, 9 };
			size_t n, bytes;
			void *scratch;
			p.method = method;
			p.toroidal = torus;
			assert_int_equal(qrt_poisson_scratch_size(&p, 3000, &bytes), 0);
			scratch = malloc(bytes);
			assert_non_null(scratch);
			xy[0] = 0.25;
			xy[1] = 0.25;
			xy[2] = 0.25 + 3 * 0x1p-11;
			xy[3] = 0.25 + 4 * 0x1p-11;
			assert_int_equal(qrt_poisson(&p, xy, 3000, 2, &n, scratch, bytes), 0);
			assert_true(xy[2] == 0.25 + 3 * 0x1p-11 && xy[3] == 0.25 + 4 * 0x1p-11);
			check_min_distance(xy, n, p.radius, torus);
			xy[0] = 0.25;
			xy[1] = 0.25;
			xy[2] = 0.25 + 3 * 0x1p-11;
			xy[3] = 0.25 + 4 * 0x1p-11 - 0x1p-31;
			assert_int_equal(qrt_poisson(&p, xy, 3000, 2, &n, scratch, bytes),
					 QRT_EINVAL);
			free(scratch);
		}
}

/* The boundary method against tests/vectors/poisson_vectors.py (big-integer
 * MWC, brute-force acceptance): every coordinate, every count. */
static void poisson_boundary_kat(void **state)
{
	static double xy[2 * 1000];
	size_t c, i;
	(void)state;
	for (c = 0; c < N_OF(poisson_kat); c++) {
		const struct poisson_kat *K = &poisson_kat[c];
		qrt_poisson_params p;
		size_t n, bytes;
		void *scratch;
		p.radius = K->r;
		p.method = QRT_POISSON_BOUNDARY;
		p.toroidal = K->torus;
		p.attempts = K->k;
		p.seed = K->seed;
		assert_int_equal(qrt_poisson_scratch_size(&p, K->cap, &bytes), 0);
		scratch = malloc(bytes);
		assert_non_null(scratch);
		assert_int_equal(qrt_poisson(&p, xy, K->cap, 0, &n, scratch, bytes), 0);
		free(scratch);
		assert_int_equal(n, K->n);
		for (i = 0; i < 2 * n; i++)
			assert_true(xy[i] == (double)K->xy[i] * 0x1p-31);
	}
}

/* Squared distance in 2^-31 units between points a and b (wrapped). */
static uint64_t pair_d2(const double *xy, size_t a, size_t b, int torus)
{
	int64_t dx = (int64_t)(xy[2 * a] * 2147483648.0) - (int64_t)(xy[2 * b] * 2147483648.0);
	int64_t dy = (int64_t)(xy[2 * a + 1] * 2147483648.0) -
		     (int64_t)(xy[2 * b + 1] * 2147483648.0);
	if (dx < 0)
		dx = -dx;
	if (dy < 0)
		dy = -dy;
	if (torus) {
		if (dx > (INT64_C(1) << 30))
			dx = (INT64_C(1) << 31) - dx;
		if (dy > (INT64_C(1) << 30))
			dy = (INT64_C(1) << 31) - dy;
	}
	return (uint64_t)(dx * dx + dy * dy);
}

/*
 * The boundary method's structure, checked by brute force: every point after
 * the first was offered by an earlier one from just outside its disk, so
 * some earlier point lies at a distance in [r, r (1 + 2^-10)]; and k
 * directions per point fill the square far above what Bridson's k = 30
 * reaches (0.62 n r^2), for any k in 12..1024 and on the torus.
 */
static void poisson_boundary_structure(void **state)
{
	static double xy[2 * 6000];
	double rs[] = { 0.03, 1.0 / 64 };
	uint32_t ks[] = { 0, 12, 1024, 3 };
	size_t a, t, i, j;
	int torus;
	(void)state;
	for (a = 0; a < N_OF(rs); a++)
		for (t = 0; t < N_OF(ks); t++)
			for (torus = 0; torus < 2; torus++) {
				qrt_poisson_params p;
				size_t n, bytes;
				void *scratch;
				double lo = rs[a] * 2147483648.0, hi = lo * (1.0 + 0x1p-10);
				p.radius = rs[a];
				p.method = QRT_POISSON_BOUNDARY;
				p.toroidal = torus;
				p.attempts = ks[t];
				p.seed = 11 + a;
				assert_int_equal(qrt_poisson_scratch_size(&p, 6000, &bytes), 0);
				scratch = malloc(bytes);
				assert_non_null(scratch);
				assert_int_equal(qrt_poisson(&p, xy, 6000, 0, &n, scratch, bytes), 0);
				free(scratch);
				assert_true(n < 6000);
				check_min_distance(xy, n, rs[a], torus);
				if (ks[t] != 3)
					assert_true((double)n * rs[a] * rs[a] > 0.8);
				else
					assert_true(n > 1);
				for (i = 1; i < n; i++) {
					int found = 0;
					for (j = 0; j < i && !found; j++) {
						double d = sqrt((double)pair_d2(xy, i, j, torus));
						found = d >= lo && d <= hi;
					}
					assert_true(found);
				}
			}
}

/* ---- best candidate ------------------------------------------------------ */

static uint64_t sq(uint32_t a, uint32_t b, int torus)
{
	uint64_t d = a > b ? a - b : b - a;
	if (torus && d > (UINT64_C(1) << 30))
		d = (UINT64_C(1) << 31) - d;
	return d * d;
}

/* The same candidates from the same generator, nearest neighbour by
 * brute force over all earlier points. */
static void bestcandidate_matches_brute_force(void **state)
{
	enum { N = 700 };
	static double xy[2 * N];
	static uint32_t X[N], Y[N];
	int torus;
	(void)state;
	for (torus = 0; torus < 2; torus++) {
		size_t bytes = qrt_bestcandidate_scratch_size(N), i;
		void *scratch = malloc(bytes);
		qrt_mwc g;
		assert_int_equal(qrt_bestcandidate(xy, N, 6, torus, 11, scratch, bytes), 0);
		free(scratch);
		qrt_mwc_seed64(&g, 11);
		for (i = 0; i < N; i++) {
			uint32_t c, bx = 0, by = 0;
			uint64_t bd = 0;
			for (c = 0; c < (i ? 6u : 1u); c++) {
				uint32_t x = qrt_mwc_next(&g) >> 1, y = qrt_mwc_next(&g) >> 1;
				uint64_t D = UINT64_MAX;
				size_t q;
				for (q = 0; q < i; q++) {
					uint64_t d = sq(x, X[q], torus) + sq(y, Y[q], torus);
					if (d < D)
						D = d;
				}
				if (!i)
					D = 0;
				if (c == 0 || D > bd) {
					bd = D;
					bx = x;
					by = y;
				}
			}
			X[i] = bx;
			Y[i] = by;
			assert_true(xy[2 * i] == bx * 0x1p-31 && xy[2 * i + 1] == by * 0x1p-31);
		}
	}
	assert_int_equal(qrt_bestcandidate(xy, 10, 3, 0, 1, NULL, 0), QRT_ENOSPC);
	assert_int_equal(qrt_bestcandidate(xy, 0, 3, 0, 1, NULL, 0), QRT_EINVAL);
	{
		double one[2];
		char s[64];
		assert_true(qrt_bestcandidate_scratch_size(1) <= sizeof s);
		assert_int_equal(qrt_bestcandidate(one, 1, 3, 0, 1, s, sizeof s), 0);
		assert_true(one[0] >= 0.0 && one[0] < 1.0);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(random_pattern),
		cmocka_unit_test(cell_borders),
		cmocka_unit_test(jitter_pattern),
		cmocka_unit_test(nrooks_and_latin),
		cmocka_unit_test(cmj_pattern),
		cmocka_unit_test(poisson_min_distance),
		cmocka_unit_test(poisson_border_points),
		cmocka_unit_test(poisson_errors),
		cmocka_unit_test(poisson_boundary_structure),
		cmocka_unit_test(poisson_exact_radius),
		cmocka_unit_test(poisson_boundary_kat),
		cmocka_unit_test(bestcandidate_matches_brute_force),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
