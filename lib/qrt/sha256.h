/* SPDX-License-Identifier: MIT */
/*
 * qrt/sha256.h - SHA-256 (FIPS 180-4), the conditioning hash of the entropy
 * sources. Portable C99, caller-owned state, no allocation. Tested against
 * the FIPS 180-2 Appendix B examples (tests/test_sha256.c).
 */
#ifndef QRT_SHA256_H
#define QRT_SHA256_H

#include "qrt/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Digest size in bytes. */
#define QRT_SHA256_SIZE 32u
/** Block size in bytes. */
#define QRT_SHA256_BLOCK 64u

/** Hash state. */
typedef struct qrt_sha256 {
	uint32_t h[8];
	uint64_t bytes;         /**< message length so far */
	uint8_t buf[64];
	uint32_t fill;          /**< bytes in buf */
} qrt_sha256;

/** Starts a new hash. */
QRT_API void qrt_sha256_init(qrt_sha256 *s);

/** Absorbs len bytes (data may be NULL when len is 0). */
QRT_API void qrt_sha256_update(qrt_sha256 *s, const void *data, size_t len);

/** Writes the 32-byte digest and wipes the state. */
QRT_API void qrt_sha256_final(qrt_sha256 *s, uint8_t out[QRT_SHA256_SIZE]);

/** One-shot digest of len bytes. */
QRT_API void qrt_sha256_digest(const void *data, size_t len,
				uint8_t out[QRT_SHA256_SIZE]);

/**
 * Zeroes n bytes through a volatile pointer, so the compiler cannot drop the
 * stores as dead (use it for every secret that goes out of scope).
 */
QRT_API void qrt_wipe(void *p, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* QRT_SHA256_H */
