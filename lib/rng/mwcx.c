/* SPDX-License-Identifier: MIT */
/* Multiply-with-carry with output mixing: see qrt/mwcx.h and docs/mwc.md. */
#include "qrt/mwcx.h"
#include "qrti_mwc.h"

#define MASK32 UINT64_C(0xffffffff)

static uint64_t state_z(const qrt_mwcx *g)
{
	return ((uint64_t)g->c << 32) | g->x;
}

static void set_z(qrt_mwcx *g, uint64_t z)
{
	g->x = (uint32_t)(z & MASK32);
	g->c = (uint32_t)(z >> 32);
}

int qrt_mwcx_seed(qrt_mwcx *g, uint32_t x, uint32_t c)
{
	if (!g)
		return QRT_EINVAL;
	if (c >= QRT_MWCX_A)
		return QRT_ERANGE;
	if ((x == 0 && c == 0) || (x == UINT32_MAX && c == QRT_MWCX_A - 1))
		return QRT_EDEGENERATE;
	g->x = x;
	g->c = c;
	return 0;
}

void qrt_mwcx_seed64(qrt_mwcx *g, uint64_t s)
{
	set_z(g, 1 + qrti_splitmix64(s) % (QRT_MWCX_P - 1));
}

uint32_t qrt_mwcx_u32(qrt_mwcx *g)
{
	return qrt_mwcx_next(g);
}

static uint32_t next_cb(void *g)
{
	return qrt_mwcx_next((qrt_mwcx *)g);
}

double qrt_mwcx_double(qrt_mwcx *g)
{
	uint32_t u = qrt_mwcx_next(g);
	return qrti_u01_double(u, qrt_mwcx_next(g));
}

float qrt_mwcx_float(qrt_mwcx *g)
{
	return qrti_u01_float(qrt_mwcx_next(g));
}

int qrt_mwcx_bounded(qrt_mwcx *g, uint32_t n, uint32_t *out)
{
	if (!g || !out || n == 0)
		return QRT_EINVAL;
	*out = qrti_bounded(next_cb, g, n);
	return 0;
}

uint64_t qrt_mwcx_mulmod(uint64_t u, uint64_t v)
{
	return qrti_mulmod(u, v, QRT_MWCX_P);
}

void qrt_mwcx_jump(qrt_mwcx *g, uint64_t k)
{
	set_z(g, qrt_mwcx_mulmod(qrti_powmod(QRT_MWCX_A, k % QRT_MWCX_PERIOD, QRT_MWCX_P),
				 state_z(g)));
}

int qrt_mwcx_stream(qrt_mwcx *g, const qrt_mwcx *base, uint32_t i)
{
	if (!g || !base)
		return QRT_EINVAL;
	if (i >= QRT_MWCX_STREAMS)
		return QRT_ERANGE;
	*g = *base;
	qrt_mwcx_jump(g, (uint64_t)i << QRT_MWCX_STREAM_LOG2_SPACING);
	return 0;
}
