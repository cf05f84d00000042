/* SPDX-License-Identifier: MIT */
/* Private: the portable half of the jitter backends (timer test and
 * sampling over the clock/wait hooks); platform/jitter_posix.c and
 * platform/jitter_win.c supply the real clocks and the backend tables. */
#ifndef QRTI_JITTER_H
#define QRTI_JITTER_H

#include "qrt/platform.h"

struct qrti_jitter {
	struct qrt_jitter_config cfg;
	int busy; /* 1: busy-loop variant (lower bar in the timer test) */
};

/* Timer test: QRT_JITTER_CAL_SAMPLES deltas; QRT_ENOTSUP with a reason for
 * a stuck clock, all-equal deltas or too few distinct low bytes. */
int qrti_jitter_calibrate(struct qrti_jitter *j, char *reason, size_t len);

/* n samples: the low byte of each delta. QRT_EIO if the clock stops. */
int qrti_jitter_read(struct qrti_jitter *j, uint64_t *samples, size_t n,
		     char *reason, size_t len);

/* One delta (for probes); QRT_EDEGENERATE when the clock did not advance. */
int qrti_jitter_delta(struct qrti_jitter *j, uint64_t *d);

#endif
