/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the renderer sampler (lib/sampling/sampler*.c): every
 * known answer of tests/vectors/sampler_kat.h (an independent Python reading
 * of the techniques, in big integers) on every platform the runner reaches:
 * the same parameters must give the same values everywhere. The cmocka twin
 * is tests/test_sampler.c.
 */
#include <string.h>

#include "qrt/sampler.h"
#include "vectors/sampler_kat.h"
#include "prt.h"

/* Halton's tables for the vector plan (10 dimensions, bases 2..29) take
 * about 200 KB; the runner has no allocator on the firmware target. */
static unsigned char scratch[256 * 1024];

void prt_kat_sampler(void);

void prt_kat_sampler(void)
{
	qrt_plan plan;
	qrt_sampler s;
	size_t k;
	int have = 0;
	qrt_sampler_params cur;
	prt_group("plan");
	PRT_EQ(qrt_plan_parse(&plan, SAMPLER_KAT_PLAN, NULL), 0);
	PRT_EQ(qrt_plan_count(&plan), 6);
	prt_group("vectors");
	memset(&cur, 0, sizeof cur);
	for (k = 0; k < sizeof sampler_kat / sizeof sampler_kat[0]; k++) {
		const struct sampler_kat *v = &sampler_kat[k];
		qrt_sample st;
		uint32_t u[2] = { 0, 0 };
		int n;
		prt_where("vector", k);
		if (!have || cur.technique != v->technique || cur.spp != v->spp ||
		    cur.seed != v->seed || cur.frame != v->frame) {
			size_t bytes = 0;
			cur.technique = v->technique;
			cur.spp = v->spp;
			cur.seed = v->seed;
			cur.frame = v->frame;
			PRT_EQ(qrt_sampler_scratch_size(&plan, &cur, &bytes), 0);
			PRT_CHECK(bytes <= sizeof scratch);
			PRT_EQ(qrt_sampler_init(&s, &plan, &cur, scratch, sizeof scratch), 0);
			have = 1;
		}
		PRT_EQ(qrt_sampler_start(&s, &st, v->x, v->y, v->i), 0);
		n = qrt_sampler_get_u32(&st, v->effect, u);
		PRT_EQ(n, qrt_plan_size(&plan, v->effect));
		PRT_EQ(u[0], v->u[0]);
		if (n == 2)
			PRT_EQ(u[1], v->u[1]);
	}
	prt_where(NULL, 0);
}
