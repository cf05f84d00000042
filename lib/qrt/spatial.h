/* SPDX-License-Identifier: MIT */
/*
 * qrt/spatial.h - spatial indexing maps between an index i and a cell (j, k)
 * of a 2^m x 2^m grid (slide 37 of the talk), in both directions.
 *
 * Bit interleave: interleave(a, b) puts bit t of a at bit 2t+1 and bit t of
 * b at bit 2t of the index. With that:
 *   QRT_MAP_MORTON   i = interleave(j, k)
 *   QRT_MAP_GRAY     i = gray^-1(interleave(j, k)), gray(x) = x ^ (x >> 1):
 *                    consecutive indices change one bit of j or k
 *   QRT_MAP_XOR      i = interleave(j, j ^ k)  ("interleaved j, j xor k")
 *   QRT_MAP_HILBERT  the Hilbert curve from (0,0) to (2^m-1, 0); consecutive
 *                    indices are edge-adjacent cells
 * Every map is a bijection of [0, 4^m) onto the grid, m = 0..32.
 */
#ifndef QRT_SPATIAL_H
#define QRT_SPATIAL_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The maps. */
enum qrt_map {
	QRT_MAP_HILBERT = 0,
	QRT_MAP_MORTON = 1,
	QRT_MAP_GRAY = 2,
	QRT_MAP_XOR = 3
};
/** Number of maps (the enum values are 0 .. QRT_MAP_COUNT-1). */
#define QRT_MAP_COUNT 4
/** Largest grid: 2^32 x 2^32 cells, indices up to 2^64 - 1. */
#define QRT_MAP_MAX_BITS 32

/** The map's name: "hilbert", "morton", "gray", "xor"; NULL if unknown. */
QRT_API const char *qrt_map_name(int map);

/**
 * Cell (j, k) of index i on the 2^m x 2^m grid. Returns QRT_EINVAL for an
 * unknown map or m > QRT_MAP_MAX_BITS, QRT_ERANGE for i >= 4^m.
 */
QRT_API int qrt_map_cell(int map, unsigned m, uint64_t i, uint32_t *j, uint32_t *k);

/**
 * Index i of cell (j, k): the inverse of qrt_map_cell(). Returns QRT_EINVAL
 * for an unknown map or m too large, QRT_ERANGE for j or k >= 2^m.
 */
QRT_API int qrt_map_index(int map, unsigned m, uint32_t j, uint32_t k, uint64_t *i);

#ifdef __cplusplus
}
#endif

#endif /* QRT_SPATIAL_H */
