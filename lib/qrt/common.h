/* SPDX-License-Identifier: MIT */
/*
 * qrt/common.h - conventions shared by every qrt module: error codes,
 * the export marker and the library version.
 */
#ifndef QRT_COMMON_H
#define QRT_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Marks a symbol exported from libqrt.so; everything else is hidden. */
#if defined(_WIN32) || !defined(__GNUC__)
#define QRT_API
#else
#define QRT_API __attribute__((visibility("default")))
#endif

#define QRT_VERSION_MAJOR 0
#define QRT_VERSION_MINOR 1
#define QRT_VERSION_PATCH 0
#define QRT_VERSION_STRING "0.1.0"

/**
 * Error codes. Functions that can fail return 0 on success or one of these
 * (always negative). Intermittent source failures (QRT_EAGAIN,
 * QRT_EHEALTH_INTERMITTENT) may succeed when retried; permanent ones do not
 * until the source is reopened.
 */
enum qrt_error {
	QRT_OK = 0,
	QRT_EINVAL = -1,              /**< an argument is outside its documented domain */
	QRT_ERANGE = -2,              /**< a value is too large or too small for the call */
	QRT_EDEGENERATE = -3,         /**< a generator state that would never change */
	QRT_ENOTSUP = -4,             /**< not supported by this build or CPU */
	QRT_ENOSPC = -5,              /**< the caller's buffer or scratch is too small */
	QRT_ENODEV = -6,              /**< the entropy source is absent */
	QRT_EACCES = -7,              /**< the entropy source exists but may not be opened */
	QRT_EIO = -8,                 /**< the source failed to deliver (I/O error, short read) */
	QRT_EAGAIN = -9,              /**< temporarily not ready; retrying may succeed */
	QRT_EHEALTH_INTERMITTENT = -10, /**< a health test alarmed once; samples discarded */
	QRT_EHEALTH_PERMANENT = -11,  /**< health tests failed for good; reopen the source */
	QRT_ESTATE = -12,             /**< call not valid in the object's current state */
	QRT_ENUMERIC = -13,           /**< input not a finite number (NaN, infinity) */
	QRT_ETIMEDOUT = -14,          /**< a time or evaluation budget ran out */
	QRT_ERROR_LAST = -14
};

/*
 * Pointer arguments, one rule for the whole API:
 *
 *  - A function that returns a status (0 or a QRT_E... code) checks every
 *    pointer argument and returns QRT_EINVAL for a NULL one, writing
 *    nothing. The exceptions are documented where they apply, and are of
 *    three kinds only: an optional output (NULL means "not wanted"), a
 *    scratch buffer (NULL means "no scratch": QRT_ENOSPC when some is
 *    needed), and a buffer passed with its length, where (NULL, 0) is an
 *    empty buffer.
 *  - A function that returns a value rather than a status (qrt_mwc_next,
 *    qrt_mwc_u32, qrt_mwc_double, qrt_orient2d, qrt_fips_block,
 *    qrt_fips_update, ...) or returns nothing (qrt_mwc_seed64, qrt_mwc_jump,
 *    qrt_sha256_update, ...) has no way to report: its pointers must not be
 *    NULL, except that (NULL, 0) is an empty buffer there too.
 *
 * Scratch memory passed as void * may have any alignment: the size queries
 * include the slack the function needs to align it (unless a header says
 * otherwise and checks it).
 *
 * tests/test_contracts.c holds every status-returning function to this.
 */

/**
 * A short English message for an error code; never NULL. Unknown codes give
 * "unknown error".
 */
QRT_API const char *qrt_strerror(int code);

/** The symbolic name of an error code ("QRT_EINVAL"); never NULL. */
QRT_API const char *qrt_error_name(int code);

/** The library version as "MAJOR.MINOR.PATCH". */
QRT_API const char *qrt_version(void);

#ifdef __cplusplus
}
#endif

#endif /* QRT_COMMON_H */
