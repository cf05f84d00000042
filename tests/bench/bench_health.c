/* SPDX-License-Identifier: MIT */
/* False alarms of the health tests on real sources: 10^9 raw samples of
 * RDRAND and of the OS generator (and 10^7 of jitter-busy) through
 * qrt_source_read_raw(), the path every sample takes, counting each alarm by
 * test. At their claims a false alarm should happen about once in 2^30
 * windows; none is expected here. QRT_BENCH_HEALTH_SAMPLES overrides 10^9
 * (e.g. for a quick look). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "bench.h"

static uint64_t buf[1 << 16];

static void run(const char *name, uint64_t total)
{
	const qrt_source_backend *b = qrt_platform_find(name);
	char why[QRT_SOURCE_REASON_MAX];
	uint64_t done = 0, alarms[4] = { 0, 0, 0, 0 };
	qrt_source s;
	void *mem;
	double t0, t1;
	int rc = 0;
	if (!b || qrt_source_probe(b, NULL, why, sizeof why)) {
		printf("| %s | absent | | | | | |\n", name);
		return;
	}
	mem = calloc(1, qrt_source_ctx_size(b));
	if (!mem || qrt_source_open(&s, b, NULL, mem, qrt_source_ctx_size(b), 0)) {
		printf("| %s | open failed: %s | | | | | |\n", name, mem ? qrt_source_reason(&s) : "");
		free(mem);
		return;
	}
	t0 = bench_now_ns();
	while (done < total) {
		size_t n = total - done < (uint64_t)(sizeof buf / sizeof buf[0])
				   ? (size_t)(total - done) : sizeof buf / sizeof buf[0];
		rc = qrt_source_read_raw(&s, buf, n);
		if (rc == QRT_EHEALTH_INTERMITTENT || rc == QRT_EHEALTH_PERMANENT) {
			alarms[s.health.alarm & 3u]++;
			if (rc == QRT_EHEALTH_PERMANENT)
				break;
			continue;
		}
		if (rc && rc != QRT_EAGAIN)
			break;
		if (rc == 0)
			done += n;
	}
	t1 = bench_now_ns();
	printf("| %s | %u/%u | %.3g | %llu | %llu | %llu | %.0f |%s%s\n", name,
	       (unsigned)s.info.sample_bits, (unsigned)s.info.h_millibits, (double)done,
	       (unsigned long long)alarms[QRT_HEALTH_RCT],
	       (unsigned long long)alarms[QRT_HEALTH_APT],
	       (unsigned long long)alarms[QRT_HEALTH_PREDICT], (t1 - t0) * 1e-9,
	       rc && rc != QRT_EHEALTH_INTERMITTENT ? " stopped: " : "",
	       rc && rc != QRT_EHEALTH_INTERMITTENT ? qrt_source_reason(&s) : "");
	fflush(stdout);
	qrt_source_close(&s);
	free(mem);
}

int main(void)
{
	const char *env = getenv("QRT_BENCH_HEALTH_SAMPLES");
	uint64_t n = env ? strtoull(env, NULL, 10) : 1000000000ull;
	printf("Health-test alarms on real raw samples (RCT, APT, predictor test), alpha = 2^-30 per window:\n\n");
	printf("| source | bits/claim (mbit) | samples | RCT | APT | predictor | seconds |\n");
	printf("|---|---|---|---|---|---|---|\n");
	run("rdrand", n);
	run("os", n);
	run("jitter-busy", n / 100);
	return 0;
}
