/* SPDX-License-Identifier: MIT */
/* Entropy source throughput on this machine: raw (health-tested samples,
 * packed) and conditioned (SHA-256 output) bytes per second for every
 * available source, and the RDRAND path through qrt_source_read_raw()
 * against a bare loop of the instruction in the same run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "bench.h"

#if defined(__i386__) || defined(__x86_64__)
#include "../../platform/x86_rng.h"
#define HAVE_X86 1
#endif

/* room for every backend's context (jitter-busy: about 3.4 MB) */
static qrt_source_ctx_word mem[(4u << 20) / sizeof(qrt_source_ctx_word)];
static uint64_t samples[1 << 16];
static uint8_t bytes[1 << 16];

struct plan {
	const char *name;
	size_t raw_samples;  /* per timed run */
	size_t cond_bytes;
	int reps;
};

/* Sizes keep each source's timed work near 0.1-0.3 s on this machine. */
static const struct plan plans[] = {
	{ "rdrand", 1 << 16, 1 << 14, 5 },
	{ "rdseed", 1 << 14, 1 << 12, 3 },
	{ "hwrng", 1 << 12, 1 << 9, 2 },
	{ "jitter", 128, 32, 1 },
	{ "jitter-busy", 1 << 14, 1 << 10, 3 },
	{ "usb", 1 << 12, 1 << 10, 1 },
	{ "hid", 1 << 12, 1 << 10, 1 },
	{ "os", 1 << 16, 1 << 14, 5 },
};

static void row(const struct plan *p)
{
	const qrt_source_backend *b = qrt_platform_find(p->name);
	char why[QRT_SOURCE_REASON_MAX];
	qrt_source s;
	double t_raw, t_cond;
	unsigned w;
	int rc = 0;
	if (!b) {
		printf("| %-11s | not in this build | | | |\n", p->name);
		return;
	}
	if (qrt_source_probe(b, NULL, why, sizeof why) ||
	    qrt_source_open(&s, b, NULL, mem, sizeof mem, 0)) {
		printf("| %-11s | absent | | | |\n", p->name);
		return;
	}
	w = qrt_source_sample_bytes(s.info.sample_bits);
	BENCH_BEST_NS(p->reps, rc |= qrt_source_read_raw(&s, samples, p->raw_samples), t_raw);
	BENCH_BEST_NS(p->reps, rc |= qrt_source_read(&s, bytes, p->cond_bytes), t_cond);
	bench_keep(samples[0] ^ bytes[0]);
	if (rc)
		printf("| %-11s | failed: %s | | | |\n", p->name, qrt_source_reason(&s));
	else
		printf("| %-11s | %u/%u | %.4g | %.4g | %u |\n", p->name,
		       (unsigned)s.info.sample_bits, (unsigned)s.info.h_millibits,
		       (double)p->raw_samples * w / (t_raw * 1e-9),
		       (double)p->cond_bytes / (t_cond * 1e-9),
		       (unsigned)s.samples_per_block);
	qrt_source_close(&s);
}

#ifdef HAVE_X86
/* The baseline: the instruction alone, with the same retry-and-reject rule
 * but no health tests, no wrapper and no backend call. */
static uint64_t bare_rdrand(uint64_t *out, size_t n)
{
	size_t i;
	uint64_t fails = 0;
	for (i = 0; i < n; i++) {
		uint64_t v;
		while (!qrtp_rdrand64(&v) || qrtp_bad_value(v))
			fails++;
		out[i] = v;
	}
	return fails;
}

static void rdrand_vs_bare(void)
{
	const size_t n = 1 << 16;
	qrt_source s;
	double t_bare = 0, t_path = 0;
	int rc = 0, round;
	if (!qrtp_cpu_has_rdrand() ||
	    qrt_source_open(&s, &qrt_backend_rdrand, NULL, mem, sizeof mem, 0)) {
		printf("\nRDRAND absent: no path-vs-bare comparison\n");
		return;
	}
	/* interleave the two so drift on a shared machine hits both */
	for (round = 0; round < 3; round++) {
		double a, b;
		BENCH_BEST_NS(3, bench_keep(bare_rdrand(samples, n)), a);
		BENCH_BEST_NS(3, rc |= qrt_source_read_raw(&s, samples, n), b);
		if (round == 0 || a < t_bare)
			t_bare = a;
		if (round == 0 || b < t_path)
			t_path = b;
	}
	qrt_source_close(&s);
	printf("\n| RDRAND, %lu x 64-bit | ns/sample | MB/s |\n|---|---|---|\n",
	       (unsigned long)n);
	printf("| bare instruction loop | %.2f | %.1f |\n", t_bare / n, 8.0 * n / t_bare * 1e3);
	printf("| qrt_source_read_raw (backend + health tests) | %.2f | %.1f |\n",
	       t_path / n, 8.0 * n / t_path * 1e3);
	printf("\nrdrand path / bare loop throughput: %.1f%% (goal >= 90%%)%s\n",
	       100.0 * t_bare / t_path, rc ? " [read failed]" : "");
}
#endif

int main(void)
{
	size_t i;
	printf("| source | bits/claim (mbit) | raw B/s | conditioned B/s | samples/block |\n");
	printf("|---|---|---|---|---|\n");
	for (i = 0; i < sizeof plans / sizeof plans[0]; i++) {
		row(&plans[i]);
		fflush(stdout);
	}
#ifdef HAVE_X86
	rdrand_vs_bare();
#endif
	return 0;
}
