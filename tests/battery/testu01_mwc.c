/* SPDX-License-Identifier: MIT */
/*
 * TestU01 harness for qrt's generators (run by tests/battery/run.sh).
 *
 *   testu01_mwc GEN BATTERY [SEED64]
 *
 * GEN is "mwc" (qrt_mwc_next, the talk's generator), "mwc-lanes" (its
 * 32-lane batch fill, read in row order), "mwcx" (qrt_mwcx_next, the MWC
 * with output mixing) or "mwcx-lanes". BATTERY is "small" (SmallCrush) or
 * "crush" (Crush), or "walk": Crush's RandomWalk1 test with L = 1000 alone
 * (N = 1, n = 5e6, r = 0, s = 30), for re-running a suspect p-value with
 * other seeds (the exit status then is always 0). The generator is seeded with qrt_mwc_seed64(SEED64) (or _mwcx_),
 * default 0. TestU01 prints its own report; the exit status is 0 when every
 * p-value lies in [1e-10, 1 - 1e-10] (TestU01's "clear failure" bound) and 1
 * otherwise, so a script can tell a failed battery from a crashed one.
 *
 * TestU01 calls a plain function without a context pointer, so the state is
 * a file-scope variable here: this is a test program, not the library.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unif01.h"
#include "bbattery.h"
#include "swalk.h"

#include "qrt/mwc.h"
#include "qrt/mwcx.h"

static qrt_mwc g_mwc;
static qrt_mwcx g_mwcx;
static qrt_mwc_lanes g_lanes;
static qrt_mwcx_lanes g_lanesx;
static uint32_t g_buf[4096];
static size_t g_pos = sizeof g_buf / sizeof g_buf[0];

static unsigned int next_mwc(void)
{
	return qrt_mwc_next(&g_mwc);
}

static unsigned int next_mwcx(void)
{
	return qrt_mwcx_next(&g_mwcx);
}

static unsigned int next_lanes(void)
{
	if (g_pos == sizeof g_buf / sizeof g_buf[0]) {
		qrt_mwc_lanes_fill(&g_lanes, g_buf, g_pos);
		g_pos = 0;
	}
	return g_buf[g_pos++];
}

static unsigned int next_lanesx(void)
{
	if (g_pos == sizeof g_buf / sizeof g_buf[0]) {
		qrt_mwcx_lanes_fill(&g_lanesx, g_buf, g_pos);
		g_pos = 0;
	}
	return g_buf[g_pos++];
}

int main(int argc, char **argv)
{
	unif01_Gen *gen;
	unsigned int (*fn)(void);
	unsigned long long seed = 0;
	char name[64];
	int i, bad = 0;
	if (argc < 3 || argc > 4) {
		fprintf(stderr, "usage: %s mwc|mwcx|mwc-lanes|mwcx-lanes small|crush|walk [SEED64]\n", argv[0]);
		return 2;
	}
	if (argc == 4)
		seed = strtoull(argv[3], NULL, 0);
	qrt_mwc_seed64(&g_mwc, (uint64_t)seed);
	if (!strcmp(argv[1], "mwc")) {
		fn = next_mwc;
	} else if (!strcmp(argv[1], "mwcx")) {
		qrt_mwcx_seed64(&g_mwcx, (uint64_t)seed);
		fn = next_mwcx;
	} else if (!strcmp(argv[1], "mwcx-lanes")) {
		qrt_mwcx_seed64(&g_mwcx, (uint64_t)seed);
		if (qrt_mwcx_lanes_init(&g_lanesx, &g_mwcx, QRT_MWC_KERNEL_AUTO))
			return 2;
		fn = next_lanesx;
	} else if (!strcmp(argv[1], "mwc-lanes")) {
		if (qrt_mwc_lanes_init(&g_lanes, &g_mwc, QRT_MWC_KERNEL_AUTO))
			return 2;
		fn = next_lanes;
	} else {
		fprintf(stderr, "unknown generator '%s'\n", argv[1]);
		return 2;
	}
	snprintf(name, sizeof name, "qrt %s seed64=%llu", argv[1], seed);
	gen = unif01_CreateExternGenBits(name, fn);
	if (!strcmp(argv[2], "small")) {
		bbattery_SmallCrush(gen);
	} else if (!strcmp(argv[2], "crush")) {
		bbattery_Crush(gen);
	} else if (!strcmp(argv[2], "walk")) {
		swalk_RandomWalk1(gen, NULL, 1, 5000000, 0, 30, 1000, 1000);
		unif01_DeleteExternGenBits(gen);
		return 0;
	} else {
		fprintf(stderr, "unknown battery '%s'\n", argv[2]);
		return 2;
	}
	for (i = 0; i < bbattery_NTests; i++)
		if (bbattery_pVal[i] < 1e-10 || bbattery_pVal[i] > 1 - 1e-10)
			bad++;
	unif01_DeleteExternGenBits(gen);
	printf("harness: %d of %d p-values outside [1e-10, 1-1e-10]\n", bad,
	       bbattery_NTests);
	return bad ? 1 : 0;
}
