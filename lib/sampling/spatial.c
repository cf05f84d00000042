/* SPDX-License-Identifier: MIT */
/* Spatial indexing maps: see qrt/spatial.h. */
#include "qrt/spatial.h"

const char *qrt_map_name(int map)
{
	switch (map) {
	case QRT_MAP_HILBERT: return "hilbert";
	case QRT_MAP_MORTON: return "morton";
	case QRT_MAP_GRAY: return "gray";
	case QRT_MAP_XOR: return "xor";
	default: return NULL;
	}
}

/* Bit t of x moves to bit 2t. */
static uint64_t spread(uint32_t x)
{
	uint64_t v = x;
	v = (v | (v << 16)) & UINT64_C(0x0000ffff0000ffff);
	v = (v | (v << 8)) & UINT64_C(0x00ff00ff00ff00ff);
	v = (v | (v << 4)) & UINT64_C(0x0f0f0f0f0f0f0f0f);
	v = (v | (v << 2)) & UINT64_C(0x3333333333333333);
	v = (v | (v << 1)) & UINT64_C(0x5555555555555555);
	return v;
}

/* The inverse of spread(): bit 2t of v moves to bit t. */
static uint32_t compact(uint64_t v)
{
	v &= UINT64_C(0x5555555555555555);
	v = (v | (v >> 1)) & UINT64_C(0x3333333333333333);
	v = (v | (v >> 2)) & UINT64_C(0x0f0f0f0f0f0f0f0f);
	v = (v | (v >> 4)) & UINT64_C(0x00ff00ff00ff00ff);
	v = (v | (v >> 8)) & UINT64_C(0x0000ffff0000ffff);
	v = (v | (v >> 16)) & UINT64_C(0x00000000ffffffff);
	return (uint32_t)v;
}

static uint64_t interleave(uint32_t a, uint32_t b)
{
	return (spread(a) << 1) | spread(b);
}

static uint64_t gray_inverse(uint64_t g)
{
	g ^= g >> 1;
	g ^= g >> 2;
	g ^= g >> 4;
	g ^= g >> 8;
	g ^= g >> 16;
	g ^= g >> 32;
	return g;
}

/*
 * Hilbert curve, one quadrant level at a time. At each level the 2-bit
 * digit q of the index picks the quadrant (rx, ry) in the order
 * (0,0), (0,1), (1,1), (1,0), and the sub-square is reflected / transposed
 * so the curve enters and leaves it at the right corners.
 */
static void hilbert_cell(unsigned m, uint64_t i, uint32_t *j, uint32_t *k)
{
	uint32_t x = 0, y = 0;
	unsigned lvl;
	for (lvl = 0; lvl < m; lvl++) {
		uint32_t s = UINT32_C(1) << lvl;
		uint32_t q = (uint32_t)(i >> (2 * lvl)) & 3u;
		uint32_t rx = (q >> 1) & 1u, ry = (q ^ rx) & 1u;
		if (ry == 0) {
			uint32_t t;
			if (rx == 1) {
				x = s - 1 - x;
				y = s - 1 - y;
			}
			t = x;
			x = y;
			y = t;
		}
		x += s * rx;
		y += s * ry;
	}
	*j = x;
	*k = y;
}

static uint64_t hilbert_index(unsigned m, uint32_t x, uint32_t y)
{
	uint64_t d = 0;
	uint32_t mask = m ? (uint32_t)((UINT64_C(1) << m) - 1) : 0;
	int lvl;
	for (lvl = (int)m - 1; lvl >= 0; lvl--) {
		uint32_t s = UINT32_C(1) << lvl;
		uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
		d += ((uint64_t)s * s) * ((3u * rx) ^ ry);
		if (ry == 0) {
			uint32_t t;
			if (rx == 1) {
				x = mask - x;
				y = mask - y;
			}
			t = x;
			x = y;
			y = t;
		}
	}
	return d;
}

int qrt_map_cell(int map, unsigned m, uint64_t i, uint32_t *j, uint32_t *k)
{
	uint64_t v;
	if (!j || !k || m > QRT_MAP_MAX_BITS || map < 0 || map >= QRT_MAP_COUNT)
		return QRT_EINVAL;
	if (m < 32 && (i >> (2 * m)) != 0)
		return QRT_ERANGE;
	switch (map) {
	case QRT_MAP_HILBERT:
		hilbert_cell(m, i, j, k);
		return QRT_OK;
	case QRT_MAP_MORTON:
		*j = compact(i >> 1);
		*k = compact(i);
		return QRT_OK;
	case QRT_MAP_GRAY:
		v = i ^ (i >> 1);
		*j = compact(v >> 1);
		*k = compact(v);
		return QRT_OK;
	default: /* QRT_MAP_XOR */
		*j = compact(i >> 1);
		*k = *j ^ compact(i);
		return QRT_OK;
	}
}

int qrt_map_index(int map, unsigned m, uint32_t j, uint32_t k, uint64_t *i)
{
	if (!i || m > QRT_MAP_MAX_BITS || map < 0 || map >= QRT_MAP_COUNT)
		return QRT_EINVAL;
	if (m < 32 && ((j >> m) != 0 || (k >> m) != 0))
		return QRT_ERANGE;
	switch (map) {
	case QRT_MAP_HILBERT:
		*i = hilbert_index(m, j, k);
		return QRT_OK;
	case QRT_MAP_MORTON:
		*i = interleave(j, k);
		return QRT_OK;
	case QRT_MAP_GRAY:
		*i = gray_inverse(interleave(j, k));
		return QRT_OK;
	default:
		*i = interleave(j, j ^ k);
		return QRT_OK;
	}
}
