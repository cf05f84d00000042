/* SPDX-License-Identifier: MIT */
/*
 * qrt/fwh.h - the Intel 82802 firmware-hub RNG (the "840 chip set" RNG of
 * slide 3), bare-metal driver. Register addresses and the polling budget
 * follow Linux's drivers/char/hw_random/intel-rng.c:
 *
 *   0xFFBC015F  hardware status: 0x40 RNG present, 0x01 RNG enabled
 *   0xFFBC0160  status:          0x01 data present
 *   0xFFBC0161  data:            one random byte
 *
 * Each byte waits for "data present" at most QRT_FWH_POLLS times, with a
 * QRT_FWH_POLL_US microsecond delay between polls. All register access and
 * delays go through hooks the firmware provides, so the same code runs on
 * the host against a register-level model (tests/test_fwh.c).
 *
 * The backend (qrt_backend_fwh, qrt/platform.h) takes a
 * `const struct qrt_fwh_hooks *` as its open() config; with NULL it reports
 * QRT_ENOTSUP (a hosted OS owns those addresses; on Linux the same chip is
 * /dev/hwrng with driver "intel-rng").
 */
#ifndef QRT_FWH_H
#define QRT_FWH_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

#define QRT_FWH_HW_STATUS 0xFFBC015Fu   /**< hardware status register */
#define QRT_FWH_STATUS 0xFFBC0160u      /**< status register */
#define QRT_FWH_DATA 0xFFBC0161u        /**< data register */
#define QRT_FWH_PRESENT 0x40u           /**< hw status: RNG present */
#define QRT_FWH_ENABLED 0x01u           /**< hw status: RNG enabled */
#define QRT_FWH_DATA_PRESENT 0x01u      /**< status: a byte is ready */
#define QRT_FWH_POLLS 20u               /**< polls per byte */
#define QRT_FWH_POLL_US 10u             /**< microseconds between polls */

/** Register and delay hooks provided by the firmware (or a test model). */
struct qrt_fwh_hooks {
	uint8_t (*read8)(void *user, uint32_t addr);
	void (*write8)(void *user, uint32_t addr, uint8_t v);
	void (*delay_us)(void *user, uint32_t us);
	void *user;
};

/**
 * Reads n bytes, each after waiting for "data present". Returns 0, or
 * QRT_ETIMEDOUT when a byte was not ready within QRT_FWH_POLLS polls (the
 * buffer is then zeroed). *polls (if non-NULL) receives the total polls.
 */
QRT_API int qrt_fwh_read_bytes(const struct qrt_fwh_hooks *hk, uint8_t *out,
			       size_t n, uint32_t *polls);

#ifdef __cplusplus
}
#endif

#endif /* QRT_FWH_H */
