/* SPDX-License-Identifier: MIT */
/* Quasi-spectral sampler: see qrt/qs.h. */
#include "qrt/qs.h"
#include "qrt/patterns.h"
#include "qrti_sampling.h"

int qrt_qs_init(qrt_qs *q, int map, uint32_t spp, unsigned dims, int scramble,
		uint64_t seed)
{
	unsigned m = 0;
	if (!q || map < 0 || map >= QRT_MAP_COUNT || dims < 2 || dims > QRT_QS_MAX_DIMS ||
	    scramble < 0 || scramble > QRT_SCRAMBLE_OWEN || spp == 0 || spp > QRT_QS_MAX_SPP)
		return QRT_EINVAL;
	while ((UINT32_C(1) << (2 * m)) < spp)
		m++;
	if ((UINT32_C(1) << (2 * m)) != spp)
		return QRT_EINVAL; /* not a power of 4 */
	q->map = map;
	q->m = m;
	q->spp = spp;
	q->dims = dims;
	q->scramble = scramble;
	q->seed = seed;
	return QRT_OK;
}

static uint64_t pixel_key(const qrt_qs *q, uint32_t px, uint32_t py)
{
	return qrti_hash2(q->seed, ((uint64_t)py << 32) | px);
}

double qrt_qs_sample(const qrt_qs *q, uint32_t px, uint32_t py, uint32_t s, unsigned d)
{
	uint32_t j, k;
	uint64_t key, h;
	double p[2];
	if (!q || s >= q->spp || d >= q->dims)
		return 0.0 / 0.0;
	key = pixel_key(q, px, py);
	if (d >= 2) {
		if (q->scramble == QRT_SCRAMBLE_NONE)
			return qrt_radical_inverse(d - 2, s);
		return qrt_radical_inverse_scrambled(d - 2, s, q->scramble, key + d);
	}
	if (qrt_map_cell(q->map, q->m, s, &j, &k) != 0)
		return 0.0 / 0.0;
	h = qrti_hash2(key, s);
	if (qrt_cell_point(j, k, UINT32_C(1) << q->m, UINT32_C(1) << q->m, (uint32_t)h,
			   (uint32_t)(h >> 32), p) != 0)
		return 0.0 / 0.0;
	return p[d];
}

int qrt_qs_point(const qrt_qs *q, uint32_t px, uint32_t py, uint32_t s, double *out)
{
	unsigned d;
	if (!q || !out || s >= q->spp)
		return QRT_EINVAL;
	for (d = 0; d < q->dims; d++)
		out[d] = qrt_qs_sample(q, px, py, s, d);
	return QRT_OK;
}
