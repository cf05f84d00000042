/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the radical inverse and Halton/Hammersley
 * (lib/sampling/radical.c): every entry of tests/vectors/radical_kat.h
 * (exact rationals in Python, correctly rounded) on the table, exact and
 * scrambled-with-identity paths, and Hammersley's i/n. The cmocka twins
 * are tests/test_radical.c and tests/test_sequences.c. Registered in
 * runner.c as X(radical).
 */
#include <string.h>

#include "qrt/radical.h"
#include "qrt/sequences.h"
#include "vectors/radical_kat.h"
#include "prt.h"

static uint64_t dbits(double d)
{
	uint64_t u;
	memcpy(&u, &d, sizeof u);
	return u;
}

static uint32_t fbits(float f)
{
	uint32_t u;
	memcpy(&u, &f, sizeof u);
	return u;
}

void prt_kat_radical(void)
{
	size_t n;
	double out[4];
	prt_group("inverse");
	for (n = 0; n < PRT_N_OF(radical_kat); n++) {
		const struct radical_kat *c = &radical_kat[n];
		prt_where("entry", n);
		PRT_EQ(dbits(qrt_radical_inverse(c->k, c->i)), c->dbits);
		PRT_EQ(fbits(qrt_radical_inverse_f(c->k, c->i)), c->fbits);
		PRT_EQ(dbits(qrt_radical_inverse_exact(c->k, c->i, 0, 0)), c->dbits);
		PRT_EQ(fbits(qrt_radical_inverse_exact_f(c->k, c->i, 0, 0)), c->fbits);
		PRT_EQ(dbits(qrt_radical_inverse_scrambled(c->k, c->i, 0, 5)), c->dbits);
	}
	prt_group("hammersley");
	for (n = 0; n < PRT_N_OF(ratio_kat); n++) {
		prt_where("entry", n);
		PRT_EQ(qrt_hammersley(ratio_kat[n].i, ratio_kat[n].n, 3, 0, 0, out), 0);
		PRT_EQ(dbits(out[0]), ratio_kat[n].dbits);
		PRT_EQ_DOUBLE(out[1], qrt_radical_inverse(0, ratio_kat[n].i));
		PRT_EQ_DOUBLE(out[2], qrt_radical_inverse(1, ratio_kat[n].i));
	}
	prt_group("halton");
	/* Halton point i is the radical inverse in the first primes */
	for (n = 0; n < 64; n++) {
		uint64_t i = n < 32 ? n : UINT64_MAX - (n - 32);
		prt_where("i", i);
		PRT_EQ(qrt_halton(i, 4, 0, 0, out), 0);
		PRT_EQ_DOUBLE(out[0], qrt_radical_inverse(0, i));
		PRT_EQ_DOUBLE(out[3], qrt_radical_inverse(3, i));
		PRT_CHECK(out[0] < 1.0 && out[1] < 1.0 && out[2] < 1.0 && out[3] < 1.0);
	}
}
