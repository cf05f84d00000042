/* SPDX-License-Identifier: MIT */
/* Private: what a platform supplies to the backends that are shared code in
 * lib/entropy/ - the split of libusb's threads_posix.c / threads_windows.c.
 *
 *  - jitter.c (qrt_backend_jitter, qrt_backend_jitter_busy): timer test,
 *    adaptive busy loop, sampling, the tables. The platform gives the clock,
 *    the sleep and the busy loop (platform/jitter_posix.c, jitter_win.c).
 *  - os.c (qrt_backend_os): probe, buffering, the table. The platform gives
 *    its generator (platform/os_linux.c, os_win.c).
 *  - registry.c (qrt_platform_backend*): the lookups. The platform gives the
 *    list of backends it has (platform/registry_linux.c, registry_win.c).
 *
 * The hooks are named qrtp_ (platform-private). A build without these files
 * (the firmware) has none of these backends; nothing else in the core names
 * them, so it never links the hooks. */
#ifndef QRTI_PLATFORM_H
#define QRTI_PLATFORM_H

#include "qrt/platform.h"

/* ---- jitter: platform/jitter_*.c ---------------------------------------- */

/* The monotonic clock, in ticks: 0, or QRT_EIO if reading it failed. */
int qrtp_jitter_now(void *user, uint64_t *ticks);
/* The timed 1 ms sleep (loops is 0). */
void qrtp_jitter_sleep(void *user, uint32_t loops);
/* The timed busy loop of `loops` iterations, which the compiler must not
 * remove. */
void qrtp_jitter_spin(void *user, uint32_t loops);
/* Whether the clock can resolve the jitter (POSIX: clock_getres <= 1 us;
 * Windows: QueryPerformanceFrequency >= 1 MHz): 0, or QRT_ENOTSUP with a
 * reason. Called only when qrtp_jitter_now is the clock in use. */
int qrtp_jitter_clock_check(char *reason, size_t len);
/* Names for reasons and listings: the clock ("CLOCK_MONOTONIC") and the
 * sleep ("a 1 ms nanosleep"), and the two backends' summaries. */
extern const char qrtp_jitter_clock_name[];
extern const char qrtp_jitter_sleep_name[];
extern const char qrtp_jitter_summary_sleep[];
extern const char qrtp_jitter_summary_busy[];

/* ---- os: platform/os_*.c ------------------------------------------------ */

/* Fills buf with n bytes of the OS generator (n <= 256). nonblock: fail
 * with QRT_EAGAIN rather than wait for a generator that is not yet seeded.
 * 0, or QRT_EAGAIN / QRT_ENOTSUP (no such call) / QRT_EIO, with a reason. */
int qrtp_os_random(uint8_t *buf, size_t n, int nonblock, char *reason, size_t len);
/* The backend's summary: "the operating system's generator: getrandom(2)". */
extern const char qrtp_os_summary[];

/* ---- registry: platform/registry_*.c ------------------------------------ */

/* The backends this build has, in listing order. */
extern const qrt_source_backend *const qrtp_backends[];
extern const size_t qrtp_backend_count;

#endif
