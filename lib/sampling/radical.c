/* SPDX-License-Identifier: MIT */
/* Radical inverse, plain and scrambled: see qrt/radical.h; Halton and
 * Hammersley points: see qrt/sequences.h. */
#include "qrt/radical.h"
#include "qrt/sequences.h"
#include "qrti_sampling.h"
#include "radical_tables.h"

#include <float.h>

/* One correctly rounded double division replaces the integer path where
 * the FPU rounds divisions to double once (see small_ratio()). */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0 && !defined(QRT_NO_FDIV)
#define QRTI_FDIV_PATH 1
#endif

/*
 * How the results stay exact. phi_b(i) = N / b^n is a rational; for an odd
 * base it is never a dyadic number (except 0), so it never lies exactly on a
 * rounding boundary, but it can lie arbitrarily close to one. Summing digit
 * contributions in floating point (the usual digit loop) rounds at every
 * step and can round the final value the wrong way, or up to 1.0 when many
 * base-3 digits are 2. Instead the digits are summed as 128-bit fixed-point
 * weights floor(2^128 / b^(t+1)): the sum S is below the true 2^128*phi by
 * less than E = (sum of the digit values) + 1 units. If S and S + E round to
 * the same double (or float), that is the correctly rounded phi; otherwise
 * (about once in 2^60 for values not tiny, and for phi < 2^-50, i.e. indices
 * whose low digits are all zero) an exact long division N / b^n decides.
 */

uint32_t qrt_prime(unsigned k)
{
	return k < QRT_RADICAL_NPRIMES ? qrti_primes[k] : 0;
}

int qrt_prime_index(uint32_t base)
{
	unsigned lo = 0, hi = QRT_RADICAL_NPRIMES;
	while (lo < hi) {
		unsigned mid = (lo + hi) / 2;
		if (qrti_primes[mid] < base)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (lo < QRT_RADICAL_NPRIMES && qrti_primes[lo] == base)
		return (int)lo;
	return QRT_EINVAL;
}

unsigned qrt_radical_digits(unsigned k)
{
	return k < QRT_RADICAL_NPRIMES ? qrti_radical_bases[k].ndigits : 0;
}

/* ---- exact helpers ------------------------------------------------------- */

double qrti_ldexp_neg(uint64_t m, unsigned s)
{
	return (double)m * qrti_pow2m[s];
}

uint64_t qrti_round128(uint64_t hi, uint64_t lo, int sticky, unsigned p, int *shift)
{
	unsigned L = hi ? 64 + qrti_bitlen64(hi) : qrti_bitlen64(lo);
	uint64_t m;
	int sh;
	int rb, st;
	if (L <= p) {
		/* fits: exact unless sticky, which only matters below p bits */
		*shift = 0;
		return lo;
	}
	sh = (int)(L - p);
	/* m = X >> sh, round bit = bit sh-1, sticky = bits below */
	if (sh >= 64) {
		m = hi >> (sh - 64);
		rb = (int)((sh - 65 >= 0) ? (hi >> (sh - 65)) & 1 : (lo >> 63) & 1);
		if (sh - 65 >= 0)
			st = (sh - 65 > 0 && (hi & ((UINT64_C(1) << (sh - 65)) - 1)) != 0) ||
			     lo != 0;
		else
			st = (lo & ((UINT64_C(1) << 63) - 1)) != 0;
	} else {
		m = (lo >> sh) | (sh ? hi << (64 - sh) : 0);
		rb = (int)((lo >> (sh - 1)) & 1);
		st = sh > 1 && (lo & ((UINT64_C(1) << (sh - 1)) - 1)) != 0;
	}
	st = st || sticky;
	if (rb && (st || (m & 1)))
		m++;
	if (m >> p) {
		m >>= 1;
		sh++;
	}
	*shift = sh;
	return m;
}

double qrti_fix_to_double(uint64_t m, int shift)
{
	double v = qrti_ldexp_neg(m, (unsigned)(128 - shift));
	/* a value that rounded up to 1.0 becomes the largest double below 1 */
	return v < 1.0 ? v : QRT_ONE_MINUS_EPS;
}

float qrti_fix_to_float(uint64_t m, int shift)
{
	/* m < 2^25 and the scale is a power of two: exact in double, and the
	 * conversion to float is exact too (no double rounding). */
	float v = (float)qrti_ldexp_neg(m, (unsigned)(128 - shift));
	return v < 1.0f ? v : QRT_ONE_MINUS_EPS_F;
}

uint64_t qrti_divfrac64(uint64_t num, uint64_t den, int *inexact)
{
	uint64_t q = 0, r = num;
	int b;
	if (den >> 32 == 0) {
		uint64_t qh = (r << 32) / den;
		r = (r << 32) % den;
		q = (qh << 32) | ((r << 32) / den);
		r = (r << 32) % den;
		*inexact = r != 0;
		return q;
	}
	for (b = 63; b >= 0; b--) {
		uint64_t top = r >> 63;
		r <<= 1;
		if (top || r >= den) {
			r -= den;
			q |= UINT64_C(1) << b;
		}
	}
	*inexact = r != 0;
	return q;
}

double qrti_ratio_double(uint64_t num, uint64_t den)
{
	int inexact, shift;
	unsigned sh;
	uint64_t m, q;
	if (num == 0)
		return 0.0;
#ifdef QRTI_FDIV_PATH
	if ((den >> 53) == 0) {
		double v = (double)num / (double)den; /* both exact: one rounding */
		return v < 1.0 ? v : QRT_ONE_MINUS_EPS;
	}
#endif
	/* scale num up to just below den so q = floor(num 2^(64+sh) / den) has
	 * at least 63 significant bits: value = q * 2^-(64+sh) */
	sh = qrti_bitlen64(den) - qrti_bitlen64(num);
	if (sh > 0)
		sh--;
	q = qrti_divfrac64(num << sh, den, &inexact);
	m = qrti_round128(0, q, inexact, 53, &shift);
	return qrti_fix_to_double(m, shift + 64 - (int)sh);
}

/* ---- 128-bit fixed-point accumulation --------------------------------- */

struct acc {
	uint64_t a0, a1, a2, a3; /* 32-bit limbs of S, least significant first */
	uint64_t err;            /* S <= 2^128 phi < S + err */
};

static inline void acc_add(struct acc *A, uint32_t r, const uint64_t w[2])
{
	A->a0 += (uint64_t)r * (uint32_t)w[1];
	A->a1 += (uint64_t)r * (uint32_t)(w[1] >> 32);
	A->a2 += (uint64_t)r * (uint32_t)w[0];
	A->a3 += (uint64_t)r * (uint32_t)(w[0] >> 32);
	A->err += r;
}

/* Normalizes the limbs to (hi, lo); returns 1 on overflow past 2^128. */
static inline int acc_get(const struct acc *A, uint64_t add, uint64_t *hi, uint64_t *lo)
{
	uint64_t c0 = A->a0 + (add & 0xffffffffu);
	uint64_t c1 = A->a1 + (add >> 32) + (c0 >> 32);
	uint64_t c2 = A->a2 + (c1 >> 32);
	uint64_t c3 = A->a3 + (c2 >> 32);
	*lo = (c0 & 0xffffffffu) | (c1 << 32);
	*hi = (c2 & 0xffffffffu) | (c3 << 32);
	return (c3 >> 32) != 0;
}

/* Decides the rounding from S and S + err; 0 when they disagree. */
static int acc_round(const struct acc *A, unsigned p, uint64_t *m, int *shift)
{
	uint64_t hi, lo, hi2, lo2, m1, m2;
	int s1, s2;
	acc_get(A, 0, &hi, &lo);
	if (acc_get(A, A->err, &hi2, &lo2)) {
		/* the upper bound reaches 1: both bounds must round to 1.0 */
		m1 = qrti_round128(hi, lo, 1, p, &s1);
		if (m1 == (UINT64_C(1) << (p - 1)) && s1 == 129 - (int)p) {
			*m = m1;
			*shift = s1;
			return 1;
		}
		return 0;
	}
	if (hi == 0 && (lo >> 63) == 0 && hi2 == 0)
		return 0; /* too small for 128-bit fixed point with this error */
	m1 = qrti_round128(hi, lo, 1, p, &s1);
	m2 = qrti_round128(hi2, lo2, 1, p, &s2);
	if (m1 != m2 || s1 != s2)
		return 0;
	*m = m1;
	*shift = s1;
	return 1;
}

/*
 * The common case of acc_round(), inline: S has its top bit in the high
 * word. T = the top 64 bits of S, F = the 64 bits below; the error E (in
 * units of S's last bit) moves F by E << (64 - L). Both ends round to the
 * same p-bit mantissa -> decided; anything unusual -> 0 (slow path).
 */
static inline int acc_round_fast(const struct acc *A, unsigned p, uint64_t *m, unsigned *scale)
{
	uint64_t c0 = A->a0, c1 = A->a1 + (c0 >> 32), c2 = A->a2 + (c1 >> 32),
		 c3 = A->a3 + (c2 >> 32);
	uint64_t lo = (c0 & 0xffffffffu) | (c1 << 32), hi = (c2 & 0xffffffffu) | (c3 << 32);
	uint64_t T, F, F2, T2, E, half, mask, m1, m2;
	unsigned L, s = 64 - p;
	if ((hi >> 44) == 0)
		return 0; /* phi < 2^-20: leave it to the careful path */
	L = qrti_bitlen64(hi);
	T = L == 64 ? hi : (hi << (64 - L)) | (lo >> L);
	F = L == 64 ? lo : lo << (64 - L);
	E = A->err << (64 - L); /* err < 2^20, 64 - L <= 20: no overflow */
	F2 = F + E;
	T2 = T + (F2 < F);
	if (T2 < T)
		return 0; /* S + err reaches 2^128 */
	half = UINT64_C(1) << (s - 1);
	mask = (UINT64_C(1) << s) - 1;
	/* the true value is never a tie (odd base), so > half rounds up, and
	 * "== half with nothing below" can only be the lower bound */
	m1 = (T >> s) + ((T & mask) > half || ((T & mask) == half && F != 0));
	m2 = (T2 >> s) + ((T2 & mask) > half || ((T2 & mask) == half && F2 != 0));
	if (m1 != m2 || ((T & mask) == half && F == 0))
		return 0;
	*m = m1;
	*scale = 128 - L - s; /* value = m * 2^-(128 - L - s) */
	return 1;
}

/* ---- scrambling ---------------------------------------------------------- */

/* Digit j of the scrambled expansion. h is the running prefix hash (Owen). */
static inline uint32_t scramble_digit(uint32_t d, uint32_t b, unsigned j, int scramble,
				      uint64_t seed, uint64_t *h)
{
	if (scramble == QRT_SCRAMBLE_PERMUTE) {
		return qrti_permute(d, b, qrti_hash2(seed ^ ((uint64_t)b << 32), j));
	} else if (scramble == QRT_SCRAMBLE_OWEN) {
		uint64_t z = qrti_splitmix64_mix(*h);
		uint32_t a = b > 2 ? 1u + (uint32_t)((z & 0xffffffffu) % (b - 1)) : 1u;
		uint32_t c = (uint32_t)((z >> 32) % b);
		*h = qrti_hash2(*h, (uint64_t)d + 1);
		return (uint32_t)(((uint64_t)a * d + c) % b);
	}
	return d;
}

static inline uint64_t owen_root(uint64_t seed, uint32_t b)
{
	return qrti_hash2(seed, (uint64_t)b * UINT64_C(0x100000001b3));
}

/* ---- exact reference -------------------------------------------------------- */

/*
 * N = sum d'_j b^(J-1-j) and D = b^J as 128-bit numbers, then the quotient
 * bits by restoring long division. Returns the mantissa and shift as
 * qrti_round128() does.
 */
static uint64_t exact_round(unsigned k, uint64_t i, int scramble, uint64_t seed,
			    unsigned p, int *shift)
{
	uint32_t b = qrti_primes[k];
	unsigned J = qrti_radical_bases[k].ndigits, j, nbits, z;
	uint64_t nh = 0, nl = 0, dh = 0, dl = 1, h = owen_root(seed, b), q = 0;
	for (j = 0; j < J; j++) {
		uint32_t d = scramble_digit((uint32_t)(i % b), b, j, scramble, seed, &h);
		uint64_t t0, t1, t2, t3;
		i /= b;
		/* N = N*b + d, D = D*b in 32-bit limbs */
		t0 = (nl & 0xffffffffu) * b + d;
		t1 = (nl >> 32) * b + (t0 >> 32);
		t2 = (nh & 0xffffffffu) * b + (t1 >> 32);
		t3 = (nh >> 32) * b + (t2 >> 32);
		nl = (t0 & 0xffffffffu) | (t1 << 32);
		nh = (t2 & 0xffffffffu) | (t3 << 32);
		t0 = (dl & 0xffffffffu) * b;
		t1 = (dl >> 32) * b + (t0 >> 32);
		t2 = (dh & 0xffffffffu) * b + (t1 >> 32);
		t3 = (dh >> 32) * b + (t2 >> 32);
		dl = (t0 & 0xffffffffu) | (t1 << 32);
		dh = (t2 & 0xffffffffu) | (t3 << 32);
	}
	if (nh == 0 && nl == 0) {
		*shift = 0;
		return 0;
	}
	/* bits of N/D after the point: skip z leading zeros, keep p + 1 bits */
	z = 0;
	nbits = 0;
	while (nbits < p + 1) {
		int bit;
		nh = (nh << 1) | (nl >> 63); /* N < D < 2^127: no overflow */
		nl <<= 1;
		bit = nh > dh || (nh == dh && nl >= dl);
		if (bit) {
			uint64_t borrow = nl < dl;
			nl -= dl;
			nh -= dh + borrow;
		}
		if (nbits == 0 && !bit) {
			z++;
			continue;
		}
		q = (q << 1) | (uint64_t)bit;
		nbits++;
	}
	{
		/* q holds p+1 bits; the value is q * 2^-(z + p + 1) */
		uint64_t m = q >> 1;
		int st = nh != 0 || nl != 0;
		if ((q & 1) && (st || (m & 1)))
			m++;
		/* express as m * 2^(shift - 128): shift - 128 = -(z + p) */
		*shift = 128 - (int)(z + p);
		if (m >> p) {
			m >>= 1;
			(*shift)++;
		}
		return m;
	}
}

double qrt_radical_inverse_exact(unsigned k, uint64_t i, int scramble, uint64_t seed)
{
	int shift;
	uint64_t m;
	if (k >= QRT_RADICAL_NPRIMES || scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return 0.0 / 0.0;
	m = exact_round(k, i, scramble, seed, 53, &shift);
	return m ? qrti_fix_to_double(m, shift) : 0.0;
}

float qrt_radical_inverse_exact_f(unsigned k, uint64_t i, int scramble, uint64_t seed)
{
	int shift;
	uint64_t m;
	if (k >= QRT_RADICAL_NPRIMES || scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return 0.0f / 0.0f;
	m = exact_round(k, i, scramble, seed, 24, &shift);
	return m ? qrti_fix_to_float(m, shift) : 0.0f;
}

/* ---- fast paths ------------------------------------------------------------ */

static inline uint64_t bitrev64(uint64_t x)
{
	x = ((x >> 1) & UINT64_C(0x5555555555555555)) | ((x & UINT64_C(0x5555555555555555)) << 1);
	x = ((x >> 2) & UINT64_C(0x3333333333333333)) | ((x & UINT64_C(0x3333333333333333)) << 2);
	x = ((x >> 4) & UINT64_C(0x0f0f0f0f0f0f0f0f)) | ((x & UINT64_C(0x0f0f0f0f0f0f0f0f)) << 4);
	x = ((x >> 8) & UINT64_C(0x00ff00ff00ff00ff)) | ((x & UINT64_C(0x00ff00ff00ff00ff)) << 8);
	x = ((x >> 16) & UINT64_C(0x0000ffff0000ffff)) | ((x & UINT64_C(0x0000ffff0000ffff)) << 16);
	return (x >> 32) | (x << 32);
}

/* Sums the plain digits of i chunk by chunk. */
static inline void plain_sum(unsigned k, uint64_t i, struct acc *A)
{
	const struct qrti_radical_base *B = &qrti_radical_bases[k];
	const uint64_t(*w)[2] = qrti_radical_recip + B->recip_off;
	const uint16_t *rev = qrti_radical_rev + B->rev_off;
	uint32_t cb = B->chunk_base;
	unsigned kc = B->chunk, t = kc - 1;
	A->a0 = A->a1 = A->a2 = A->a3 = 0;
	A->err = 1;
	while (i >> 32) {
		uint32_t c = (uint32_t)(i % cb);
		i /= cb;
		acc_add(A, kc > 1 ? rev[c] : c, w[t]);
		t += kc;
	}
	{
		uint32_t i32 = (uint32_t)i; /* 32-bit division is cheaper */
		while (i32) {
			uint32_t c = i32 % cb;
			i32 /= cb;
			acc_add(A, kc > 1 ? rev[c] : c, w[t]);
			t += kc;
		}
	}
}

static inline void scrambled_sum(unsigned k, uint64_t i, int scramble, uint64_t seed,
				 struct acc *A)
{
	const struct qrti_radical_base *B = &qrti_radical_bases[k];
	const uint64_t(*w)[2] = qrti_radical_recip + B->recip_off;
	uint32_t b = qrti_primes[k];
	unsigned j, J = B->ndigits;
	uint64_t h = owen_root(seed, b);
	A->a0 = A->a1 = A->a2 = A->a3 = 0;
	A->err = 1;
	for (j = 0; j < J; j++) {
		uint32_t d = scramble_digit((uint32_t)(i % b), b, j, scramble, seed, &h);
		i /= b;
		acc_add(A, d, w[j]);
	}
}

/* r / 2^64 (exact, dyadic) rounded to nearest even with p bits. */
static inline uint64_t base2_round(uint64_t r, unsigned p, unsigned *scale)
{
	unsigned L = qrti_bitlen64(r), sh;
	uint64_t m, rest, half;
	if (L <= p) {
		*scale = 64;
		return r;
	}
	sh = L - p;
	m = r >> sh;
	rest = r & ((UINT64_C(1) << sh) - 1);
	half = UINT64_C(1) << (sh - 1);
	m += rest > half || (rest == half && (m & 1));
	*scale = 64 - sh;
	return m;
}

/*
 * Where the FPU evaluates double arithmetic in double (FLT_EVAL_METHOD 0:
 * SSE2, ARM, ...), IEEE division is correctly rounded, so for small indices
 * phi = R / B^m with R and B^m exact integers below 2^53 needs one
 * division. On x87 (FLT_EVAL_METHOD 2) the quotient would be rounded to
 * 64 bits first and then to 53 (double rounding), so that build always
 * takes the integer path.
 */
#ifdef QRTI_FDIV_PATH
#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 qrti_u128;
/* floor(n / chunk_base) for n < 2^32 by one multiply (see the table). */
#define CHUNK_DIV(n, magic, cb) ((uint32_t)(((qrti_u128)(n) * (magic)) >> 64))
#else
#define CHUNK_DIV(n, magic, cb) ((n) / (cb))
#endif
/* phi as R / D for i < 2^40 (then D = B^m < 2^52). */
static inline void small_ratio(unsigned k, uint64_t i, uint64_t *R, uint64_t *D)
{
	const struct qrti_radical_base *B = &qrti_radical_bases[k];
	const uint16_t *rev = qrti_radical_rev + B->rev_off;
	uint32_t cb = B->chunk_base;
	uint64_t r = 0, d = 1;
	int table = B->chunk > 1;
	while (i >> 32) {
		uint32_t c = (uint32_t)(i % cb);
		i /= cb;
		r = r * cb + (table ? rev[c] : c);
		d *= cb;
	}
	{
		uint32_t i32 = (uint32_t)i;
		uint64_t magic = qrti_radical_chunk_magic[k];
		(void)magic;
		while (i32) {
			uint32_t q = CHUNK_DIV(i32, magic, cb);
			uint32_t c = i32 - q * cb;
			i32 = q;
			r = r * cb + (table ? rev[c] : c);
			d *= cb;
		}
	}
	*R = r;
	*D = d;
}

static inline int float_midpoint(double q)
{
	union { double d; uint64_t u; } v;
	v.d = q;
	/* the 29 mantissa bits a float drops are exactly 100...0 */
	return (v.u & UINT64_C(0x1fffffff)) == UINT64_C(0x10000000);
}
#endif

static double base2_double(uint64_t r)
{
	unsigned s;
	uint64_t m = base2_round(r, 53, &s);
	double v = qrti_ldexp_neg(m, s);
	return v < 1.0 ? v : QRT_ONE_MINUS_EPS;
}

static float base2_float(uint64_t r)
{
	unsigned s;
	uint64_t m = base2_round(r, 24, &s);
	float v = (float)qrti_ldexp_neg(m, s);
	return v < 1.0f ? v : QRT_ONE_MINUS_EPS_F;
}

double qrt_radical_inverse(unsigned k, uint64_t i)
{
	struct acc A;
	uint64_t m;
	int shift;
	if (k == 0)
		return base2_double(bitrev64(i));
	if (k >= QRT_RADICAL_NPRIMES)
		return 0.0 / 0.0;
	if (i == 0)
		return 0.0;
#ifdef QRTI_FDIV_PATH
	if ((i >> 40) == 0) {
		uint64_t R, D;
		small_ratio(k, i, &R, &D);
		return (double)R / (double)D; /* correctly rounded, < 1 - 2^-52 */
	}
#endif
	plain_sum(k, i, &A);
	{
		unsigned sc;
		if (acc_round_fast(&A, 53, &m, &sc)) {
			double v = qrti_ldexp_neg(m, sc);
			return v < 1.0 ? v : QRT_ONE_MINUS_EPS;
		}
	}
	if (acc_round(&A, 53, &m, &shift))
		return qrti_fix_to_double(m, shift);
	return qrt_radical_inverse_exact(k, i, QRT_SCRAMBLE_NONE, 0);
}

float qrt_radical_inverse_f(unsigned k, uint64_t i)
{
	struct acc A;
	uint64_t m;
	int shift;
	if (k == 0)
		return qrt_radical_inverse2_f(i);
	if (k >= QRT_RADICAL_NPRIMES)
		return 0.0f / 0.0f;
	if (i == 0)
		return 0.0f;
#ifdef QRTI_FDIV_PATH
	if ((i >> 40) == 0) {
		uint64_t R, D;
		double q;
		small_ratio(k, i, &R, &D);
		q = (double)R / (double)D;
		/* rounding q to float is the correct rounding of R/D unless q is
		 * itself a float midpoint (then R/D could lie on either side) */
		if (!float_midpoint(q)) {
			float f = (float)q;
			return f < 1.0f ? f : QRT_ONE_MINUS_EPS_F;
		}
	}
#endif
	plain_sum(k, i, &A);
	{
		unsigned sc;
		if (acc_round_fast(&A, 24, &m, &sc)) {
			float v = (float)qrti_ldexp_neg(m, sc);
			return v < 1.0f ? v : QRT_ONE_MINUS_EPS_F;
		}
	}
	if (acc_round(&A, 24, &m, &shift))
		return qrti_fix_to_float(m, shift);
	return qrt_radical_inverse_exact_f(k, i, QRT_SCRAMBLE_NONE, 0);
}

/* Base 2 scrambles work on all 64 bits at once. */
static uint64_t base2_scrambled(uint64_t i, int scramble, uint64_t seed)
{
	uint64_t r = bitrev64(i);
	if (scramble == QRT_SCRAMBLE_PERMUTE) {
		/* a permutation of {0,1} per position is a flip or not: xor */
		uint64_t x = 0;
		unsigned j;
		for (j = 0; j < 64; j++)
			x |= (uint64_t)qrti_permute(0, 2, qrti_hash2(seed ^ ((uint64_t)2 << 32), j))
			     << (63 - j);
		r ^= x;
	} else if (scramble == QRT_SCRAMBLE_OWEN) {
		uint64_t h = owen_root(seed, 2), out = 0;
		unsigned j;
		for (j = 0; j < 64; j++) {
			uint32_t d = (uint32_t)(i >> j) & 1u;
			out |= (uint64_t)scramble_digit(d, 2, j, scramble, seed, &h) << (63 - j);
		}
		r = out;
	}
	return r;
}

double qrt_radical_inverse_scrambled(unsigned k, uint64_t i, int scramble, uint64_t seed)
{
	struct acc A;
	uint64_t m;
	int shift;
	if (k >= QRT_RADICAL_NPRIMES || scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return 0.0 / 0.0;
	if (scramble == QRT_SCRAMBLE_NONE)
		return qrt_radical_inverse(k, i);
	if (k == 0)
		return base2_double(base2_scrambled(i, scramble, seed));
	scrambled_sum(k, i, scramble, seed, &A);
	{
		unsigned sc;
		if (acc_round_fast(&A, 53, &m, &sc)) {
			double v = qrti_ldexp_neg(m, sc);
			return v < 1.0 ? v : QRT_ONE_MINUS_EPS;
		}
	}
	if (acc_round(&A, 53, &m, &shift))
		return qrti_fix_to_double(m, shift);
	return qrt_radical_inverse_exact(k, i, scramble, seed);
}

float qrt_radical_inverse_scrambled_f(unsigned k, uint64_t i, int scramble, uint64_t seed)
{
	struct acc A;
	uint64_t m;
	int shift;
	if (k >= QRT_RADICAL_NPRIMES || scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return 0.0f / 0.0f;
	if (scramble == QRT_SCRAMBLE_NONE)
		return qrt_radical_inverse_f(k, i);
	if (k == 0)
		return base2_float(base2_scrambled(i, scramble, seed));
	scrambled_sum(k, i, scramble, seed, &A);
	{
		unsigned sc;
		if (acc_round_fast(&A, 24, &m, &sc)) {
			float v = (float)qrti_ldexp_neg(m, sc);
			return v < 1.0f ? v : QRT_ONE_MINUS_EPS_F;
		}
	}
	if (acc_round(&A, 24, &m, &shift))
		return qrti_fix_to_float(m, shift);
	return qrt_radical_inverse_exact_f(k, i, scramble, seed);
}

/* ---- Halton and Hammersley (here so the radical inverse inlines) ---------- */

int qrt_halton(uint64_t i, unsigned dims, int scramble, uint64_t seed, double *out)
{
	unsigned d;
	if (!out || dims == 0 || dims > QRT_HALTON_MAX_DIM || scramble < 0 ||
	    scramble > QRT_SCRAMBLE_OWEN)
		return QRT_EINVAL;
	if (scramble == QRT_SCRAMBLE_NONE)
		for (d = 0; d < dims; d++)
			out[d] = qrt_radical_inverse(d, i);
	else
		for (d = 0; d < dims; d++)
			out[d] = qrt_radical_inverse_scrambled(d, i, scramble, seed + d);
	return QRT_OK;
}

int qrt_hammersley(uint64_t i, uint64_t n, unsigned dims, int scramble, uint64_t seed,
		   double *out)
{
	if (!out || n == 0 || i >= n || dims == 0 || dims > QRT_HAMMERSLEY_MAX_DIM ||
	    scramble < 0 || scramble > QRT_SCRAMBLE_OWEN)
		return QRT_EINVAL;
	out[0] = qrti_ratio_double(i, n);
	if (dims > 1)
		return qrt_halton(i, dims - 1, scramble, seed, out + 1);
	return QRT_OK;
}
