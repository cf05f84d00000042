/* SPDX-License-Identifier: MIT */
/* A scripted entropy backend for the tests: sample i is a fixed function of
 * (seed, i), so a test knows every value the source produced, and faults
 * start at a chosen sample index. */
#ifndef QRT_TEST_MOCK_SOURCE_H
#define QRT_TEST_MOCK_SOURCE_H

#include "qrt/qrt.h"

enum mock_fault {
	MOCK_NONE = 0,
	MOCK_STUCK,    /* constant 0x5A from fault_at on */
	MOCK_ALLONES,  /* all bits set from fault_at on */
	MOCK_GLITCH,   /* constant for fault_len samples, then healthy again */
	MOCK_EIO,      /* the read covering fault_at fails with QRT_EIO */
	MOCK_EAGAIN,   /* ... fails once with QRT_EAGAIN, then recovers */
	MOCK_NODEV,    /* ... fails with QRT_ENODEV (unplug) */
	MOCK_WIDE,     /* sample fault_at has a bit above the declared width */
	MOCK_COUNTER   /* a counter (k mod 2^bits) from fault_at on */
};

struct mock_config {
	uint32_t sample_bits;
	uint32_t h_millibits;
	uint64_t seed;
	int fault;
	uint64_t fault_at;
	uint64_t fault_len;
	int open_rc;        /* non-zero: open() fails with it */
};

extern const qrt_source_backend mock_backend;

/* The healthy value of sample i. */
uint64_t mock_good(const struct mock_config *c, uint64_t i);
/* Samples the mock has produced so far for the open source s. */
uint64_t mock_produced(const qrt_source *s);
/* 1 when every byte of p[0..n) is zero. */
int all_zero(const void *p, size_t n);

#endif
