/* SPDX-License-Identifier: MIT */
/* The renderer sampler's techniques with per-seed tables in caller scratch:
 * halton (digit permutations) and pmj02 (the point set). See
 * qrt/sampler.h. */
#include "qrt/sampler.h"
#include "qrt/mwc.h"
#include "qrt/radical.h"
#include "qrt/sequences.h"
#include "qrti_sampler.h"

/*
 * Halton. Dimension d is the radical inverse in base b = qrt_prime(d) of
 * h = start(pixel) + i with digit j replaced by pi_j(digit), pi_j a
 * permutation of {0..b-1} chosen once per seed for each digit position.
 * Only the n lowest digits of h matter at 32-bit precision (n the least
 * with b^n >= 2^32); they are taken k at a time (the most with
 * B = b^k <= 4096), C = ceil(n / k) chunks, and each chunk position t has
 * a table of B entries:
 *
 *   T_t[c] = floor(2^32 * sum_{u<k} pi_{tk+u}(c_u) b^-(tk+u+1))
 *
 * for c = sum_u c_u b^u. The value is sum_t T_t[chunk t of h]; each entry is
 * at most its exact part, so the sum is below 2^32 and within C units of
 * 2^-32 below the exact scrambled value. Base 2 is one xor mask (a
 * permutation of {0, 1} is a flip or not) on the reversed bits.
 */
#define HALTON_CHUNK_MAX 4096u

struct hdesc {
	uint32_t off;  /* first table entry (uint32 units after the descriptors) */
	uint32_t B;    /* b^k (1 for base 2) */
	uint32_t C;    /* chunks */
	uint32_t mask; /* base 2: the flips */
	uint64_t M;    /* qrti_fastdiv_m(B) */
	uint64_t BC;   /* B^C, for indices >= 2^32 */
};

uint64_t qrti_halton_key(const qrt_sampler *s)
{
	return qrti_hash2(s->key, UINT64_C(0x4a170e));
}

void qrti_halton_shape(uint32_t b, uint32_t *B, unsigned *k, unsigned *C)
{
	uint64_t p = 1;
	unsigned n = 0;
	*B = b;
	*k = 1;
	while ((uint64_t)*B * b <= HALTON_CHUNK_MAX) {
		*B *= b;
		(*k)++;
	}
	while (p < (UINT64_C(1) << 32)) {
		p *= b;
		n++;
	}
	*C = (n + *k - 1) / *k;
}

/* Scratch layout: descriptors (one per dimension), tables, then room for
 * one digit permutation (used while building). */
static size_t halton_bytes(const qrt_sampler *s, size_t *perm_off)
{
	size_t total = sizeof(struct hdesc) * s->plan.dims;
	uint32_t bmax = 2;
	unsigned d;
	for (d = 0; d < s->plan.dims; d++) {
		uint32_t b = qrt_prime(s->eaux[d]), B;
		unsigned k, C;
		if (b == 2)
			continue;
		qrti_halton_shape(b, &B, &k, &C);
		total += (size_t)C * B * sizeof(uint32_t);
		if (b > bmax)
			bmax = b;
	}
	*perm_off = total;
	return total + (size_t)bmax * sizeof(uint16_t);
}

/* Fisher-Yates with MWC: the permutation of digit position j of base b. */
void qrti_halton_digit_perm(uint64_t key, uint32_t b, unsigned j, uint16_t *perm)
{
	qrt_mwc g;
	uint32_t i;
	qrt_mwc_seed64(&g, qrti_hash2(key, ((uint64_t)b << 32) | j));
	for (i = 0; i < b; i++)
		perm[i] = (uint16_t)i;
	for (i = b - 1; i > 0; i--) {
		uint32_t r;
		uint16_t t;
		qrt_mwc_bounded(&g, i + 1, &r);
		t = perm[i];
		perm[i] = perm[r];
		perm[r] = t;
	}
}

static void halton_build(qrt_sampler *s, unsigned char *base, size_t perm_off)
{
	struct hdesc *D = (struct hdesc *)base;
	uint32_t *T0 = (uint32_t *)(base + sizeof(struct hdesc) * s->plan.dims);
	uint16_t *perm = (uint16_t *)(base + perm_off);
	uint64_t key = qrti_halton_key(s);
	uint32_t off = 0;
	unsigned d;
	for (d = 0; d < s->plan.dims; d++) {
		uint32_t b = qrt_prime(s->eaux[d]), B, c;
		unsigned k, C, t, u, j;
		D[d].mask = 0;
		if (b == 2) {
			uint32_t mask = 0;
			for (j = 0; j < 32; j++) {
				qrti_halton_digit_perm(key, 2, j, perm);
				mask |= (uint32_t)perm[0] << (31 - j);
			}
			D[d].off = 0;
			D[d].B = 1;
			D[d].C = 0;
			D[d].mask = mask;
			D[d].M = 0;
			D[d].BC = 1;
			continue;
		}
		qrti_halton_shape(b, &B, &k, &C);
		D[d].off = off;
		D[d].B = B;
		D[d].C = C;
		D[d].M = qrti_fastdiv_m(B);
		D[d].BC = 1;
		for (t = 0; t < C; t++)
			D[d].BC *= B;
		for (t = 0; t < C; t++) {
			uint32_t *T = T0 + off + (size_t)t * B;
			uint64_t den = 1;
			/* numerators N = sum_u pi_{tk+u}(c_u) b^(k-1-u), digit by digit */
			for (c = 0; c < B; c++)
				T[c] = 0;
			for (u = 0; u < k; u++) {
				uint32_t w = 1, bu = 1, v;
				for (v = u + 1; v < k; v++)
					w *= b;
				for (v = 0; v < u; v++)
					bu *= b;
				qrti_halton_digit_perm(key, b, t * k + u, perm);
				for (c = 0; c < B; c++)
					T[c] += perm[(c / bu) % b] * w;
			}
			/* entry = floor(N 2^32 / b^((t+1)k)); b^((t+1)k) <= B^C < 2^44
			 * and N < B, so N 2^32 < 2^45: exact in 64 bits */
			for (u = 0; u < (t + 1) * k; u++)
				den *= b;
			for (c = 0; c < B; c++)
				T[c] = (uint32_t)(((uint64_t)T[c] << 32) / den);
		}
		off += C * B;
	}
	s->table = base;
}

void qrti_halton_start(const qrt_sampler *s, qrt_sample *st)
{
	/* the pixel's random start, below 2^31, so h < 2^32 for i < 2^31 */
	(void)s;
	st->a = (st->pkey >> 33) + st->index;
}

static inline uint32_t halton_dim(const unsigned char *base, unsigned dims, unsigned d,
				  uint64_t h)
{
	const struct hdesc *D = (const struct hdesc *)base + d;
	const uint32_t *T = (const uint32_t *)(base + sizeof(struct hdesc) * dims) + D->off;
	uint32_t acc = 0, r, B = D->B;
	unsigned t = 0, C = D->C;
	if (C == 0)
		return qrti_bitrev32((uint32_t)h) ^ D->mask;
	if (h >> 32) {
		/* only the lowest C k digits count; after one chunk the rest is
		 * below b^((C-1)k) < 2^32 */
		uint64_t hh = h % D->BC;
		acc = T[hh % B];
		hh /= B;
		r = (uint32_t)hh;
		t = 1;
	} else {
		r = (uint32_t)h;
	}
	for (; t < C; t++) {
		uint32_t q = qrti_fastdiv(r, D->M);
		acc += T[(size_t)t * B + (r - q * B)];
		r = q;
	}
	return acc;
}

void qrti_halton_get(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	const struct qrt_plan_effect *ef = &s->plan.effect[e];
	const unsigned char *base = (const unsigned char *)s->table;
	out[0] = halton_dim(base, s->plan.dims, ef->dim, st->a);
	if (ef->size == 2)
		out[1] = halton_dim(base, s->plan.dims, ef->dim + 1u, st->a);
}

/*
 * PMJ02: one set of P = 2^ceil(log2 spp) points (qrt_pmj02, seeded per
 * sampler key) stored as 32-bit fractions. (pixel, effect) takes its own
 * shuffle of the first spp points and xors both coordinates with its own
 * 32-bit masks: a digital shift maps every elementary interval onto one of
 * the same shape, so each pixel's set keeps the (0,m,2)-net and
 * multi-jittered strata of the table, and pixels do not repeat one another.
 */
static size_t pmj_points(const qrt_sampler *s)
{
	return (size_t)1 << s->log2spp;
}

static size_t pmj_bytes(const qrt_sampler *s, size_t *gen_bytes)
{
	size_t P = pmj_points(s);
	*gen_bytes = 2 * P * sizeof(double) + qrt_pmj02_scratch_size(P);
	return 2 * P * sizeof(uint32_t) + *gen_bytes;
}

/* The order of the points for (pixel, effect): a shuffle inside each octave
 * [2^(k-1), 2^k) of sample indices (and inside the last, partial one), so
 * every power-of-two prefix is the same prefix of the table, still a net,
 * while the effects are paired at random within each octave. */
static inline uint32_t octave_shuffle(uint32_t i, uint64_t spp, uint64_t key)
{
	unsigned k = qrti_bitlen64(i);
	uint32_t base, n;
	if (k <= 1)
		return i;
	base = UINT32_C(1) << (k - 1);
	n = (uint64_t)base * 2 <= spp ? base : (uint32_t)(spp - base);
	return base + qrti_permute32(i - base, n, k - 1, key + k);
}

void qrti_pmj02_get(const qrt_sample *st, int e, uint32_t out[2])
{
	const qrt_sampler *s = st->s;
	const uint32_t *T = (const uint32_t *)s->table;
	uint64_t pe = qrti_splitmix64_mix(st->pkey ^ s->ekey[e]);
	uint32_t j = octave_shuffle(st->index, s->spp, pe);
	uint64_t m = qrti_splitmix64_mix(pe + UINT64_C(0x9e3779b97f4a7c15));
	out[0] = T[2 * (size_t)j] ^ (uint32_t)m;
	if (s->plan.effect[e].size == 2)
		out[1] = T[2 * (size_t)j + 1] ^ (uint32_t)(m >> 32);
}

/* ---- entry points from sampler.c ------------------------------------------- */

/* Scratch is aligned up to 8 bytes here, so callers need not align it. */
#define ALIGN_SLACK 8

int qrti_sampler_tables_scratch(const qrt_sampler *s, size_t *bytes)
{
	size_t a;
	if (s->technique == QRT_TECH_HALTON)
		*bytes = halton_bytes(s, &a) + ALIGN_SLACK;
	else
		*bytes = pmj_bytes(s, &a) + ALIGN_SLACK;
	return QRT_OK;
}

int qrti_sampler_tables_init(qrt_sampler *s, void *scratch, size_t bytes)
{
	unsigned char *base = (unsigned char *)scratch;
	size_t a, need;
	while ((uintptr_t)base % ALIGN_SLACK)
		base++;
	(void)bytes;
	if (s->technique == QRT_TECH_HALTON) {
		need = halton_bytes(s, &a);
		(void)need;
		halton_build(s, base, a);
		return QRT_OK;
	} else {
		size_t P = pmj_points(s), i;
		uint32_t *T = (uint32_t *)base;
		double *xy = (double *)(base + 2 * P * sizeof(uint32_t));
		unsigned char *gen = (unsigned char *)(xy + 2 * P);
		int rc;
		need = pmj_bytes(s, &a);
		rc = qrt_pmj02(xy, P, qrti_hash2(s->key, UINT64_C(0x9e302)), gen,
			       need - 2 * P * sizeof(uint32_t) - 2 * P * sizeof(double));
		if (rc != 0)
			return rc;
		/* the coordinates are multiples of 2^-32: exact */
		for (i = 0; i < 2 * P; i++)
			T[i] = (uint32_t)(xy[i] * 4294967296.0);
		s->table = T;
		return QRT_OK;
	}
}
