/* SPDX-License-Identifier: MIT */
/* The rows of the experiments' tables; see scenes/tables.h. */
#include <string.h>

#include "scenes/tables.h"

#define T(name, kind, map, rand) { name, kind, map, rand, 0, 0 }
/* a technique of qrt/sampler.h; apart = 1: time from an independent sampler */
#define S(name, technique, apart) { name, TECH_SAMPLER, 0, RAND_FIXED, technique, apart }

/* Slides 25 and 34: RMS error of 16-sample estimates. */
const table_row zp_rows[] = {
	{ S("random", QRT_TECH_INDEPENDENT, 0), "Random", 0.153, 0, 1,
	  "qrt/sampler.h independent: uniform random" },
	{ S("jittered", QRT_TECH_STRATIFIED, 0), "Jittered", 0.064, 0, 1,
	  "qrt/sampler.h stratified: one point per cell of the grid" },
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
	{ S("cmj", QRT_TECH_CMJ, 0), NULL, 0, 0, 0, "qrt/sampler.h cmj: correlated multi-jittered" },
	{ S("sobol", QRT_TECH_SOBOL, 0), NULL, 0, 0, 0,
	  "qrt/sampler.h sobol: Owen-scrambled Sobol', global Morton order" },
	{ S("halton", QRT_TECH_HALTON, 0), NULL, 0, 0, 0,
	  "qrt/sampler.h halton: random start per pixel, digit permutations" },
	{ S("pmj02", QRT_TECH_PMJ02, 0), NULL, 0, 0, 0,
	  "qrt/sampler.h pmj02: one set, a digital shift per pixel" },
	{ T("optimized", TECH_TABLE, 0, RAND_SYMMETRY), "Optimized", 0.017, 0, 1,
	  "qrt_optimized_pattern(N), one of the 8 symmetries of the square per pixel" },
	{ S("optimized-shift", QRT_TECH_OPTIMIZED, 0), "Optimized", 0.017, 0, 0,
	  "qrt/sampler.h optimized: the table, a toroidal shift per pixel" },
	{ T("optimized-fixed", TECH_TABLE, 0, RAND_FIXED), "Optimized", 0.017, 0, 0,
	  "qrt_optimized_pattern(N), the same in every pixel" },
};
const size_t zp_nrows = sizeof zp_rows / sizeof zp_rows[0];

/* Slide 41: RMS and max error of 16-sample estimates over (x, y, t). */
#define QS(name, map, rand, talk, rms, mx, beside, what)                                \
	{ T(name, TECH_QS, map, rand), talk, rms, mx, beside, what }
const table_row fan_rows[] = {
	{ S("random", QRT_TECH_INDEPENDENT, 0), NULL, 0, 0, 0,
	  "qrt/sampler.h independent: x, y, t uniform random" },
	{ S("random-time", QRT_TECH_STRATIFIED, 1), "Random Time", 0.102, 0.530, 1,
	  "x, y from stratified, t from independent" },
	{ T("hammersley", TECH_HAMMERSLEY, 0, RAND_SHIFT), "Hammersley", 0.0409, 0.247, 1,
	  "(i/N, phi_2(i), phi_3(i)), a random toroidal shift per pixel" },
	{ T("hammersley-owen", TECH_HAMMERSLEY, 0, RAND_OWEN), "Hammersley", 0.0409, 0.247, 0,
	  "the same, Owen-scrambled per pixel" },
	{ T("hammersley-fixed", TECH_HAMMERSLEY, 0, RAND_FIXED), "Hammersley", 0.0409, 0.247, 0,
	  "the same set in every pixel" },
	{ S("qs-hilbert", QRT_TECH_QS_HILBERT, 0), "QS Hilbert", 0.0277, 0.267, 1,
	  "qrt/sampler.h qs-hilbert: time phi_2(i) shifted per pixel" },
	{ S("qs-morton", QRT_TECH_QS_MORTON, 0), NULL, 0, 0, 0, "qrt/sampler.h qs-morton" },
	{ S("qs-gray", QRT_TECH_QS_GRAY, 0), NULL, 0, 0, 0, "qrt/sampler.h qs-gray" },
	{ S("qs-xor", QRT_TECH_QS_XOR, 0), "QS InterXor", 0.0277, 0.191, 1,
	  "qrt/sampler.h qs-xor: interleaved j, j xor k, time shifted per pixel" },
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
	{ S("stratified", QRT_TECH_STRATIFIED, 0), NULL, 0, 0, 0,
	  "qrt/sampler.h stratified: x, y and t stratified, paired at random" },
	{ S("cmj", QRT_TECH_CMJ, 0), NULL, 0, 0, 0, "qrt/sampler.h cmj (t stratified)" },
	{ S("sobol", QRT_TECH_SOBOL, 0), NULL, 0, 0, 0, "qrt/sampler.h sobol (padded)" },
	{ S("halton", QRT_TECH_HALTON, 0), NULL, 0, 0, 0, "qrt/sampler.h halton (2, 3, 5)" },
	{ S("pmj02", QRT_TECH_PMJ02, 0), NULL, 0, 0, 0, "qrt/sampler.h pmj02 (padded)" },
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
