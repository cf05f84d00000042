/* SPDX-License-Identifier: MIT */
/* Per-pixel sample sets for the experiments; see scenes/pixel_samples.h. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "qrt/radical.h"
#include "scenes/pixel_samples.h"

/* Salts that keep a pixel's streams apart: the points, the shifts or
 * scramble seeds, and the extra uniform coordinates. */
#define SALT_RAND UINT64_C(0x6a09e667f3bcc909)
#define SALT_FILL UINT64_C(0x5bd1e9955bd1e995)
#define SALT_TIME UINT64_C(0x3c6ef372fe94f82b)

static uint64_t mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

uint64_t pixel_seed(uint64_t seed, uint32_t px, uint32_t py)
{
	return mix64(seed ^ (((uint64_t)py << 32) | px));
}

size_t pixel_sampler_scratch_size(const pixel_tech *t, uint32_t spp)
{
	size_t b = 0;
	if (t->kind == TECH_POISSON || t->kind == TECH_POISSON_TORUS) {
		qrt_poisson_params p;
		memset(&p, 0, sizeof p);
		p.radius = PIXEL_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		p.method = QRT_POISSON_DART;
		if (qrt_poisson_scratch_size(&p, spp, &b) != 0)
			return 0;
	} else if (t->kind == TECH_BESTCAND) {
		b = qrt_bestcandidate_scratch_size(spp);
	}
	return b;
}

/* TECH_SAMPLER: the plan "pixel:2" (+ "time:1" for 3 dimensions) in the
 * technique, or with time_apart the time alone in an independent sampler. */
static int sampler_init(pixel_sampler *S, const pixel_tech *t, unsigned dims, uint32_t spp,
			uint64_t seed)
{
	qrt_plan plan;
	qrt_sampler_params p;
	size_t need = 0;
	int r;
	if (dims > 3 || qrt_technique_name(t->technique) == NULL)
		return QRT_EINVAL;
	r = qrt_technique_check_spp(t->technique, spp);
	if (r != 0)
		return r;
	qrt_plan_init(&plan);
	S->e_pixel = qrt_plan_add(&plan, "pixel", 2);
	S->e_time = S->e_time_apart = -1;
	if (dims == 3 && !t->time_apart)
		S->e_time = qrt_plan_add(&plan, "time", 1);
	if (S->e_pixel < 0 || (dims == 3 && !t->time_apart && S->e_time < 0))
		return QRT_EINVAL;
	memset(&p, 0, sizeof p);
	p.technique = t->technique;
	p.spp = spp;
	p.seed = seed;
	r = qrt_sampler_scratch_size(&plan, &p, &need);
	if (r != 0)
		return r;
	if (need > sizeof S->store)
		return QRT_ENOSPC;
	r = qrt_sampler_init(&S->main, &plan, &p, need ? S->store : NULL, need);
	if (r != 0 || dims < 3 || !t->time_apart)
		return r;
	qrt_plan_init(&plan);
	S->e_time_apart = qrt_plan_add(&plan, "time", 1);
	p.technique = QRT_TECH_INDEPENDENT;
	p.seed = seed ^ SALT_TIME;
	return S->e_time_apart < 0 ? QRT_EINVAL : qrt_sampler_init(&S->time, &plan, &p, NULL, 0);
}

static int sampler_pixel(const pixel_sampler *S, uint32_t px, uint32_t py, double *out)
{
	uint32_t s;
	for (s = 0; s < S->spp; s++) {
		qrt_sample st;
		double *p = out + (size_t)s * S->dims;
		int r = qrt_sampler_start(&S->main, &st, px, py, s);
		if (r == 0)
			r = qrt_sampler_get2d(&st, S->e_pixel, p);
		if (r != 0)
			return r;
		if (S->e_time >= 0) {
			p[2] = qrt_sampler_get1d(&st, S->e_time);
		} else if (S->e_time_apart >= 0) {
			r = qrt_sampler_start(&S->time, &st, px, py, s);
			if (r != 0)
				return r;
			p[2] = qrt_sampler_get1d(&st, S->e_time_apart);
		}
	}
	return 0;
}

static int is_lib_map(int map)
{
	return map >= 0 && map < QRT_MAP_COUNT;
}

int pixel_sampler_init(pixel_sampler *S, const pixel_tech *t, unsigned dims, uint32_t spp,
		       uint64_t seed, const double *table, void *scratch, size_t scratch_bytes)
{
	uint32_t g = 0, i;
	unsigned m = 0;
	int r;
	if (!S || !t || dims < 2 || dims > PIXEL_MAX_DIMS || spp == 0 || spp > PIXEL_MAX_SPP)
		return QRT_EINVAL;
	memset(S, 0, sizeof *S);
	while ((g + 1) * (g + 1) <= spp)
		g++;
	while ((UINT32_C(1) << (m + 1)) <= spp)
		m++;
	S->tech = t;
	S->dims = dims;
	S->spp = spp;
	S->grid = g;
	S->log2spp = m;
	S->seed = seed;
	S->scratch = scratch;
	S->scratch_bytes = scratch_bytes;
	if (t->kind == TECH_QS && g * g != spp)
		return QRT_EINVAL;
	if (t->kind == TECH_SAMPLER && t->rand != RAND_FIXED)
		return QRT_EINVAL; /* the sampler randomizes as its technique does */
	if (t->rand == RAND_CENTRED && t->kind != TECH_HAMMERSLEY)
		return QRT_EINVAL;
	if (t->rand == RAND_OWEN && t->kind != TECH_HAMMERSLEY && t->kind != TECH_QS)
		return QRT_EINVAL; /* an Owen scramble of a table is not defined */
	if (t->rand == RAND_SYMMETRY && t->kind != TECH_TABLE)
		return QRT_EINVAL;
	if (t->rand < RAND_FIXED || t->rand > RAND_SYMMETRY)
		return QRT_EINVAL;
	if (pixel_sampler_scratch_size(t, spp) > scratch_bytes)
		return QRT_ENOSPC;
	switch (t->kind) {
	case TECH_SAMPLER:
		return sampler_init(S, t, dims, spp, seed);
	case TECH_POISSON:
	case TECH_POISSON_TORUS:
		S->pp.radius = PIXEL_POISSON_FRACTION * sqrt(2.0 / (sqrt(3.0) * (double)spp));
		S->pp.method = QRT_POISSON_DART;
		S->pp.toroidal = t->kind == TECH_POISSON_TORUS;
		S->pp.attempts = 0;
		break;
	case TECH_HAMMERSLEY:
		if (t->rand == RAND_OWEN && (UINT32_C(1) << m) != spp)
			return QRT_EINVAL; /* i/N is a radical inverse only for N = 2^m */
		for (i = 0; i < spp; i++) {
			r = qrt_hammersley(i, spp, dims, QRT_SCRAMBLE_NONE, 0, S->store + i * dims);
			if (r != 0)
				return r;
			if (t->rand == RAND_CENTRED) {
				S->store[i * dims] += 0.5 / spp;
				if ((spp & (spp - 1)) == 0)
					S->store[i * dims + 1] += 0.5 / spp;
			}
		}
		break;
	case TECH_TABLE:
		if (!table)
			return QRT_EINVAL;
		for (i = 0; i < 2 * spp; i++)
			if (!(table[i] >= 0.0 && table[i] < 1.0))
				return QRT_EINVAL; /* the pixel is [0,1)^2 */
		S->table = table;
		break;
	case TECH_QS:
		if (is_lib_map(t->map)) {
			r = qrt_qs_init(&S->qs, t->map, spp, dims,
					t->rand == RAND_OWEN ? QRT_SCRAMBLE_OWEN : QRT_SCRAMBLE_NONE,
					seed);
			if (r != 0)
				return r;
		} else if (t->map != MAP_ROWMAJOR && t->map != MAP_SHUFFLED) {
			return QRT_EINVAL;
		}
		break;
	default:
		break;
	}
	return 0;
}

/* v + u reduced into [0, 1): v, u in [0, 1), so v + u - 1 is exact. */
static double wrap(double v, double u)
{
	double w = v + u;
	return w >= 1.0 ? w - 1.0 : w;
}

/* 1 - v for v in [0, 1), kept below 1 (v = 0 would give 1.0). */
static double flip(double v)
{
	double w = 1.0 - v;
	return w < 1.0 ? w : QRT_ONE_MINUS_EPS;
}

/* Symmetry sym (0..7) of the unit square applied to the point p. */
static void square_symmetry(uint32_t sym, double *p)
{
	double x = p[0], y = p[1];
	if (sym & 1) {
		double t = x;
		x = y;
		y = t;
	}
	if (sym & 2)
		x = flip(x);
	if (sym & 4)
		y = flip(y);
	p[0] = x;
	p[1] = y;
}

/* Fills dimensions from..dims-1 of every sample with uniform random numbers. */
static void fill_random(const pixel_sampler *S, uint64_t ps, unsigned from, double *out)
{
	qrt_mwc g;
	uint32_t s;
	unsigned d;
	if (from >= S->dims)
		return;
	qrt_mwc_seed64(&g, ps ^ SALT_FILL);
	for (s = 0; s < S->spp; s++)
		for (d = from; d < S->dims; d++)
			out[s * S->dims + d] = qrt_mwc_double(&g);
}

/* Adds one random toroidal shift per dimension, dimensions from..dims-1. */
static void shift_dims(const pixel_sampler *S, uint64_t ps, unsigned from, double *out)
{
	double u[PIXEL_MAX_DIMS];
	qrt_mwc g;
	uint32_t s;
	unsigned d;
	qrt_mwc_seed64(&g, ps ^ SALT_RAND);
	for (d = 0; d < S->dims; d++)
		u[d] = qrt_mwc_double(&g);
	for (s = 0; s < S->spp; s++)
		for (d = from; d < S->dims; d++)
			out[s * S->dims + d] = wrap(out[s * S->dims + d], u[d]);
}

/* The seed of dimension d's Owen scramble in the pixel with seed ps. */
static uint64_t owen_seed(uint64_t ps, unsigned d)
{
	return mix64(ps ^ SALT_RAND ^ ((uint64_t)(d + 1) << 56));
}

/* Spreads n packed 2D points xy[] into out[s*dims + 0..1]. */
static void spread_xy(const pixel_sampler *S, const double *xy, double *out)
{
	uint32_t s;
	if (S->dims == 2) {
		memmove(out, xy, sizeof(double) * 2 * S->spp);
		return;
	}
	for (s = S->spp; s-- > 0;) {
		double x = xy[2 * s], y = xy[2 * s + 1];
		out[s * S->dims] = x;
		out[s * S->dims + 1] = y;
	}
}

static int hammersley_pixel(const pixel_sampler *S, uint64_t ps, double *out)
{
	uint32_t s;
	unsigned d;
	if (S->tech->rand != RAND_OWEN) {
		memcpy(out, S->store, sizeof(double) * S->spp * S->dims);
		if (S->tech->rand == RAND_SHIFT)
			shift_dims(S, ps, 0, out);
		return 0;
	}
	/* Owen: coordinate 0 is i/N = phi_2(bitrev_m(i)), scrambled like any
	 * base-2 radical inverse (all 64 digits, so the points also move
	 * inside their strata); coordinate d >= 1 is phi_{p_{d-1}}(i). */
	for (s = 0; s < S->spp; s++) {
		uint64_t j = S->log2spp ? qrt_bitrev64(s) >> (64 - S->log2spp) : 0;
		out[s * S->dims] = qrt_radical_inverse_scrambled(0, j, QRT_SCRAMBLE_OWEN,
								 owen_seed(ps, 0));
		for (d = 1; d < S->dims; d++)
			out[s * S->dims + d] = qrt_radical_inverse_scrambled(
				d - 1, s, QRT_SCRAMBLE_OWEN, owen_seed(ps, d));
	}
	return 0;
}

/* The quasi-spectral controls: row-major or shuffled cells, jittered, with
 * dimensions >= 2 the radical inverses of s as in qrt_qs_point(). */
static int qs_control_pixel(const pixel_sampler *S, uint64_t ps, double *out)
{
	uint32_t cell[PIXEL_MAX_SPP], s, g = S->grid;
	qrt_mwc rng;
	unsigned d;
	int r;
	qrt_mwc_seed64(&rng, ps);
	for (s = 0; s < S->spp; s++)
		cell[s] = s;
	if (S->tech->map == MAP_SHUFFLED)
		for (s = S->spp; s > 1; s--) {
			uint32_t k, tmp;
			r = qrt_mwc_bounded(&rng, s, &k);
			if (r != 0)
				return r;
			tmp = cell[s - 1];
			cell[s - 1] = cell[k];
			cell[k] = tmp;
		}
	for (s = 0; s < S->spp; s++) {
		double *p = out + s * S->dims;
		uint32_t u = qrt_mwc_u32(&rng), v = qrt_mwc_u32(&rng);
		r = qrt_cell_point(cell[s] % g, cell[s] / g, g, g, u, v, p);
		if (r != 0)
			return r;
		for (d = 2; d < S->dims; d++)
			p[d] = S->tech->rand == RAND_OWEN
				       ? qrt_radical_inverse_scrambled(d - 2, s, QRT_SCRAMBLE_OWEN,
								       owen_seed(ps, d))
				       : qrt_radical_inverse(d - 2, s);
	}
	return 0;
}

int pixel_sampler_fill(pixel_sampler *S, uint32_t px, uint32_t py, double *out)
{
	uint64_t ps = pixel_seed(S->seed, px, py);
	int r = 0;
	uint32_t s;
	/* 2D patterns are generated packed into out[] (room: spp*dims >= 2*spp)
	 * and spread from the back so nothing is overwritten early */
	switch (S->tech->kind) {
	case TECH_SAMPLER:
		return sampler_pixel(S, px, py, out);
	case TECH_BESTCAND:
		r = qrt_bestcandidate(out, S->spp, 0, 0, ps, S->scratch, S->scratch_bytes);
		break;
	case TECH_POISSON:
	case TECH_POISSON_TORUS: {
		size_t n = 0;
		int tries;
		for (tries = 0; tries < PIXEL_POISSON_TRIES; tries++) {
			S->pp.seed = ps + (uint64_t)tries * UINT64_C(0x9e3779b97f4a7c15);
			r = qrt_poisson(&S->pp, out, S->spp, 0, &n, S->scratch, S->scratch_bytes);
			if (r != 0 || n == S->spp)
				break;
			S->poisson_retries++;
		}
		if (r == 0 && n != S->spp)
			r = QRT_ETIMEDOUT;
		break;
	}
	case TECH_HAMMERSLEY:
		return hammersley_pixel(S, ps, out);
	case TECH_TABLE:
		memcpy(out, S->table, sizeof(double) * 2 * S->spp);
		if (S->tech->rand == RAND_SHIFT) {
			qrt_mwc g;
			double u, v;
			qrt_mwc_seed64(&g, ps ^ SALT_RAND);
			u = qrt_mwc_double(&g);
			v = qrt_mwc_double(&g);
			for (s = 0; s < S->spp; s++) {
				out[2 * s] = wrap(out[2 * s], u);
				out[2 * s + 1] = wrap(out[2 * s + 1], v);
			}
		} else if (S->tech->rand == RAND_SYMMETRY) {
			qrt_mwc g;
			uint32_t sym;
			qrt_mwc_seed64(&g, ps ^ SALT_RAND);
			sym = qrt_mwc_u32(&g) >> 29; /* 0..7 */
			for (s = 0; s < S->spp; s++)
				square_symmetry(sym, out + 2 * s);
		}
		break;
	case TECH_QS:
		if (!is_lib_map(S->tech->map))
			r = qs_control_pixel(S, ps, out);
		else
			for (s = 0; s < S->spp && r == 0; s++)
				r = qrt_qs_point(&S->qs, px, py, s, out + s * S->dims);
		if (r == 0 && S->tech->rand == RAND_SHIFT)
			shift_dims(S, ps, 2, out);
		return r;
	default:
		return QRT_EINVAL;
	}
	if (r != 0)
		return r;
	spread_xy(S, out, out);
	fill_random(S, ps, 2, out);
	return 0;
}
