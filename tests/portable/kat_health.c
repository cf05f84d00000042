/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of the SP 800-90B health tests (lib/entropy/health.c):
 * every cutoff of tests/scipy/health_kat.h (SciPy's binom.isf for APT,
 * exact rationals for RCT), SP 800-90B Table 2, the alarms firing at
 * exactly the cutoff, and the predictor test's cutoffs and patterns. The
 * cmocka twin is tests/test_health.c.
 * Registered in runner.c as X(health).
 */
#include "qrt/health.h"
#include "scipy/health_kat.h"
#include "prt.h"

static void cutoffs(void)
{
	size_t i;
	uint32_t c = 0;
	prt_group("cutoffs");
	for (i = 0; i < PRT_N_OF(health_kat); i++) {
		const uint32_t *k = health_kat[i];
		prt_where("row", i);
		PRT_EQ(qrt_health_apt_cutoff(k[0], k[1], k[2], &c), 0);
		PRT_EQ(c, k[3]);
		PRT_EQ(qrt_health_rct_cutoff(k[1], k[2], &c), 0);
		PRT_EQ(c, k[4]);
	}
	prt_group("table2");
	/* SP 800-90B Table 2 (alpha = 2^-20) */
	PRT_EQ(qrt_health_apt_cutoff(1024, 1000, 20, &c), 0);
	PRT_EQ(c, 589);
	PRT_EQ(qrt_health_apt_cutoff(1024, 2000, 20, &c), 0);
	PRT_EQ(c, 325);
	PRT_EQ(qrt_health_apt_cutoff(1024, 8000, 20, &c), 0);
	PRT_EQ(c, 18);
	PRT_EQ(qrt_health_apt_cutoff(512, 1000, 20, &c), 0);
	PRT_EQ(c, 311);
	PRT_EQ(qrt_health_apt_cutoff(1024, 64001, 30, &c), QRT_EINVAL);
	PRT_EQ(qrt_health_rct_cutoff(1000, 61, &c), QRT_EINVAL);
}

/* Well-mixed values below mod (SplitMix64 of i): a counter such as i % 97
 * is caught by the predictor test, as it should be. */
static uint64_t mixed(uint64_t i, uint64_t mod)
{
	uint64_t z = (i + 1u) * UINT64_C(0x9E3779B97F4A7C15);
	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	return (z ^ (z >> 31)) % mod;
}

static void alarms(void)
{
	static uint64_t s[1024];
	qrt_health h;
	size_t used = 0, i;
	uint32_t C, placed;
	prt_group("rct");
	PRT_EQ(qrt_health_init(&h, 8, 2000, 30), 0);
	PRT_EQ(h.rct_cutoff, 16);
	for (i = 0; i < 64; i++)
		s[i] = 8 + mixed(i, 248); /* never 7 */
	for (i = 10; i < 10 + 15; i++)
		s[i] = 7; /* C - 1 repeats: no alarm */
	PRT_EQ(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_OK);
	PRT_EQ(used, 64);
	for (i = 10; i < 10 + 16; i++)
		s[i] = 7; /* the C-th repeat alarms there */
	PRT_EQ(qrt_health_feed(&h, s, 64, &used), QRT_HEALTH_RCT);
	PRT_EQ(used, 10 + 16);
	prt_group("apt");
	PRT_EQ(qrt_health_init(&h, 8, 4000, 30), 0);
	C = h.apt_cutoff;
	PRT_EQ(C, 116);
	for (placed = 0, i = 0; i < 1024; i++) {
		int put = i % 2 == 0 && placed < C - 1;
		s[i] = put ? 200 : mixed(i, 199);
		placed += (uint32_t)put;
	}
	PRT_EQ(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_OK);
	for (placed = 0, i = 0; i < 1024; i++) {
		int put = i % 2 == 0 && placed < C;
		s[i] = put ? 200 : mixed(i, 199);
		placed += (uint32_t)put;
	}
	PRT_EQ(qrt_health_feed(&h, s, 1024, &used), QRT_HEALTH_APT);
	PRT_EQ(used, 2 * (C - 1) + 1);
}

/* The predictor test: its cutoffs (R exactly, C from SciPy in
 * tests/scipy/health_cutoffs.py) and the patterns it must catch within 4096
 * samples, on every target. */
static void predictor(void)
{
	static uint64_t s[4096];
	qrt_health h;
	size_t used = 0, i;
	uint32_t r = 0, c = 0;
	prt_group("predict");
	PRT_EQ(qrt_health_predict_cutoffs(4000, 30, &r, &c), 0);
	PRT_EQ(r, 12);
	PRT_EQ(c, 361);
	PRT_EQ(qrt_health_predict_cutoffs(500, 30, &r, &c), 0);
	PRT_EQ(r, 90);
	PRT_EQ(c, 3079);
	PRT_EQ(qrt_health_predict_cutoffs(32000, 30, &r, &c), 0);
	PRT_EQ(r, 2);
	PRT_EQ(c, 2);
	PRT_EQ(qrt_health_predict_cutoffs(1, 30, &r, &c), 0);
	PRT_EQ(c, 4097);
	/* counter mod 9 at 4 bits, byte counter at 8 bits, 0x00/0xFF at 0.5 */
	for (i = 0; i < 4096; i++)
		s[i] = i % 9;
	PRT_EQ(qrt_health_init(&h, 8, 4000, 30), 0);
	PRT_EQ(qrt_health_feed(&h, s, 4096, &used), QRT_HEALTH_PREDICT);
	PRT_EQ(used, 22);
	for (i = 0; i < 4096; i++)
		s[i] = i & 255u;
	PRT_EQ(qrt_health_init(&h, 8, 8000, 30), 0);
	PRT_EQ(qrt_health_feed(&h, s, 4096, &used), QRT_HEALTH_PREDICT);
	PRT_EQ(used, 8);
	PRT_EQ(h.pred_alarm, QRT_PREDICT_STEP);
	for (i = 0; i < 4096; i++)
		s[i] = i & 1u ? 0xFF : 0x00;
	PRT_EQ(qrt_health_init(&h, 8, 500, 30), 0);
	PRT_EQ(qrt_health_feed(&h, s, 4096, &used), QRT_HEALTH_PREDICT);
	PRT_EQ(used, 93);
	/* and quiet on mixed bytes at 8 bits */
	for (i = 0; i < 4096; i++)
		s[i] = mixed(i, 256);
	PRT_EQ(qrt_health_init(&h, 8, 8000, 30), 0);
	PRT_EQ(qrt_health_feed(&h, s, 4096, &used), QRT_HEALTH_OK);
}

void prt_kat_health(void)
{
	cutoffs();
	alarms();
	predictor();
}
