/* SPDX-License-Identifier: MIT */
/* Shared by tests/test_usb.c and tests/test_hid.c: the scenario a test
 * binary runs under umockdev-run (tests/entropy.mk sets it) and the LCG the
 * recordings were generated with (tests/umockdev/make_recordings.py). */
#ifndef QRT_TEST_UMOCKDEV_UTIL_H
#define QRT_TEST_UMOCKDEV_UTIL_H

#include <stdint.h>

/* NULL when not running under umockdev-run with a scenario. */
const char *umockdev_scenario(void);
/* Skips (printing why) unless the scenario is `name`. */
void need_scenario(const char *name);

struct lcg {
	uint32_t s;
};
static inline uint32_t lcg_next(struct lcg *g)
{
	g->s = g->s * 1103515245u + 12345u;
	return g->s >> 16;
}

#endif
