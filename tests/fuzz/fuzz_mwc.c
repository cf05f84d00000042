/* SPDX-License-Identifier: MIT */
/*
 * MWC and MWCX seeding and jump-ahead on states and distances from the
 * input: qrt_mwc_seed accepts exactly the states it documents (c < a, not
 * a fixed point); jump(k) equals k single steps;
 * jump(j) then jump(k) equals jump(j + k) and jump(period) is the identity
 * for 64-bit j, k (single steps: k < 2^12); streams are jumps of i * 2^40; lane l of the lanes is
 * the seed jumped l * 2^56 and the lanes' fill matches stepping each lane;
 * bounded draws stay below n.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/mwc.h"
#include "qrt/mwcx.h"

static uint64_t take(const uint8_t **p, const uint8_t *end, int bytes)
{
	uint64_t v = 0;
	int k;
	for (k = 0; k < bytes && *p < end; k++)
		v |= (uint64_t)*(*p)++ << (8 * k);
	return v;
}

#define SAME(a, b) ((a).x == (b).x && (a).c == (b).c)

/* the same checks for qrt_mwc and qrt_mwcx, by token pasting */
#define CHECK_GEN(T, A, PERIOD, STREAMS, SPACING, LANESP)                               \
	static void check_##T(uint32_t x, uint32_t c, uint32_t k, uint64_t j, uint64_t jj, \
			      uint32_t n, uint32_t stream)                               \
	{                                                                                \
		qrt_##T g, h, s;                                                         \
		qrt_##T##_lanes L;                                                       \
		uint32_t i, v, out[QRT_MWC_LANES * 3];                                   \
		int rc = qrt_##T##_seed(&g, x, c);                                       \
		int want = c >= (A) ? QRT_ERANGE                                         \
			   : ((x == 0 && c == 0) || (x == UINT32_MAX && c == (A) - 1))   \
				   ? QRT_EDEGENERATE                                     \
				   : 0;                                                  \
		if (rc != want)                                                          \
			abort();                                                         \
		if (rc)                                                                  \
			return;                                                          \
		h = g;                                                                   \
		for (i = 0; i < k; i++)                                                  \
			(void)qrt_##T##_next_portable(&h);                               \
		s = g;                                                                   \
		qrt_##T##_jump(&s, k);                                                   \
		if (!SAME(s, h))                                                         \
			abort();                                                         \
		/* composition and the period */                                         \
		s = g;                                                                   \
		qrt_##T##_jump(&s, j);                                                   \
		qrt_##T##_jump(&s, jj);                                                  \
		h = g;                                                                   \
		qrt_##T##_jump(&h, (j % (PERIOD) + jj % (PERIOD)) % (PERIOD));           \
		if (!SAME(s, h))                                                         \
			abort();                                                         \
		s = g;                                                                   \
		qrt_##T##_jump(&s, PERIOD);                                              \
		if (!SAME(s, g))                                                         \
			abort();                                                         \
		/* the next output after the jump is the step from there */              \
		s = g;                                                                   \
		qrt_##T##_jump(&s, k + 1);                                               \
		h = g;                                                                   \
		qrt_##T##_jump(&h, k);                                                   \
		(void)qrt_##T##_next_portable(&h);                                       \
		if (!SAME(s, h) || s.c >= (A))                                           \
			abort();                                                         \
		/* streams */                                                            \
		stream %= (STREAMS);                                                     \
		if (qrt_##T##_stream(&s, &g, stream))                                    \
			abort();                                                         \
		h = g;                                                                   \
		qrt_##T##_jump(&h, (uint64_t)stream << (SPACING));                       \
		if (!SAME(s, h))                                                         \
			abort();                                                         \
		/* lanes */                                                              \
		if (qrt_##T##_lanes_init(&L, &g, 0))                                     \
			abort();                                                         \
		i = stream % QRT_MWC_LANES;                                              \
		if (qrt_##T##_lanes_get(&L, i, &s))                                      \
			abort();                                                         \
		h = g;                                                                   \
		qrt_##T##_jump(&h, (uint64_t)i << (LANESP));                             \
		if (!SAME(s, h))                                                         \
			abort();                                                         \
		qrt_##T##_lanes_fill(&L, out, QRT_MWC_LANES * 3);                        \
		for (v = 0; v < 3; v++)                                                  \
			if (out[v * QRT_MWC_LANES + i] != qrt_##T##_next_portable(&h))   \
				abort();                                                 \
		/* bounded */                                                            \
		if (n == 0) {                                                            \
			if (qrt_##T##_bounded(&g, 0, &v) != QRT_EINVAL)                  \
				abort();                                                 \
		} else {                                                                 \
			for (i = 0; i < 16; i++)                                         \
				if (qrt_##T##_bounded(&g, n, &v) || v >= n)              \
					abort();                                         \
		}                                                                        \
	}

CHECK_GEN(mwc, QRT_MWC_A, QRT_MWC_PERIOD, QRT_MWC_STREAMS, QRT_MWC_STREAM_LOG2_SPACING,
	  QRT_MWC_LANE_LOG2_SPACING)
CHECK_GEN(mwcx, QRT_MWCX_A, QRT_MWCX_PERIOD, QRT_MWCX_STREAMS, QRT_MWCX_STREAM_LOG2_SPACING,
	  QRT_MWCX_LANE_LOG2_SPACING)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const uint8_t *p = data, *end = data + size;
	uint32_t x = (uint32_t)take(&p, end, 4), c = (uint32_t)take(&p, end, 4);
	uint32_t k = (uint32_t)take(&p, end, 2) & 0xfff, n = (uint32_t)take(&p, end, 4);
	uint32_t stream = (uint32_t)take(&p, end, 4);
	uint64_t j = take(&p, end, 8), jj = take(&p, end, 8);
	/* c near the limits is what matters: fold some inputs onto them */
	if (size > 0 && (data[0] & 3) == 0)
		c = QRT_MWC_A - 1 - (c & 3);
	check_mwc(x, c, k, j, jj, n, stream);
	if (size > 0 && (data[0] & 3) == 0)
		c = QRT_MWCX_A - 1 - (c & 3);
	check_mwcx(x, c, k, j, jj, n, stream);
	return 0;
}
