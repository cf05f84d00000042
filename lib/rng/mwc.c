/* SPDX-License-Identifier: MIT */
/* Multiply-with-carry generator: see qrt/mwc.h and docs/mwc.md. */
#include "qrt/mwc.h"
#include "qrti_mwc.h"

#define MASK32 UINT64_C(0xffffffff)

static uint64_t state_z(const qrt_mwc *g)
{
	return ((uint64_t)g->c << 32) | g->x;
}

static void set_z(qrt_mwc *g, uint64_t z)
{
	g->x = (uint32_t)(z & MASK32);
	g->c = (uint32_t)(z >> 32);
}

int qrt_mwc_seed(qrt_mwc *g, uint32_t x, uint32_t c)
{
	if (!g)
		return QRT_EINVAL;
	if (c >= QRT_MWC_A)
		return QRT_ERANGE;
	if ((x == 0 && c == 0) || (x == UINT32_MAX && c == QRT_MWC_A - 1))
		return QRT_EDEGENERATE;
	g->x = x;
	g->c = c;
	return 0;
}

void qrt_mwc_seed64(qrt_mwc *g, uint64_t s)
{
	set_z(g, 1 + qrti_splitmix64(s) % (QRT_MWC_P - 1));
}

uint32_t qrt_mwc_u32(qrt_mwc *g)
{
	return qrt_mwc_next(g);
}

static uint32_t next_cb(void *g)
{
	return qrt_mwc_next((qrt_mwc *)g);
}

double qrt_mwc_double(qrt_mwc *g)
{
	uint32_t u = qrt_mwc_next(g);
	return qrti_u01_double(u, qrt_mwc_next(g));
}

float qrt_mwc_float(qrt_mwc *g)
{
	return qrti_u01_float(qrt_mwc_next(g));
}

int qrt_mwc_bounded(qrt_mwc *g, uint32_t n, uint32_t *out)
{
	if (!g || !out || n == 0)
		return QRT_EINVAL;
	*out = qrti_bounded(next_cb, g, n);
	return 0;
}

uint64_t qrt_mwc_mulmod(uint64_t u, uint64_t v)
{
	return qrti_mulmod(u, v, QRT_MWC_P);
}

uint64_t qrt_mwc_powmod(uint64_t base, uint64_t e)
{
	return qrti_powmod(base, e, QRT_MWC_P);
}

void qrt_mwc_jump(qrt_mwc *g, uint64_t k)
{
	/* Exponents live modulo the period; reducing keeps the loop short. */
	set_z(g, qrt_mwc_mulmod(qrt_mwc_powmod(QRT_MWC_A, k % QRT_MWC_PERIOD),
				state_z(g)));
}

int qrt_mwc_stream(qrt_mwc *g, const qrt_mwc *base, uint32_t i)
{
	if (!g || !base)
		return QRT_EINVAL;
	if (i >= QRT_MWC_STREAMS)
		return QRT_ERANGE;
	*g = *base;
	qrt_mwc_jump(g, (uint64_t)i << QRT_MWC_STREAM_LOG2_SPACING);
	return 0;
}
