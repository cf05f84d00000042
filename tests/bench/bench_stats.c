/* SPDX-License-Identifier: MIT */
/* Throughput of the batteries in lib/stats_*.c (make bench). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench/bench.h"
#include "qrt/mwc.h"
#include "qrt/stats.h"

static void fill(uint8_t *p, size_t n, uint64_t seed)
{
	qrt_mwc g;
	size_t i;
	qrt_mwc_seed64(&g, seed);
	for (i = 0; i + 4 <= n; i += 4) {
		uint32_t v = qrt_mwc_u32(&g);
		memcpy(p + i, &v, 4);
	}
}

int main(void)
{
	enum { BYTES = 20000000, N8 = 100000, NB = 1000000 };
	static qrt_fips f;
	static qrt_ent e;
	uint8_t *data = malloc(BYTES), *bits = malloc(NB);
	double ns;
	int est;

	if (!data || !bits)
		return 1;
	fill(data, BYTES, 1);
	qrt_sp90b_expand_bits(data, NB / 8, 8, bits);

	printf("| %-34s | %12s |\n", "battery (MWC data)", "throughput");
	printf("|------------------------------------|--------------|\n");
	BENCH_BEST_NS(3, { qrt_fips_init(&f, QRT_FIPS_RNGTEST); qrt_fips_update(&f, data, BYTES); bench_keep(f.failures); }, ns);
	printf("| %-34s | %7.0f MB/s |\n", "FIPS 140-2 (rngtest counting)", BYTES / ns * 1e3);
	BENCH_BEST_NS(3, { qrt_ent_init(&e); qrt_ent_update(&e, data, BYTES); bench_keep(e.mc_inside); }, ns);
	printf("| %-34s | %7.0f MB/s |\n", "ent statistics", BYTES / ns * 1e3);

	printf("\n| %-12s | %18s | %18s |\n", "estimator", "1e5 bytes, ms", "1e6 bits, ms");
	printf("|--------------|--------------------|--------------------|\n");
	for (est = 0; est < QRT_SP90B_NEST; est++) {
		double t8 = -1, t1;
		size_t need;
		void *scr;
		double h;
		if (!qrt_sp90b_binary_only(est)) {
			need = qrt_sp90b_scratch_size(est, N8, 8);
			if (need > ((size_t)128 << 20))
				need = (size_t)128 << 20;
			scr = need ? malloc(need) : NULL;
			BENCH_BEST_NS(1, qrt_sp90b_estimate(est, data, N8, 8, scr, need, &h), t8);
			free(scr);
		}
		need = qrt_sp90b_scratch_size(est, NB, 1);
		scr = need ? malloc(need) : NULL;
		BENCH_BEST_NS(1, qrt_sp90b_estimate(est, bits, NB, 1, scr, need, &h), t1);
		free(scr);
		if (t8 >= 0)
			printf("| %-12s | %18.1f | %18.1f |\n", qrt_sp90b_name(est), t8 / 1e6, t1 / 1e6);
		else
			printf("| %-12s | %18s | %18.1f |\n", qrt_sp90b_name(est), "binary only", t1 / 1e6);
	}
	{
		/* the whole assessment qrt-selftest runs: 10^6 bytes, all ten
		 * estimators on the samples and on their 8 x 10^6 bits */
		size_t min, worst = qrt_sp90b_assess_scratch_size(1000000, 8, NULL, &min);
		/* as qrt-selftest: the tables capped at 128 MiB, but never below
		 * the minimum (the bitstring's suffix arrays: 24 bytes a bit) */
		size_t size = worst < ((size_t)128 << 20) ? worst : (size_t)128 << 20;
		if (size < min)
			size = min;
		void *scr = malloc(size);
		qrt_sp90b_assessment a;
		if (scr) {
			BENCH_BEST_NS(1, bench_keep((uint64_t)qrt_sp90b_assess(data, 1000000, 8, NULL,
									scr, size, &a)), ns);
			printf("\nqrt_sp90b_assess, 10^6 bytes (H_original and H_bitstring, all ten): "
			       "%.1f s with %.0f MB of scratch, assessed %.4f bits per byte (%s%s)\n",
			       ns / 1e9, size / 1e6, a.h_assessed, qrt_sp90b_name(a.lowest),
			       a.lowest_bitstring ? " on the bits" : "");
			free(scr);
		}
	}
	free(data);
	free(bits);
	return 0;
}
