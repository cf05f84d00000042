/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the boundary Poisson-disk method
 * (lib/sampling/patterns.c): every pattern of tests/vectors/poisson_kat.h
 * (brute force with a big-integer MWC in Python), point for point. The
 * cmocka twin is tests/test_patterns.c. Registered in runner.c as X(poisson).
 */
#include "qrt/patterns.h"
#include "vectors/poisson_kat.h"
#include "prt.h"

void prt_kat_poisson(void)
{
	static double xy[2 * 1000];
	static uint64_t scratch[1 << 17]; /* 1 MiB */
	size_t c, i;
	prt_group("boundary");
	for (c = 0; c < PRT_N_OF(poisson_kat); c++) {
		const struct poisson_kat *K = &poisson_kat[c];
		qrt_poisson_params p;
		size_t n = 0, bytes = 0;
		prt_where("pattern", c);
		p.radius = K->r;
		p.method = QRT_POISSON_BOUNDARY;
		p.toroidal = K->torus;
		p.attempts = K->k;
		p.seed = K->seed;
		if (!PRT_CHECK(K->cap <= PRT_N_OF(xy) / 2))
			continue;
		PRT_EQ(qrt_poisson_scratch_size(&p, K->cap, &bytes), 0);
		if (!PRT_CHECK(bytes <= sizeof scratch))
			continue;
		PRT_EQ(qrt_poisson(&p, xy, K->cap, 0, &n, scratch, bytes), 0);
		PRT_EQ(n, K->n);
		for (i = 0; i < 2 * n && i < 2 * K->n; i++)
			PRT_EQ_DOUBLE(xy[i], (double)K->xy[i] * 0x1p-31);
	}
}
