/* SPDX-License-Identifier: MIT */
/* Private helpers shared by the multiply-with-carry generators (qrt_mwc,
 * qrt_mwcx). Not installed; definitions in lib/rng/mwc_common.c. */
#ifndef QRTI_MWC_H
#define QRTI_MWC_H

#include <stdint.h>

/* One SplitMix64 output step (add the golden gamma, then the finalizer):
 * spreads nearby seeds over the whole cycle; 0 does not map to 0. */
uint64_t qrti_splitmix64(uint64_t s);

/* (u * v) mod p and (b^e) mod p for u, v, b < p < 2^64, in plain C99. */
uint64_t qrti_mulmod(uint64_t u, uint64_t v, uint64_t p);
uint64_t qrti_powmod(uint64_t b, uint64_t e, uint64_t p);

/* [0,1) from 32-bit outputs: 53 bits from two, 24 bits from one. */
double qrti_u01_double(uint32_t u, uint32_t v);
float qrti_u01_float(uint32_t u);

/* Lemire's unbiased [0, n) for n > 0, drawing from next(g). */
uint32_t qrti_bounded(uint32_t (*next)(void *), void *g, uint32_t n);

#endif
