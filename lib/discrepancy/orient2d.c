/* SPDX-License-Identifier: MIT */
/* Exact orientation predicate: see qrt/discrepancy.h (qrt_orient2d). */
#include <math.h>
#include <string.h>

#include "qrt/discrepancy.h"
#include "qrti_discrepancy.h"

/*
 * The floating filter is Shewchuk's stage A with a looser bound (4 eps
 * instead of 3 eps + 16 eps^2) so that it also holds under x87 double
 * rounding (-m32), where every operation may err by slightly more than half
 * an ulp. Below 2^-960 products can be subnormal and lose their relative
 * error bound, so tiny determinants always take the exact path.
 *
 * The exact path does not use error-free floating transformations (two-sum,
 * two-product), which double rounding breaks. It writes each coordinate as
 * M * 2^E (M < 2^53 an integer, E >= -1074), expands the determinant into
 * its six products +-Ma*Mb*2^(Ea+Eb), and adds them as integers in a
 * 2304-bit fixed-point accumulator: for |v| <= 1 every E is in
 * [-1074, -52], so the shifted terms span at most 2044 + 106 bits.
 */

#define LIMBS 72

static void split(double v, uint64_t *m, int *e, int *neg)
{
	uint64_t bits;
	int ex;
	memcpy(&bits, &v, sizeof bits);
	*neg = (int)(bits >> 63);
	ex = (int)((bits >> 52) & 0x7ff);
	*m = bits & ((UINT64_C(1) << 52) - 1);
	if (ex == 0) {
		*e = -1074;
	} else {
		*m |= UINT64_C(1) << 52;
		*e = ex - 1075;
	}
}

struct term {
	uint32_t p[4]; /* the 106-bit product, little-endian limbs */
	int shift;     /* its exponent + 2148 */
	int neg;
	int zero;
};

static void mul(struct term *t, double x, double y, int sign)
{
	uint64_t a, b, a0, a1, b0, b1, p00, p01, p10, p11, c;
	int ea, eb, na, nb;
	split(x, &a, &ea, &na);
	split(y, &b, &eb, &nb);
	t->zero = (a == 0 || b == 0);
	t->neg = (na ^ nb) ^ (sign < 0);
	t->shift = ea + eb + 2148;
	a0 = a & 0xffffffffu;
	a1 = a >> 32;
	b0 = b & 0xffffffffu;
	b1 = b >> 32;
	p00 = a0 * b0;
	p01 = a0 * b1;
	p10 = a1 * b0;
	p11 = a1 * b1;
	t->p[0] = (uint32_t)p00;
	c = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
	t->p[1] = (uint32_t)c;
	c = (c >> 32) + (p01 >> 32) + (p10 >> 32) + (p11 & 0xffffffffu);
	t->p[2] = (uint32_t)c;
	c = (c >> 32) + (p11 >> 32);
	t->p[3] = (uint32_t)c;
}

static void add_shifted(uint32_t *acc, const struct term *t, int shift)
{
	int q = shift / 32, r = shift % 32, k;
	uint64_t carry = 0;
	uint32_t limb[5];
	for (k = 0; k < 5; k++) {
		uint64_t lo = k < 4 ? t->p[k] : 0;
		uint64_t prev = k > 0 ? t->p[k - 1] : 0;
		limb[k] = (uint32_t)(r ? ((lo << r) | (prev >> (32 - r))) : lo);
	}
	for (k = 0; q + k < LIMBS; k++) {
		uint64_t s = (uint64_t)acc[q + k] + carry + (k < 5 ? limb[k] : 0);
		acc[q + k] = (uint32_t)s;
		carry = s >> 32;
		if (k >= 5 && carry == 0)
			break;
	}
}

static int exact_sign(const double *a, const double *b, const double *c)
{
	/* (bx-ax)(cy-ay) - (by-ay)(cx-ax), the ax*ay terms cancelled */
	struct term t[6];
	uint32_t pos[LIMBS], neg[LIMBS];
	int i, smin = 1 << 30;
	mul(&t[0], b[0], c[1], +1);
	mul(&t[1], b[0], a[1], -1);
	mul(&t[2], a[0], c[1], -1);
	mul(&t[3], b[1], c[0], -1);
	mul(&t[4], b[1], a[0], +1);
	mul(&t[5], a[1], c[0], +1);
	for (i = 0; i < 6; i++)
		if (!t[i].zero && t[i].shift < smin)
			smin = t[i].shift;
	memset(pos, 0, sizeof pos);
	memset(neg, 0, sizeof neg);
	for (i = 0; i < 6; i++)
		if (!t[i].zero)
			add_shifted(t[i].neg ? neg : pos, &t[i], t[i].shift - smin);
	for (i = LIMBS - 1; i >= 0; i--)
		if (pos[i] != neg[i])
			return pos[i] > neg[i] ? 1 : -1;
	return 0;
}

int qrt_orient2d(const double *a, const double *b, const double *c)
{
	int s = qrti_orient_filter(a, b, c);
	return s ? s : exact_sign(a, b, c);
}
