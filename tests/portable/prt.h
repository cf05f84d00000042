/* SPDX-License-Identifier: MIT */
/*
 * tests/portable/prt.h - the portable check runner: no cmocka, no OS calls,
 * only printf. It runs hosted (Linux, -m32, sanitizers), on Windows under
 * Wine and on a Cortex-M3 under qemu with semihosting (docs/cross.md).
 *
 * A module file tests/portable/kat_NAME.c defines  void prt_kat_NAME(void),
 * calls prt_group() to open each named group of checks, and checks with
 * PRT_CHECK / PRT_EQ. The module is registered by one line in runner.c.
 */
#ifndef QRT_PRT_H
#define QRT_PRT_H

#include <stdint.h>

/* How hard the long loops work. The hosted default follows the issue
 * (10^6 outputs per path); a build may lower it (the firmware does not need
 * to: see docs/cross.md for the measured run times). */
#ifndef PRT_IDENTITY_N
#define PRT_IDENTITY_N 1000000L
#endif

/** Closes the open group (printing its line) and opens a new one. */
void prt_group(const char *name);

/**
 * Context shown with every failure until changed, e.g. prt_where("seed", 3)
 * inside a loop over seeds. label NULL clears it.
 */
void prt_where(const char *label, uint64_t value);

/** Counts one check; prints file:line and the expression if ok is 0. */
int prt_check_(int ok, const char *file, int line, const char *expr);

/** Counts one check of got == want (as uint64_t), printing both on failure. */
int prt_eq_(uint64_t got, uint64_t want, const char *file, int line, const char *expr);

/** Counts one check of bit-identical doubles, printing both as hex bits. */
int prt_eq_double_(double got, double want, const char *file, int line, const char *expr);

#define PRT_CHECK(c) prt_check_((c) ? 1 : 0, __FILE__, __LINE__, #c)
#define PRT_EQ(got, want) \
	prt_eq_((uint64_t)(got), (uint64_t)(want), __FILE__, __LINE__, #got " == " #want)
#define PRT_EQ_DOUBLE(got, want) \
	prt_eq_double_((got), (want), __FILE__, __LINE__, #got " == " #want)

/** Writes v in decimal to buf (at least 21 bytes); returns buf. printf's
 * %llu is not dependable on every target (old msvcrt, newlib-nano). */
char *prt_u64(char *buf, uint64_t v);

#define PRT_N_OF(a) (sizeof(a) / sizeof((a)[0]))

#endif
