/* SPDX-License-Identifier: MIT */
/* The rows of the experiments' tables; see scenes/tables.h. */
#include <string.h>

#include "scenes/tables.h"

#define T(name, kind, map, rand) { name, kind, map, rand }

/* Slides 25 and 34: RMS error of 16-sample estimates. */
const table_row zp_rows[] = {
	{ T("random", TECH_RANDOM, 0, 0), "Random", 0.153, 0, 1, "uniform random" },
	{ T("jittered", TECH_JITTER, 0, 0), "Jittered", 0.064, 0, 1, "one point per cell of the sqrt(spp) grid" },
	{ T("poisson", TECH_POISSON, 0, 0), "Poisson-Disk", 0.061, 0, 1,
	  "dart throwing, radius 0.75 of the hexagonal packing distance" },
	{ T("poisson-torus", TECH_POISSON_TORUS, 0, 0), "Poisson-Disk", 0.061, 0, 0,
	  "the same with distances on the torus" },
	{ T("hammersley", TECH_HAMMERSLEY, 0, RAND_SHIFT), "Hammersley", 0.045, 0, 1,
	  "(i/N, phi_2(i)), a random toroidal shift per pixel" },
	{ T("hammersley-owen", TECH_HAMMERSLEY, 0, RAND_OWEN), "Hammersley", 0.045, 0, 0,
	  "(i/N, phi_2(i)), Owen-scrambled per pixel" },
	{ T("hammersley-fixed", TECH_HAMMERSLEY, 0, RAND_FIXED), "Hammersley", 0.045, 0, 0,
	  "(i/N, phi_2(i)), the same set in every pixel" },
	{ T("hammersley-centred", TECH_HAMMERSLEY, 0, RAND_CENTRED), "Hammersley", 0.045, 0, 0,
	  "the same set moved by half a stratum, in every pixel" },
	{ T("bestcand", TECH_BESTCAND, 0, 0), NULL, 0, 0, 0, "Mitchell's best-candidate" },
	{ T("cmj", TECH_CMJ, 0, 0), NULL, 0, 0, 0, "correlated multi-jittered" },
	{ T("optimized", TECH_TABLE, 0, RAND_SYMMETRY), "Optimized", 0.017, 0, 1,
	  "qrt_optimized_pattern(N), one of the 8 symmetries of the square per pixel" },
	{ T("optimized-shift", TECH_TABLE, 0, RAND_SHIFT), "Optimized", 0.017, 0, 0,
	  "qrt_optimized_pattern(N), a random toroidal shift per pixel" },
	{ T("optimized-fixed", TECH_TABLE, 0, RAND_FIXED), "Optimized", 0.017, 0, 0,
	  "qrt_optimized_pattern(N), the same in every pixel" },
};
const size_t zp_nrows = sizeof zp_rows / sizeof zp_rows[0];

/* Slide 41: RMS and max error of 16-sample estimates over (x, y, t). */
#define QS(name, map, rand, talk, rms, mx, beside, what)                                \
	{ T(name, TECH_QS, map, rand), talk, rms, mx, beside, what }
const table_row fan_rows[] = {
	{ T("random", TECH_RANDOM, 0, 0), NULL, 0, 0, 0, "x, y, t uniform random" },
	{ T("random-time", TECH_JITTER, 0, 0), "Random Time", 0.102, 0.530, 1,
	  "x, y jittered, t uniform random" },
	{ T("hammersley", TECH_HAMMERSLEY, 0, RAND_SHIFT), "Hammersley", 0.0409, 0.247, 1,
	  "(i/N, phi_2(i), phi_3(i)), a random toroidal shift per pixel" },
	{ T("hammersley-owen", TECH_HAMMERSLEY, 0, RAND_OWEN), "Hammersley", 0.0409, 0.247, 0,
	  "the same, Owen-scrambled per pixel" },
	{ T("hammersley-fixed", TECH_HAMMERSLEY, 0, RAND_FIXED), "Hammersley", 0.0409, 0.247, 0,
	  "the same set in every pixel" },
	QS("qs-hilbert", QRT_MAP_HILBERT, RAND_SHIFT, "QS Hilbert", 0.0277, 0.267, 1,
	   "Hilbert order, time phi_2(i) shifted per pixel"),
	QS("qs-morton", QRT_MAP_MORTON, RAND_SHIFT, NULL, 0, 0, 0, "interleaved j, k"),
	QS("qs-gray", QRT_MAP_GRAY, RAND_SHIFT, NULL, 0, 0, 0, "interleaved Gray code"),
	QS("qs-xor", QRT_MAP_XOR, RAND_SHIFT, "QS InterXor", 0.0277, 0.191, 1,
	   "interleaved j, j xor k, time shifted per pixel"),
	QS("qs-row-major", MAP_ROWMAJOR, RAND_SHIFT, NULL, 0, 0, 0,
	   "control: cells in row-major order"),
	QS("qs-random-order", MAP_SHUFFLED, RAND_SHIFT, NULL, 0, 0, 0,
	   "control: cells in a random order per pixel"),
	QS("qs-hilbert-owen", QRT_MAP_HILBERT, RAND_OWEN, "QS Hilbert", 0.0277, 0.267, 0,
	   "Hilbert, time Owen-scrambled per pixel"),
	QS("qs-xor-owen", QRT_MAP_XOR, RAND_OWEN, "QS InterXor", 0.0277, 0.191, 0,
	   "InterXor, time Owen-scrambled per pixel"),
	QS("qs-hilbert-fixed", QRT_MAP_HILBERT, RAND_FIXED, "QS Hilbert", 0.0277, 0.267, 0,
	   "Hilbert, time phi_2(i) the same in every pixel"),
	QS("qs-morton-fixed", QRT_MAP_MORTON, RAND_FIXED, NULL, 0, 0, 0, "Morton, fixed time"),
	QS("qs-gray-fixed", QRT_MAP_GRAY, RAND_FIXED, NULL, 0, 0, 0, "Gray, fixed time"),
	QS("qs-xor-fixed", QRT_MAP_XOR, RAND_FIXED, "QS InterXor", 0.0277, 0.191, 0,
	   "InterXor, fixed time"),
	QS("qs-row-major-fixed", MAP_ROWMAJOR, RAND_FIXED, NULL, 0, 0, 0,
	   "control: row-major, fixed time"),
	QS("qs-random-order-fixed", MAP_SHUFFLED, RAND_FIXED, NULL, 0, 0, 0,
	   "control: random order, fixed time"),
};
const size_t fan_nrows = sizeof fan_rows / sizeof fan_rows[0];

const table_row *table_find(const table_row *rows, size_t n, const char *name)
{
	size_t i;
	for (i = 0; i < n; i++)
		if (!strcmp(rows[i].tech.name, name))
			return &rows[i];
	return NULL;
}
