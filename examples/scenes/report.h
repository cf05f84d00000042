/* SPDX-License-Identifier: MIT */
/*
 * scenes/report.h - what both experiment programs share: PGM output, error
 * statistics and small option parsing. Hosted code (stdio, POSIX clock).
 */
#ifndef EXP_SCENE_REPORT_H
#define EXP_SCENE_REPORT_H

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "common/tool.h"
#ifdef _WIN32
#include <direct.h>
#define EXP_MKDIR(p) _mkdir(p)
#else
#define EXP_MKDIR(p) mkdir((p), 0777)
#endif

/** Monotonic time in nanoseconds. */
static inline double exp_now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Runs body `reps` times; out_ns gets the best (smallest) time: on a shared,
 * noisy machine the minimum is the repeatable statistic. */
#define EXP_BEST_NS(reps, body, out_ns)                                        \
	do {                                                                   \
		unsigned exp_r_;                                               \
		double exp_best_ = 1e300;                                      \
		for (exp_r_ = 0; exp_r_ < (unsigned)(reps); exp_r_++) {        \
			double exp_t0_ = exp_now_ns(), exp_dt_;                \
			body;                                                  \
			exp_dt_ = exp_now_ns() - exp_t0_;                      \
			if (exp_dt_ < exp_best_)                               \
				exp_best_ = exp_dt_;                           \
		}                                                              \
		(out_ns) = exp_best_;                                          \
	} while (0)

/** Writes a binary PGM; v[i] mapped by (v - lo) / (hi - lo) to 0..255. */
static inline int exp_write_pgm(const char *path, const double *v, uint32_t w, uint32_t h,
				double lo, double hi)
{
	FILE *f = fopen(path, "wb");
	uint32_t x, y;
	int err = 0;
	if (!f) {
		fprintf(stderr, "%s: cannot write %s: %s\n", tool_prog(), path, strerror(errno));
		return -1;
	}
	if (fprintf(f, "P5\n%u %u\n255\n", (unsigned)w, (unsigned)h) < 0)
		err = errno;
	/* row 0 of the file is the top of the image: scene y grows upwards */
	for (y = h; y-- > 0 && !err;)
		for (x = 0; x < w; x++) {
			double q = (v[(size_t)y * w + x] - lo) / (hi - lo) * 255.0 + 0.5;
			int c = q != q ? 0 : q < 0.0 ? 0 : q > 255.0 ? 255 : (int)q;
			if (fputc(c, f) == EOF) {
				err = errno;
				break;
			}
		}
	return tool_fclose(f, path, err);
}

static inline int exp_mkdir_p(const char *dir)
{
	char buf[1024];
	size_t i, n = strlen(dir);
	if (n == 0 || n >= sizeof buf)
		return -1;
	memcpy(buf, dir, n + 1);
	for (i = 1; i <= n; i++)
		if (buf[i] == '/' || buf[i] == '\0') {
			char c = buf[i];
			buf[i] = '\0';
			if (EXP_MKDIR(buf) != 0 && errno != EEXIST) {
				fprintf(stderr, "cannot create %s: %s\n", buf, strerror(errno));
				return -1;
			}
			buf[i] = c;
		}
	return 0;
}

/** Parses an unsigned decimal in [lo, hi]; -1 and a message otherwise. */
static inline int exp_parse_u32(const char *opt, const char *s, uint32_t lo, uint32_t hi,
				uint32_t *out)
{
	uint64_t v;
	if (!s || !*s) {
		fprintf(stderr, "%s: expected a number\n", opt);
		return -1;
	}
	if (tool_parse_u64(s, TOOL_DEC, &v) || v < lo || v > hi) {
		fprintf(stderr, "%s: '%s' is not in %lu..%lu\n", opt, s, (unsigned long)lo,
			(unsigned long)hi);
		return -1;
	}
	*out = (uint32_t)v;
	return 0;
}

static inline int exp_parse_double(const char *opt, const char *s, double lo, double hi,
				   double *out)
{
	double v;
	if (!s || !*s) {
		fprintf(stderr, "%s: expected a number\n", opt);
		return -1;
	}
	if (tool_parse_double(s, &v) || !(v >= lo && v <= hi)) {
		fprintf(stderr, "%s: '%s' is not in [%g, %g]\n", opt, s, lo, hi);
		return -1;
	}
	*out = v;
	return 0;
}

/* Times base and body alternately `reps` times each; base_ns and out_ns get
 * the best of each. Ratios of the two come from the same minutes of a
 * machine whose load changes, so they are steadier than separate runs. */
#define EXP_PAIRED_NS(reps, base, body, base_ns, out_ns)                       \
	do {                                                                   \
		unsigned exp_q_;                                               \
		double exp_b_ = 1e300, exp_o_ = 1e300;                         \
		for (exp_q_ = 0; exp_q_ < (unsigned)(reps); exp_q_++) {        \
			double exp_t_ = exp_now_ns(), exp_d_;                  \
			base;                                                  \
			exp_d_ = exp_now_ns() - exp_t_;                        \
			if (exp_d_ < exp_b_)                                   \
				exp_b_ = exp_d_;                               \
			exp_t_ = exp_now_ns();                                 \
			body;                                                  \
			exp_d_ = exp_now_ns() - exp_t_;                        \
			if (exp_d_ < exp_o_)                                   \
				exp_o_ = exp_d_;                               \
		}                                                              \
		(base_ns) = exp_b_;                                            \
		(out_ns) = exp_o_;                                             \
	} while (0)

#endif /* EXP_SCENE_REPORT_H */
