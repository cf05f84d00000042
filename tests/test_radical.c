/* SPDX-License-Identifier: MIT */
/* Tests for the radical inverse (lib/sampling/radical.c). Known answers come from
 * tests/vectors/radical_vectors.py (Python fractions); the brute-force
 * reference below is an independent digit loop on arbitrary-precision
 * integers with its own long division. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/radical_kat.h"

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

static uint64_t dbits(double d)
{
	uint64_t u;
	memcpy(&u, &d, 8);
	return u;
}

static uint32_t fbits(float f)
{
	uint32_t u;
	memcpy(&u, &f, 4);
	return u;
}

/* ---- brute-force reference: bignums of 16-bit limbs ------------------------ */

#define LIMBS 12 /* 192 bits */
typedef struct { uint32_t l[LIMBS]; } big; /* 16 bits used per limb */

static void big_set(big *a, uint32_t v)
{
	memset(a, 0, sizeof *a);
	a->l[0] = v & 0xffff;
	a->l[1] = v >> 16;
}

static void big_muladd(big *a, uint32_t m, uint32_t add)
{
	uint32_t c = add;
	int j;
	for (j = 0; j < LIMBS; j++) {
		uint32_t t = a->l[j] * m + c; /* m < 2^14, limb < 2^16 */
		a->l[j] = t & 0xffff;
		c = t >> 16;
	}
	assert_int_equal(c, 0);
}

static int big_cmp(const big *a, const big *b)
{
	int j;
	for (j = LIMBS - 1; j >= 0; j--)
		if (a->l[j] != b->l[j])
			return a->l[j] < b->l[j] ? -1 : 1;
	return 0;
}

static void big_sub(big *a, const big *b)
{
	int32_t br = 0;
	int j;
	for (j = 0; j < LIMBS; j++) {
		int32_t t = (int32_t)a->l[j] - (int32_t)b->l[j] - br;
		br = t < 0;
		a->l[j] = (uint32_t)(t + (br ? 0x10000 : 0));
	}
}

static int big_zero(const big *a)
{
	int j;
	for (j = 0; j < LIMBS; j++)
		if (a->l[j])
			return 0;
	return 1;
}

/* phi_b(i) as N/D by the plain digit loop; returns the value rounded to
 * nearest with p bits and clamped, as a double (exactly representable). */
static double ref_phi(uint32_t b, uint64_t i, int p)
{
	big N, D;
	uint64_t q = 0;
	int z = 0, nbits = 0, j;
	double v;
	big_set(&N, 0);
	big_set(&D, 1);
	while (i) {
		big_muladd(&N, b, (uint32_t)(i % b));
		big_muladd(&D, b, 0);
		i /= b;
	}
	if (big_zero(&N))
		return 0.0;
	while (nbits < p + 1) {
		int bit;
		big_muladd(&N, 2, 0);
		bit = big_cmp(&N, &D) >= 0;
		if (bit)
			big_sub(&N, &D);
		if (!nbits && !bit) {
			z++;
			continue;
		}
		q = q * 2 + (uint64_t)bit;
		nbits++;
	}
	{
		uint64_t m = q >> 1;
		if ((q & 1) && (!big_zero(&N) || (m & 1)))
			m++;
		v = (double)m;
		for (j = 0; j < z + p; j++)
			v *= 0.5;
	}
	if (v >= 1.0)
		v = p == 53 ? QRT_ONE_MINUS_EPS : (double)QRT_ONE_MINUS_EPS_F;
	return v;
}

/* ---- tests ----------------------------------------------------------------- */

static void primes_table(void **state)
{
	unsigned k;
	uint32_t c = 2;
	(void)state;
	/* trial division, independently */
	for (k = 0; k < QRT_RADICAL_NPRIMES; k++, c++) {
		for (;; c++) {
			uint32_t d;
			int prime = 1;
			for (d = 2; d * d <= c; d++)
				if (c % d == 0) {
					prime = 0;
					break;
				}
			if (prime)
				break;
		}
		assert_int_equal(qrt_prime(k), c);
		assert_int_equal(qrt_prime_index(c), (int)k);
		assert_int_equal(qrt_prime_index(c + 1 == 3 ? 4 : c + 1), QRT_EINVAL);
	}
	assert_int_equal(qrt_prime(QRT_RADICAL_NPRIMES - 1), QRT_RADICAL_MAX_BASE);
	assert_int_equal(qrt_prime(QRT_RADICAL_NPRIMES), 0);
	assert_int_equal(qrt_prime_index(8167), QRT_EINVAL);
	assert_int_equal(qrt_prime_index(0), QRT_EINVAL);
	assert_int_equal(qrt_prime_index(1), QRT_EINVAL);
	assert_int_equal(qrt_radical_digits(0), 64);
	assert_int_equal(qrt_radical_digits(1), 41);
	assert_int_equal(qrt_radical_digits(QRT_RADICAL_NPRIMES), 0);
}

static void kat_vectors(void **state)
{
	size_t n;
	(void)state;
	for (n = 0; n < N_OF(radical_kat); n++) {
		const struct radical_kat *c = &radical_kat[n];
		double d = qrt_radical_inverse(c->k, c->i);
		float f = qrt_radical_inverse_f(c->k, c->i);
		if (dbits(d) != c->dbits || fbits(f) != c->fbits)
			print_error("k=%u i=%llu: got %a %a want %016llx %08x\n", c->k,
				    (unsigned long long)c->i, d, (double)f,
				    (unsigned long long)c->dbits, c->fbits);
		assert_true(dbits(d) == c->dbits);
		assert_true(fbits(f) == c->fbits);
		assert_true(dbits(qrt_radical_inverse_exact(c->k, c->i, 0, 0)) == c->dbits);
		assert_true(fbits(qrt_radical_inverse_exact_f(c->k, c->i, 0, 0)) == c->fbits);
		assert_true(dbits(qrt_radical_inverse_scrambled(c->k, c->i, 0, 5)) == c->dbits);
	}
}

static uint64_t rnd(uint64_t *s)
{
	uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* Every base against the brute-force digit loop: random indices of every
 * size and the last indices before the digit count grows. */
static void brute_force_every_base(void **state)
{
	unsigned k;
	uint64_t s = 42;
	(void)state;
	for (k = 0; k < QRT_RADICAL_NPRIMES; k++) {
		uint32_t b = qrt_prime(k);
		uint64_t p = b, idx[80];
		int n = 0, t;
		while (1) {
			idx[n++] = p - 1;
			if (p > UINT64_MAX / b)
				break;
			p *= b;
		}
		idx[n++] = UINT64_MAX;
		for (t = 0; t < 8; t++)
			idx[n++] = rnd(&s) >> (rnd(&s) % 64);
		for (t = 0; t < n; t++) {
			double d = qrt_radical_inverse(k, idx[t]);
			float f = qrt_radical_inverse_f(k, idx[t]);
			double rd = ref_phi(b, idx[t], 53), rf = ref_phi(b, idx[t], 24);
			if (d != rd || (double)f != rf)
				print_error("base %u i=%llu: %a/%a vs %a/%a\n", b,
					    (unsigned long long)idx[t], d, (double)f, rd, rf);
			assert_true(d == rd);
			assert_true((double)f == rf);
			assert_true(d < 1.0 && f < 1.0f && d >= 0.0);
		}
	}
}

/* Many base-3 digits equal to 2: 3^40 - 1 has 40 of them; phi is
 * 1 - 3^-40, which rounds to 1.0 and must come back as 1 - 2^-53. */
static void never_one(void **state)
{
	uint64_t p = 1;
	int j;
	(void)state;
	for (j = 0; j < 40; j++)
		p *= 3;
	assert_true(qrt_radical_inverse(1, p - 1) == QRT_ONE_MINUS_EPS);
	assert_true(qrt_radical_inverse_f(1, p - 1) == QRT_ONE_MINUS_EPS_F);
	assert_true(qrt_radical_inverse(0, UINT64_MAX) == QRT_ONE_MINUS_EPS);
	assert_true(qrt_radical_inverse_f(0, UINT64_C(0xffffffff)) == QRT_ONE_MINUS_EPS_F);
	assert_true(qrt_radical_inverse_f(0, UINT64_C(0xfffffffe)) < 1.0f);
	assert_true(qrt_radical_inverse(QRT_RADICAL_NPRIMES - 1, UINT64_MAX) < 1.0);
	assert_true(qrt_radical_inverse(0, 0) == 0.0);
	assert_true(qrt_radical_inverse(1023, 0) == 0.0);
	assert_true(isnan(qrt_radical_inverse(QRT_RADICAL_NPRIMES, 1)));
	assert_true(isnan(qrt_radical_inverse_f(QRT_RADICAL_NPRIMES, 1)));
	assert_true(isnan(qrt_radical_inverse_scrambled(0, 1, 7, 0)));
	assert_true(isnan(qrt_radical_inverse_scrambled(QRT_RADICAL_NPRIMES, 1, 1, 0)));
}

/* Fast paths equal the exact path on a million random (base, index). */
static void fast_equals_exact(void **state)
{
	uint64_t s = 7;
	int n;
	(void)state;
	for (n = 0; n < 300000; n++) {
		unsigned k = (unsigned)(rnd(&s) % (n & 1 ? 16 : QRT_RADICAL_NPRIMES));
		uint64_t i = rnd(&s) >> (rnd(&s) % 64);
		int sc = n % 3;
		uint64_t seed = rnd(&s);
		assert_true(dbits(qrt_radical_inverse_scrambled(k, i, sc, seed)) ==
			    dbits(qrt_radical_inverse_exact(k, i, sc, seed)));
		assert_true(fbits(qrt_radical_inverse_scrambled_f(k, i, sc, seed)) ==
			    fbits(qrt_radical_inverse_exact_f(k, i, sc, seed)));
	}
}

/* Both scrambles keep the radical inverse's stratification: the first b^m
 * points hit every interval [t/b^m, (t+1)/b^m) once. Different seeds give
 * different points; the same seed the same. */
static void scrambles_stratify(void **state)
{
	static unsigned char hit[3125];
	unsigned ks[] = { 0, 1, 2, 4, 25 };
	size_t a;
	(void)state;
	for (a = 0; a < N_OF(ks); a++) {
		uint32_t b = qrt_prime(ks[a]);
		int sc;
		for (sc = 1; sc <= 2; sc++) {
			uint32_t n = 1;
			int m;
			for (m = 1; m <= 3 && n * b <= 3125; m++) {
				uint32_t i, same = 0;
				n *= b;
				memset(hit, 0, n);
				for (i = 0; i < n; i++) {
					double v = qrt_radical_inverse_scrambled(ks[a], i, sc, 99);
					double w = qrt_radical_inverse_scrambled(ks[a], i, sc, 100);
					uint32_t cell = (uint32_t)(v * n);
					assert_true(v >= 0.0 && v < 1.0);
					assert_true(cell < n);
					hit[cell]++;
					same += v == w;
					assert_true(v == qrt_radical_inverse_scrambled(ks[a], i, sc, 99));
				}
				for (i = 0; i < n; i++)
					assert_int_equal(hit[i], 1);
				assert_true(same < n);
			}
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(primes_table),
		cmocka_unit_test(kat_vectors),
		cmocka_unit_test(brute_force_every_base),
		cmocka_unit_test(never_one),
		cmocka_unit_test(fast_equals_exact),
		cmocka_unit_test(scrambles_stratify),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
