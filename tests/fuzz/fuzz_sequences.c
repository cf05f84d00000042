/* SPDX-License-Identifier: MIT */
/*
 * Radical inverse, Halton and Sobol' on indices and dimensions from the
 * input: every value in [0, 1); the radical inverse is the exact rational
 * rounded to nearest (ties to even), checked here in 128-bit integers
 * whenever b^digits fits 64 bits (else range only); the table, exact and
 * identity-scrambled paths agree; Halton is the radical inverse in the
 * first primes; Sobol' point i is the XOR of the points 2^j for the set
 * bits j of i (its direction numbers), and qrt_sobol is that over 2^32.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/radical.h"
#include "qrt/sequences.h"

typedef unsigned __int128 u128;

static uint64_t take64(const uint8_t **p, const uint8_t *end)
{
	uint64_t v = 0;
	int k;
	for (k = 0; k < 8 && *p < end; k++)
		v |= (uint64_t)*(*p)++ << (8 * k);
	return v;
}

/* phi_b(i) correctly rounded? r must be in [0,1). */
static int radical_exact(uint32_t b, uint64_t i, double r)
{
	uint64_t B = 1, rev = 0, x = i;
	int e;
	double f;
	uint64_t M;
	u128 lhs, rhs, diff;
	int s;
	while (x) {
		if (B > UINT64_MAX / b)
			return 1; /* b^digits does not fit: range check only */
		rev = rev * b + x % b;
		B *= b;
		x /= b;
	}
	if (rev == 0)
		return r == 0.0;
	/* rounds to 1 (rev/B >= 1 - 2^-54): clamped below 1 */
	if (r == QRT_ONE_MINUS_EPS && ((u128)rev << 54) >= (u128)B * (((u128)1 << 54) - 1))
		return 1;
	f = frexp(r, &e); /* r = f 2^e, f in [0.5, 1) */
	M = (uint64_t)ldexp(f, 53);
	s = 53 - e; /* r = M 2^-s */
	if (s > 127 || rev > (((u128)-1) >> s))
		return 0;
	lhs = (u128)M * B;
	rhs = (u128)rev << s;
	diff = lhs > rhs ? lhs - rhs : rhs - lhs;
	/* |r - rev/B| <= ulp/2, i.e. 2 |M B - rev 2^s| <= B; a tie needs M even */
	if (2 * diff < (u128)B)
		return 1;
	return 2 * diff == (u128)B && (M & 1) == 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const uint8_t *p = data, *end = data + size;
	uint64_t i;
	unsigned k, d, j;
	double r, out[8];
	uint32_t x, y, acc;
	if (size < 3)
		return 0;
	k = ((unsigned)data[0] | (unsigned)data[1] << 8) % QRT_RADICAL_NPRIMES;
	p += 2;
	i = take64(&p, end);
	if (data[2] & 1)
		i >>= data[2] >> 2; /* small indices too */
	r = qrt_radical_inverse(k, i);
	if (!(r >= 0 && r < 1) || !radical_exact(qrt_prime(k), i, r)) {
		fprintf(stderr, "radical k=%u i=%llu: %a\n", k, (unsigned long long)i, r);
		abort();
	}
	if (qrt_radical_inverse_exact(k, i, 0, 0) != r ||
	    qrt_radical_inverse_scrambled(k, i, 0, 5) != r)
		abort();
	{
		float fr = qrt_radical_inverse_f(k, i);
		if (!(fr >= 0 && fr < 1) || qrt_radical_inverse_exact_f(k, i, 0, 0) != fr)
			abort();
		/* the float is the double's value rounded again only when that is
		 * no double rounding: at least it is within a float ulp */
		if (fabs((double)fr - r) > 0x1p-24)
			abort();
	}
	/* Halton: coordinate j is the radical inverse in base prime(j) */
	if (qrt_halton(i, 8, 0, 0, out))
		abort();
	for (j = 0; j < 8; j++)
		if (out[j] != qrt_radical_inverse(j, i))
			abort();
	/* Sobol': XOR of the direction numbers */
	d = k; /* 0..1023 = every dimension */
	x = 0;
	if (qrt_sobol_u32(i & 0xffffffffu, d, &x))
		abort();
	acc = 0;
	for (j = 0; j < 32; j++)
		if ((i >> j) & 1) {
			if (qrt_sobol_u32(UINT64_C(1) << j, d, &y))
				abort();
			acc ^= y;
		}
	if (acc != x) {
		fprintf(stderr, "sobol d=%u i=%llu: %08x, xor of directions %08x\n", d,
			(unsigned long long)(i & 0xffffffffu), x, acc);
		abort();
	}
	r = qrt_sobol(i & 0xffffffffu, d, 0, 0);
	if (r != x * 0x1p-32 || !(r < 1))
		abort();
	if ((i >> 32) && qrt_sobol_u32(i, d, &y) != QRT_ERANGE)
		abort();
	return 0;
}
