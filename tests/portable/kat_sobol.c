/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of Sobol' (lib/sampling/sobol.c): the first 2048 points
 * and index 2^32 - 1 of the dimensions of tests/vectors/sobol_kat.h (the
 * Joe-Kuo direction numbers, Python). The cmocka twin is
 * tests/test_sequences.c. Registered in runner.c as X(sobol).
 */
#include "qrt/sequences.h"
#include "vectors/sobol_kat.h"
#include "prt.h"

void prt_kat_sobol(void)
{
	size_t a;
	uint32_t i, x = 0;
	prt_group("points");
	for (a = 0; a < PRT_N_OF(sobol_kat_dims); a++) {
		unsigned d = sobol_kat_dims[a];
		prt_where("dim", d);
		for (i = 0; i < SOBOL_KAT_NPTS; i++) {
			PRT_EQ(qrt_sobol_u32(i, d, &x), 0);
			PRT_EQ(x, sobol_kat[a][i]);
			PRT_EQ_DOUBLE(qrt_sobol(i, d, 0, 0), x * 0x1p-32);
		}
		PRT_EQ(qrt_sobol_u32(UINT64_C(0xffffffff), d, &x), 0);
		PRT_EQ(x, sobol_kat_last[a]);
		PRT_CHECK(qrt_sobol(UINT64_C(0xffffffff), d, 0, 0) < 1.0);
	}
	prt_group("range");
	PRT_EQ(qrt_sobol_u32(UINT64_C(0x100000000), 0, &x), QRT_ERANGE);
	PRT_EQ(qrt_sobol_u32(0, QRT_SOBOL_MAX_DIM, &x), QRT_EINVAL);
}
