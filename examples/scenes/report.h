/* SPDX-License-Identifier: MIT */
/*
 * scenes/report.h - what both experiment programs share: timing, PGM
 * output, directories and small option parsing. Hosted code (stdio, POSIX
 * clock); the code is in report.c.
 */
#ifndef SCENES_REPORT_H
#define SCENES_REPORT_H

#include <stdint.h>

/** Monotonic time in nanoseconds. */
double report_now_ns(void);

/* Runs body `reps` times; out_ns gets the best (smallest) time: on a shared,
 * noisy machine the minimum is the repeatable statistic. */
#define REPORT_BEST_NS(reps, body, out_ns)                                     \
	do {                                                                   \
		unsigned rep_r_;                                               \
		double rep_best_ = 1e300;                                      \
		for (rep_r_ = 0; rep_r_ < (unsigned)(reps); rep_r_++) {        \
			double rep_t0_ = report_now_ns(), rep_dt_;             \
			body;                                                  \
			rep_dt_ = report_now_ns() - rep_t0_;                   \
			if (rep_dt_ < rep_best_)                               \
				rep_best_ = rep_dt_;                           \
		}                                                              \
		(out_ns) = rep_best_;                                          \
	} while (0)

/* Times base and body alternately `reps` times each; base_ns and out_ns get
 * the best of each. Ratios of the two come from the same minutes of a
 * machine whose load changes, so they are steadier than separate runs. */
#define REPORT_PAIRED_NS(reps, base, body, base_ns, out_ns)                    \
	do {                                                                   \
		unsigned rep_q_;                                               \
		double rep_b_ = 1e300, rep_o_ = 1e300;                         \
		for (rep_q_ = 0; rep_q_ < (unsigned)(reps); rep_q_++) {        \
			double rep_t_ = report_now_ns(), rep_d_;               \
			base;                                                  \
			rep_d_ = report_now_ns() - rep_t_;                     \
			if (rep_d_ < rep_b_)                                   \
				rep_b_ = rep_d_;                               \
			rep_t_ = report_now_ns();                              \
			body;                                                  \
			rep_d_ = report_now_ns() - rep_t_;                     \
			if (rep_d_ < rep_o_)                                   \
				rep_o_ = rep_d_;                               \
		}                                                              \
		(base_ns) = rep_b_;                                            \
		(out_ns) = rep_o_;                                             \
	} while (0)

/** Writes a binary PGM; v[i] mapped by (v - lo) / (hi - lo) to 0..255. */
int report_write_pgm(const char *path, const double *v, uint32_t w, uint32_t h, double lo,
		     double hi);

/** Creates dir and its parents (as mkdir -p); -1 and a message on failure. */
int report_mkdir_p(const char *dir);

/** Parses an unsigned decimal in [lo, hi]; -1 and a message otherwise. */
int report_parse_u32(const char *opt, const char *s, uint32_t lo, uint32_t hi, uint32_t *out);

/** Parses a double in [lo, hi]; -1 and a message otherwise. */
int report_parse_double(const char *opt, const char *s, double lo, double hi, double *out);

/** The header of the table that puts the talk's rows beside qrt's. */
void report_beside_header(const char *base);

/**
 * One line of that table: the talk's row (RMS, and the RMS of its base row)
 * beside qrt's (the same); returns 1 when the two ratios to the base agree
 * within +-25%, 0 when not.
 */
int report_beside_row(const char *talk, double talk_rms, double talk_base, const char *name,
		      double rms, double base);

#endif /* SCENES_REPORT_H */
