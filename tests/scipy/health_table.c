/* SPDX-License-Identifier: MIT */
/* Prints the health-test cutoff table computed by lib/entropy/health.c, one line
 * per case: "window h_millibits alpha_log2 apt_cutoff rct_cutoff" for the RCT
 * and APT, "P h_millibits alpha_log2 run_cutoff count_cutoff" for the
 * predictor test. Read by tests/scipy/health_cutoffs.py, which recomputes
 * each with SciPy and exact rational arithmetic. */
#include <stdio.h>

#include "qrt/health.h"

static const unsigned hs[] = {
	1, 10, 100, 250, 333, 500, 750, 900, 1000, 1500, 2000, 2500, 3000,
	3500, 4000, 4500, 5000, 6000, 7000, 8000, 10000, 12000, 16000, 20000,
	24000, 32000, 48000, 64000
};
static const unsigned alphas[] = { 20, 30, 40 };

int main(void)
{
	size_t i, a;
	unsigned w;
	for (a = 0; a < sizeof alphas / sizeof alphas[0]; a++) {
		for (i = 0; i < sizeof hs / sizeof hs[0]; i++) {
			for (w = 512; w <= 1024; w += 512) {
				uint32_t apt, rct;
				if (w == 512 && hs[i] > 1000)
					continue; /* binary samples carry at most 1 bit */
				if (qrt_health_apt_cutoff(w, hs[i], alphas[a], &apt) ||
				    qrt_health_rct_cutoff(hs[i], alphas[a], &rct))
					return 1;
				printf("%u %u %u %u %u\n", w, hs[i], alphas[a],
				       (unsigned)apt, (unsigned)rct);
			}
		}
	}
	/* the predictor test, at every claim above and a few near its
	 * limits (1 millibit; 11, the lowest that catches a counter within
	 * 4096 samples; wide samples) */
	for (a = 0; a < sizeof alphas / sizeof alphas[0]; a++) {
		static const unsigned more[] = { 2, 7, 11, 12, 50, 62, 175, 237 };
		for (i = 0; i < sizeof hs / sizeof hs[0] + sizeof more / sizeof more[0]; i++) {
			unsigned h = i < sizeof hs / sizeof hs[0] ? hs[i]
								  : more[i - sizeof hs / sizeof hs[0]];
			uint32_t run, count;
			if (qrt_health_predict_cutoffs(h, alphas[a], &run, &count))
				return 1;
			printf("P %u %u %u %u\n", h, alphas[a], (unsigned)run, (unsigned)count);
		}
	}
	return 0;
}
