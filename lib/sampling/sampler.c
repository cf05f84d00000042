/* SPDX-License-Identifier: MIT */
/* The renderer sampler: see qrt/sampler.h. Techniques with per-seed tables
 * (halton, pmj02) are in sampler_tables.c. */
#include "qrt/sampler.h"
#include "qrt/mwc.h"
#include "qrt/optimized.h"
#include "qrt/radical.h"
#include "qrt/spatial.h"
#include "qrti_sampler.h"

static const char *const names[QRT_TECH_COUNT] = {
	"independent", "stratified", "halton", "sobol", "pmj02", "cmj",
	"qs-hilbert", "qs-morton", "qs-gray", "qs-xor", "optimized",
};

const char *qrt_technique_name(int t)
{
	return t >= 0 && t < QRT_TECH_COUNT ? names[t] : NULL;
}

int qrt_technique_from_name(const char *name)
{
	int t;
	if (!name)
		return QRT_EINVAL;
	for (t = 0; t < QRT_TECH_COUNT; t++) {
		const char *a = names[t], *b = name;
		while (*a && *a == *b) {
			a++;
			b++;
		}
		if (*a == '\0' && *b == '\0')
			return t;
	}
	return QRT_EINVAL;
}

int qrt_technique_padded(int t)
{
	if (t < 0 || t >= QRT_TECH_COUNT)
		return QRT_EINVAL;
	return !(t == QRT_TECH_HALTON || (t >= QRT_TECH_QS_HILBERT && t <= QRT_TECH_QS_XOR));
}

static int is_qs(int t)
{
	return t >= QRT_TECH_QS_HILBERT && t <= QRT_TECH_QS_XOR;
}

static unsigned log2_ceil64(uint64_t n)
{
	unsigned m = 0;
	while (m < 64 && (UINT64_C(1) << m) < n)
		m++;
	return m;
}

int qrt_technique_check_spp(int t, uint64_t spp)
{
	if (t < 0 || t >= QRT_TECH_COUNT || spp == 0)
		return QRT_EINVAL;
	if (spp > QRT_SAMPLER_MAX_SPP)
		return QRT_ERANGE;
	if (t == QRT_TECH_PMJ02 && spp > QRT_SAMPLER_PMJ02_MAX_SPP)
		return QRT_ERANGE;
	if (is_qs(t)) {
		unsigned m = log2_ceil64(spp);
		if ((spp & (spp - 1)) != 0 || (m & 1) != 0)
			return QRT_ERANGE; /* not a power of 4 */
	}
	if (t == QRT_TECH_OPTIMIZED) {
		const double *pts;
		if (spp > 0xffffffffu || qrt_optimized_pattern((size_t)spp, &pts, NULL) != 0)
			return QRT_ERANGE;
	}
	return QRT_OK;
}

/* ---- keys ------------------------------------------------------------------- */

/* FNV-1a over the name, then mixed: an effect's identity in the padded
 * techniques, so its values follow its name and not its plan position. */
static uint64_t name_hash(const char *s)
{
	uint64_t h = UINT64_C(0xcbf29ce484222325);
	while (*s) {
		h ^= (unsigned char)*s++;
		h *= UINT64_C(0x100000001b3);
	}
	return qrti_splitmix64_mix(h);
}

static const uint64_t golden = UINT64_C(0x9e3779b97f4a7c15);

/* The key of (pixel, effect) for the padded techniques. */
static inline uint64_t pe_key(const qrt_sample *st, int e)
{
	return qrti_splitmix64_mix(st->pkey ^ st->s->ekey[e]);
}

/* Output k of the SplitMix64 stream with state `key` (k >= 1). */
static inline uint64_t stream(uint64_t key, uint64_t k)
{
	return qrti_splitmix64_mix(key + k * golden);
}

/* ---- init ----------------------------------------------------------------------- */

/* The 2D grid of the stratified techniques: nx the largest divisor of spp
 * with nx^2 <= spp, ny = spp / nx. */
static void grid(qrt_sampler *s)
{
	uint64_t n = s->spp, nx;
	unsigned m = s->log2spp;
	if ((n & (n - 1)) == 0) {
		s->log2nx = m / 2;
		s->log2ny = m - m / 2;
		s->nx = (uint32_t)(UINT64_C(1) << s->log2nx);
		s->ny = (uint32_t)(n >> s->log2nx);
	} else {
		nx = 1;
		while ((nx + 1) * (nx + 1) <= n)
			nx++;
		while (n % nx)
			nx--;
		s->nx = (uint32_t)nx;
		s->ny = (uint32_t)(n / nx);
		s->log2nx = log2_ceil64(s->nx);
		s->log2ny = log2_ceil64(s->ny);
	}
	s->recip = qrti_fastdiv_m(s->nx);
}

int qrti_sampler_tables_scratch(const qrt_sampler *s, size_t *bytes);
int qrti_sampler_tables_init(qrt_sampler *s, void *scratch, size_t bytes);

/* Checks the arguments and fills everything but the tables. */
static int setup(qrt_sampler *s, const qrt_plan *plan, const qrt_sampler_params *p)
{
	unsigned i, pixel_dims = 0;
	int rc, t;
	if (!s || !plan || !p || plan->count > QRT_PLAN_MAX_EFFECTS)
		return QRT_EINVAL;
	t = p->technique;
	if ((rc = qrt_technique_check_spp(t, p->spp)) != 0)
		return rc;
	if (plan->dims > QRT_PLAN_MAX_DIMS)
		return QRT_EINVAL;
	s->plan = *plan;
	s->technique = t;
	s->spp = p->spp;
	s->seed = p->seed;
	s->frame = p->frame;
	s->key = qrti_hash2(p->seed, ((uint64_t)p->frame << 8) ^ UINT64_C(0x5a3b1e0f00));
	s->log2spp = log2_ceil64(p->spp);
	s->table = NULL;
	s->pixel = qrt_plan_find(plan, "pixel");
	if (s->pixel < 0)
		s->pixel = -1;
	grid(s);
	for (i = 0; i < QRT_PLAN_MAX_DIMS; i++)
		s->eaux[i] = 0;
	for (i = 0; i < QRT_PLAN_MAX_EFFECTS; i++)
		s->ekey[i] = 0;
	for (i = 0; i < plan->count; i++) {
		const struct qrt_plan_effect *e = &plan->effect[i];
		uint64_t k = qrti_hash2(s->key, name_hash(e->name));
		s->ekey[i] = k;
		if (t == QRT_TECH_SOBOL) {
			/* the value scrambles of x and y (the same in every pixel,
			 * so neighbouring pixels keep forming one net) */
			uint64_t v = stream(k, 1);
			s->eaux[e->dim] = (uint32_t)v;
			if (e->size == 2)
				s->eaux[e->dim + 1] = (uint32_t)(v >> 32);
		}
	}
	if (is_qs(t) || t == QRT_TECH_HALTON) {
		/* dimension d gets prime base index eaux[d]: qs skips the pixel
		 * effect, which is the map's jittered cell */
		int px = s->pixel;
		if (is_qs(t) && px >= 0)
			pixel_dims = 2;
		if (plan->dims - pixel_dims > QRT_RADICAL_NPRIMES)
			return QRT_EINVAL;
		for (i = 0; i < plan->count; i++) {
			const struct qrt_plan_effect *e = &plan->effect[i];
			unsigned k, first = e->dim;
			if (is_qs(t) && (int)i == px)
				continue;
			/* pixel comes first in plan order, so the other dims
			 * start right after it */
			for (k = 0; k < e->size; k++)
				s->eaux[first + k] = first + k - pixel_dims;
		}
	}
	if (t == QRT_TECH_OPTIMIZED) {
		const double *pts;
		if (qrt_optimized_pattern((size_t)p->spp, &pts, NULL) != 0)
			return QRT_ERANGE;
		s->table = pts;
	}
	return QRT_OK;
}

int qrt_sampler_scratch_size(const qrt_plan *plan, const qrt_sampler_params *p,
			     size_t *bytes)
{
	qrt_sampler s;
	int rc;
	if (!bytes)
		return QRT_EINVAL;
	*bytes = 0;
	if ((rc = setup(&s, plan, p)) != 0)
		return rc;
	if (s.technique == QRT_TECH_HALTON || s.technique == QRT_TECH_PMJ02)
		return qrti_sampler_tables_scratch(&s, bytes);
	return QRT_OK;
}

int qrt_sampler_init(qrt_sampler *s, const qrt_plan *plan, const qrt_sampler_params *p,
		     void *scratch, size_t scratch_bytes)
{
	int rc;
	if ((rc = setup(s, plan, p)) != 0)
		return rc;
	if (s->technique == QRT_TECH_HALTON || s->technique == QRT_TECH_PMJ02) {
		size_t need;
		if ((rc = qrti_sampler_tables_scratch(s, &need)) != 0)
			return rc;
		if (!scratch || scratch_bytes < need)
			return QRT_ENOSPC;
		return qrti_sampler_tables_init(s, scratch, scratch_bytes);
	}
	return QRT_OK;
}

const qrt_plan *qrt_sampler_plan(const qrt_sampler *s)
{
	return s ? &s->plan : NULL;
}

/* ---- start ------------------------------------------------------------------------ */

void qrti_halton_start(const qrt_sampler *s, qrt_sample *st);

int qrt_sampler_start(const qrt_sampler *s, qrt_sample *st, uint32_t x, uint32_t y,
		      uint32_t index)
{
	if (!s || !st)
		return QRT_EINVAL;
	if ((uint64_t)index >= s->spp)
		return QRT_ERANGE;
	st->s = s;
	st->x = x;
	st->y = y;
	st->index = index;
	st->pkey = qrti_hash2(s->key, ((uint64_t)y << 32) | x);
	st->a = st->b = 0;
	switch (s->technique) {
	case QRT_TECH_INDEPENDENT:
		st->a = qrti_hash2(st->pkey, index);
		break;
	case QRT_TECH_SOBOL: {
		/* G = Morton(x, y) * 2^L + i over the whole 2^32 x 2^32 plane:
		 * a = its low 32 bits, reversed (the scramble works on the
		 * reversed word); b = a hash of the bits above, which key the
		 * flips of the low bits */
		uint64_t M = (qrti_spread32(x) << 1) | qrti_spread32(y);
		unsigned L = s->log2spp;
		uint32_t lo = L >= 32 ? index : (uint32_t)(M << L) | index;
		uint64_t hi = L >= 32 ? M : M >> (32 - L);
		st->a = qrti_bitrev32(lo);
		st->b = qrti_splitmix64_mix(hi ^ s->key);
		break;
	}
	case QRT_TECH_HALTON:
		qrti_halton_start(s, st);
		break;
	default:
		break;
	}
	return QRT_OK;
}

/* ---- get ---------------------------------------------------------------------------- */

static void get_independent(const qrt_sample *st, int e, uint32_t out[2])
{
	qrt_mwc g;
	qrt_mwc_seed64(&g, st->a ^ st->s->ekey[e]);
	out[0] = qrt_mwc_next(&g);
	out[1] = qrt_mwc_next(&g);
}

/* A 1D effect in spp shuffled strata, jittered (stratified, cmj,
 * optimized, pmj02 fall back to it only for 1D effects). */
static uint32_t strat1(const qrt_sample *st, uint64_t pe)
{
	const qrt_sampler *s = st->s;
	uint32_t j = qrti_permute32(st->index, s->spp, s->log2spp, pe);
	return qrti_stratum32(j, s->spp, s->log2spp, (uint32_t)stream(pe, 1 + (uint64_t)st->index));
}

/* The row of cell c of the nx x ny grid: c / nx, by a shift when nx is a
 * power of two. */
static inline uint32_t split_cell(const qrt_sampler *s, uint32_t c)
{
	if ((s->nx & (s->nx - 1)) == 0)
		return c >> s->log2nx;
	return qrti_fastdiv(c, s->recip);
}

static void get_stratified(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	uint64_t pe = pe_key(st, e), h;
	uint32_t c, cx, cy;
	if (s->plan.effect[e].size == 1) {
		out[0] = strat1(st, pe);
		return;
	}
	c = qrti_permute32(st->index, s->spp, s->log2spp, pe);
	cy = split_cell(s, c);
	cx = c - cy * s->nx;
	h = stream(pe, 1 + (uint64_t)st->index);
	out[0] = qrti_stratum32(cx, s->nx, s->log2nx, (uint32_t)h);
	out[1] = qrti_stratum32(cy, s->ny, s->log2ny, (uint32_t)(h >> 32));
}

static void get_cmj(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	uint64_t pe, h;
	uint32_t c, col, row, sx, sy;
	pe = pe_key(st, e);
	if (s->plan.effect[e].size == 1) {
		out[0] = strat1(st, pe);
		return;
	}
	/* Kensler's CMJ (Pixar TM 13-01): sample c in column c % nx, row
	 * c / nx; the fine column inside the coarse one is the row's shuffle
	 * (shared by every column), the fine row the column's. */
	c = qrti_permute32(st->index, s->spp, s->log2spp, pe);
	row = split_cell(s, c);
	col = c - row * s->nx;
	h = stream(pe, 1);
	sx = qrti_permute32(col, s->nx, s->log2nx, h);
	sy = qrti_permute32(row, s->ny, s->log2ny, (h >> 32) | (h << 32));
	h = stream(pe, 3 + (uint64_t)st->index);
	out[0] = qrti_stratum32(col * s->ny + sy, s->spp, s->log2spp, (uint32_t)h);
	out[1] = qrti_stratum32(row * s->nx + sx, s->spp, s->log2spp, (uint32_t)(h >> 32));
}

static void get_optimized(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	const double *pts = (const double *)s->table;
	uint64_t pe = pe_key(st, e), sh;
	uint32_t j;
	double x, y;
	if (s->plan.effect[e].size == 1) {
		out[0] = strat1(st, pe);
		return;
	}
	j = qrti_permute32(st->index, s->spp, s->log2spp, pe);
	x = pts[2 * (size_t)j] * 4294967296.0;
	y = pts[2 * (size_t)j + 1] * 4294967296.0;
	/* the tables are in [0,1]: a coordinate of exactly 1 wraps to 0 on
	 * the torus, as it should */
	sh = stream(pe, 1);
	out[0] = (x < 4294967296.0 ? (uint32_t)x : 0u) + (uint32_t)sh;
	out[1] = (y < 4294967296.0 ? (uint32_t)y : 0u) + (uint32_t)(sh >> 32);
}

static void get_sobol(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	const struct qrt_plan_effect *ef = &s->plan.effect[e];
	/* the nested scramble of the index (bit j flipped by the bits above
	 * it, the high ones through the seed) ... */
	uint32_t seed = (uint32_t)(((st->b ^ s->ekey[e]) * UINT64_C(0x9e3779b97f4a7c15)) >> 32);
	uint32_t idx = qrti_bitrev32(qrti_lk32((uint32_t)st->a, seed));
	/* ... then Sobol' dimensions 0 (van der Corput: the reversed value is
	 * the index itself) and 1, each Owen-scrambled on the reversed value,
	 * both reversed back in one go */
	if (ef->size == 2) {
		uint64_t r = qrti_bitrev32x2(((uint64_t)qrti_lk32(idx, s->eaux[ef->dim]) << 32) |
					     qrti_lk32(qrti_sobol1_rev(idx), s->eaux[ef->dim + 1]));
		out[0] = (uint32_t)r;
		out[1] = (uint32_t)(r >> 32);
	} else {
		out[0] = qrti_bitrev32(qrti_lk32(idx, s->eaux[ef->dim]));
	}
}

static void get_qs(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	const struct qrt_plan_effect *ef = &s->plan.effect[e];
	unsigned k;
	if (e == s->pixel) {
		/* the pixel: jittered in the cell the map gives sample i */
		uint32_t j = 0, c = 0;
		unsigned m = s->log2spp / 2;
		uint64_t h = stream(st->pkey, 1 + (uint64_t)st->index);
		qrt_map_cell(QRT_MAP_HILBERT + (s->technique - QRT_TECH_QS_HILBERT), m, st->index,
			     &j, &c);
		out[0] = qrti_stratum32(j, UINT64_C(1) << m, m, (uint32_t)h);
		out[1] = qrti_stratum32(c, UINT64_C(1) << m, m, (uint32_t)(h >> 32));
		return;
	}
	for (k = 0; k < ef->size; k++) {
		unsigned b = s->eaux[ef->dim + k];
		double phi = qrt_radical_inverse(b, st->index);
		/* phi < 1, so phi * 2^32 < 2^32: the floor fits; then the
		 * pixel's Cranley-Patterson shift for this base */
		out[k] = (uint32_t)(phi * 4294967296.0) + (uint32_t)stream(st->pkey ^ golden, 1 + b);
	}
}

void qrti_halton_get(const qrt_sample *st, int e, uint32_t out[2]);
void qrti_pmj02_get(const qrt_sample *st, int e, uint32_t out[2]);

/* The effect's values; st, its sampler and e already checked. */
static inline void get(const qrt_sample *st, int e, uint32_t out[2])
{
	switch (st->s->technique) {
	case QRT_TECH_INDEPENDENT: get_independent(st, e, out); break;
	case QRT_TECH_STRATIFIED: get_stratified(st, e, out); break;
	case QRT_TECH_HALTON: qrti_halton_get(st, e, out); break;
	case QRT_TECH_SOBOL: get_sobol(st, e, out); break;
	case QRT_TECH_PMJ02: qrti_pmj02_get(st, e, out); break;
	case QRT_TECH_CMJ: get_cmj(st, e, out); break;
	case QRT_TECH_OPTIMIZED: get_optimized(st, e, out); break;
	default: get_qs(st, e, out); break;
	}
}

/* The size of effect e of st's sampler, or 0 when st or e is not valid. */
static inline unsigned effect_size(const qrt_sample *st, int e)
{
	if (!st || !st->s || e < 0 || (unsigned)e >= st->s->plan.count)
		return 0;
	return st->s->plan.effect[e].size;
}

int qrt_sampler_get_u32(const qrt_sample *st, int e, uint32_t out[2])
{
	unsigned n = effect_size(st, e);
	if (!n || !out)
		return QRT_EINVAL;
	get(st, e, out);
	return (int)n;
}

double qrt_sampler_get1d(const qrt_sample *st, int e)
{
	uint32_t u[2];
	if (effect_size(st, e) != 1)
		return 0.0 / 0.0;
	get(st, e, u);
	return (double)u[0] * 0x1p-32;
}

int qrt_sampler_get2d(const qrt_sample *st, int e, double out[2])
{
	uint32_t u[2];
	if (!out)
		return QRT_EINVAL;
	if (effect_size(st, e) != 2) {
		out[0] = out[1] = 0.0 / 0.0;
		return QRT_EINVAL;
	}
	get(st, e, u);
	out[0] = (double)u[0] * 0x1p-32;
	out[1] = (double)u[1] * 0x1p-32;
	return QRT_OK;
}
