/* SPDX-License-Identifier: MIT */
/* Sobol' points with Owen scrambling: see qrt/sequences.h. */
#include "qrt/sequences.h"
#include "qrti_sampler.h"
#include "sobol_tables.h"

/* Trailing zeros of x != 0. */
static inline unsigned ctz32(uint32_t x)
{
#if defined(__GNUC__) || defined(__clang__)
	return (unsigned)__builtin_ctz(x);
#else
	return qrti_bitlen64(x & (0u - x)) - 1;
#endif
}

int qrt_sobol_u32(uint64_t i, unsigned d, uint32_t *out)
{
	const uint32_t *v;
	uint32_t x = 0, b = (uint32_t)i;
	if (!out || d >= QRT_SOBOL_MAX_DIM)
		return QRT_EINVAL;
	if (i > QRT_SOBOL_MAX_INDEX)
		return QRT_ERANGE;
	v = qrti_sobol_v[d];
	for (; b; b &= b - 1)
		x ^= v[ctz32(b)];
	*out = x;
	return QRT_OK;
}

/* Dimensions per pass of qrt_sobol_fill_u32 (its prefix table is 32 rows of
 * this many words on the stack). */
#define FILL_DIMS 16

int qrt_sobol_fill_u32(uint64_t i0, size_t n, unsigned d0, unsigned dims, uint32_t *out)
{
	uint32_t P[32][FILL_DIMS], x[FILL_DIMS];
	unsigned t0;
	if ((!out && n > 0) || dims == 0 || d0 >= QRT_SOBOL_MAX_DIM ||
	    dims > QRT_SOBOL_MAX_DIM - d0)
		return QRT_EINVAL;
	if (n == 0)
		return QRT_OK;
	if (i0 > QRT_SOBOL_MAX_INDEX || (uint64_t)(n - 1) > QRT_SOBOL_MAX_INDEX - i0)
		return QRT_ERANGE;
	for (t0 = 0; t0 < dims; t0 += FILL_DIMS) {
		unsigned w = dims - t0 < FILL_DIMS ? dims - t0 : FILL_DIMS, t, c;
		uint32_t i = (uint32_t)i0;
		size_t k;
		/* P[c][t] = v_0 ^ ... ^ v_c of dimension d0 + t0 + t */
		for (t = 0; t < w; t++) {
			const uint32_t *v = qrti_sobol_v[d0 + t0 + t];
			uint32_t a = 0;
			for (c = 0; c < 32; c++) {
				a ^= v[c];
				P[c][t] = a;
			}
			qrt_sobol_u32(i, d0 + t0 + t, &x[t]);
			out[t0 + t] = x[t];
		}
		for (k = 1; k < n; k++) {
			uint32_t *row = out + k * dims + t0;
			const uint32_t *p;
			i++;
			p = P[ctz32(i)];
			for (t = 0; t < w; t++) {
				x[t] ^= p[t];
				row[t] = x[t];
			}
		}
	}
	return QRT_OK;
}

/* Owen's nested scrambling of 32 bits: bit t (from the top) is flipped by a
 * hash of the t bits above it, so points sharing a prefix share the flips
 * of that prefix (the scrambled tree of elementary intervals). */
static uint32_t owen32(uint32_t x, uint64_t key)
{
	uint32_t out = 0;
	unsigned t;
	for (t = 0; t < 32; t++) {
		uint32_t prefix = t ? x >> (32 - t) : 0;
		uint64_t h = qrti_hash2(key + t, ((uint64_t)t << 32) | prefix);
		uint32_t bit = (x >> (31 - t)) & 1u;
		out |= (bit ^ (uint32_t)(h & 1u)) << (31 - t);
	}
	return out;
}

double qrt_sobol(uint64_t i, unsigned d, int scramble, uint64_t seed)
{
	uint32_t x;
	uint64_t key;
	if (qrt_sobol_u32(i, d, &x) != 0 || scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return 0.0 / 0.0;
	if (scramble == QRT_SCRAMBLE_NONE)
		return (double)x * 0x1p-32;
	key = qrti_hash2(seed, 0x50b01u + (uint64_t)d);
	if (scramble == QRT_SCRAMBLE_PERMUTE)
		x ^= (uint32_t)key;
	else if (scramble == QRT_SCRAMBLE_OWEN)
		x = owen32(x, key);
	return (double)x * 0x1p-32; /* exact: 32 bits fit a double */
}

uint32_t qrt_owen_fast_u32(uint32_t v, uint64_t seed)
{
	return qrti_owen32(v, qrti_seed32(seed));
}

int qrt_sobol_owen2d_u32(uint64_t i, uint64_t seed, uint32_t out[2])
{
	uint64_t k, r;
	uint32_t s;
	if (!out)
		return QRT_EINVAL;
	if (i > QRT_SOBOL_MAX_INDEX)
		return QRT_ERANGE;
	/* dimension 0's reversed value is i itself, dimension 1's the superset
	 * transform of i (see qrti_sobol1_rev); both reversed back at once */
	s = (uint32_t)i;
	k = qrti_splitmix64_mix(seed + UINT64_C(0x9e3779b97f4a7c15));
	r = qrti_bitrev32x2(((uint64_t)qrti_lk32(s, (uint32_t)k) << 32) |
			    qrti_lk32(qrti_sobol1_rev(s), (uint32_t)(k >> 32)));
	out[0] = (uint32_t)r;
	out[1] = (uint32_t)(r >> 32);
	return QRT_OK;
}
