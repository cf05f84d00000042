/* SPDX-License-Identifier: MIT */
/* Sobol' points with Owen scrambling: see qrt/sequences.h. */
#include "qrt/sequences.h"
#include "qrti_sampling.h"
#include "sobol_tables.h"

int qrt_sobol_u32(uint64_t i, unsigned d, uint32_t *out)
{
	const uint32_t *v;
	uint32_t x = 0, b = (uint32_t)i;
	if (!out || d >= QRT_SOBOL_MAX_DIM)
		return QRT_EINVAL;
	if (i > QRT_SOBOL_MAX_INDEX)
		return QRT_ERANGE;
	v = qrti_sobol_v[d];
	for (; b; b &= b - 1) {
		unsigned k = qrti_bitlen64(b & (0u - b)) - 1; /* lowest set bit */
		x ^= v[k];
	}
	*out = x;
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
	key = qrti_hash2(seed, 0x50b01u + (uint64_t)d);
	if (scramble == QRT_SCRAMBLE_PERMUTE)
		x ^= (uint32_t)key;
	else if (scramble == QRT_SCRAMBLE_OWEN)
		x = owen32(x, key);
	return (double)x * 0x1p-32; /* exact: 32 bits fit a double */
}
