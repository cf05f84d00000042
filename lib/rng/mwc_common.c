/* SPDX-License-Identifier: MIT */
/* Helpers shared by qrt_mwc and qrt_mwcx: see qrti_mwc.h. */
#include "qrti_mwc.h"

uint64_t qrti_splitmix64(uint64_t s)
{
	uint64_t m = s + UINT64_C(0x9e3779b97f4a7c15);
	m = (m ^ (m >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	m = (m ^ (m >> 27)) * UINT64_C(0x94d049bb133111eb);
	return m ^ (m >> 31);
}

/* (u + v) mod p for u, v < p. p may lie within 2^49 of 2^64 (qrt_mwcx),
 * so u + v can overflow: compare against p - v instead of adding first. */
static uint64_t addmod(uint64_t u, uint64_t v, uint64_t p)
{
	return u >= p - v ? u - (p - v) : u + v;
}

uint64_t qrti_mulmod(uint64_t u, uint64_t v, uint64_t p)
{
	/* Double-and-add: 64 rounds, no 128-bit type needed. */
	uint64_t r = 0;
	int bit;
	for (bit = 63; bit >= 0; bit--) {
		r = addmod(r, r, p);
		if ((v >> bit) & 1)
			r = addmod(r, u, p);
	}
	return r;
}

uint64_t qrti_powmod(uint64_t b, uint64_t e, uint64_t p)
{
	uint64_t r = 1;
	while (e) {
		if (e & 1)
			r = qrti_mulmod(r, b, p);
		b = qrti_mulmod(b, b, p);
		e >>= 1;
	}
	return r;
}

double qrti_u01_double(uint32_t u, uint32_t v)
{
	return ((double)(u >> 5) * 67108864.0 + (double)(v >> 6)) *
	       (1.0 / 9007199254740992.0);
}

float qrti_u01_float(uint32_t u)
{
	/* 24 bits are exact in a float, so the largest value is 1 - 2^-24. */
	return (float)(u >> 8) * (1.0f / 16777216.0f);
}

uint32_t qrti_bounded(uint32_t (*next)(void *), void *g, uint32_t n)
{
	uint64_t m = (uint64_t)next(g) * n;
	uint32_t lo = (uint32_t)m;
	if (lo < n) {
		uint32_t threshold = (uint32_t)(-n) % n; /* 2^32 mod n */
		while (lo < threshold) {
			m = (uint64_t)next(g) * n;
			lo = (uint32_t)m;
		}
	}
	return (uint32_t)(m >> 32);
}
