/* SPDX-License-Identifier: MIT */
/*
 * qrt/platform.h - the entropy backends this build has, and their configs.
 *
 * Most backend tables live in platform/ (one file each; platform/platform.mk
 * picks the files for the target). Those whose logic every platform shares
 * live in lib/entropy/ and take only their OS calls from a platform file
 * (jitter, jitter-busy and os; the registry's lookups likewise), and
 * qrt_backend_fwh is portable. A backend that is declared here but not
 * compiled for the target is simply absent from qrt_platform_backend(); use
 * qrt_platform_find() rather than naming the symbol in portable code.
 *
 * Every config is optional (NULL: the real device). The hooks exist so tests
 * can inject faults (a carry flag that never sets, EIO, a coarse clock)
 * without changing the code under test.
 */
#ifndef QRT_PLATFORM_H
#define QRT_PLATFORM_H

#include "qrt/common.h"
#include "qrt/source.h"
#include "qrt/fwh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Number of backends compiled into this build. */
QRT_API size_t qrt_platform_backend_count(void);
/** Backend i (0-based), or NULL past the end. */
QRT_API const qrt_source_backend *qrt_platform_backend(size_t i);
/** The backend with that name, or NULL if this build has none. */
QRT_API const qrt_source_backend *qrt_platform_find(const char *name);

/* ---- RDRAND / RDSEED (platform/rdrand.c, platform/rdseed.c) ---------- */

/**
 * Replaces the instruction (tests). step() stores a value and returns the
 * carry flag (1: valid). NULL step means the real instruction.
 */
struct qrt_rdrand_config {
	int (*step)(void *user, uint64_t *value);
	void *user;
};
/** RDRAND retries per sample before QRT_EIO. */
#define QRT_RDRAND_RETRIES 10
/** RDSEED retries (each after a `pause`) per sample before QRT_EAGAIN. */
#define QRT_RDSEED_RETRIES 1024

/* ---- Linux /dev/hwrng (platform/hwrng_linux.c) ------------------------ */

/**
 * Paths and hooks (tests). NULL members take the defaults: "/dev/hwrng",
 * "/sys/class/misc/hw_random/rng_current", open(2), read(2), close(2). Hooks
 * return a descriptor or byte count, or -errno.
 */
struct qrt_hwrng_config {
	const char *dev_path;
	const char *current_path;
	int (*open_fn)(void *user, const char *path);
	long (*read_fn)(void *user, int fd, void *buf, size_t n);
	void (*close_fn)(void *user, int fd);
	void *user;
};

/* ---- sleep / busy-loop jitter (lib/entropy/jitter.c) ------------------ */

/*
 * The jitter backends are shared code (lib/entropy/jitter.c); each platform
 * file (platform/jitter_posix.c, platform/jitter_win.c) supplies only its
 * clock, its 1 ms sleep and its busy loop. config: optional const struct
 * qrt_jitter_config * whose hooks replace the platform's (tests compile a
 * mock clock); NULL members keep the platform's.
 *
 * now() returns a tick count (ns on POSIX, QueryPerformanceCounter ticks on
 * Windows) and 0, or a negative code. wait(user, loops) is the delay being
 * timed: the 1 ms sleep (loops is 0) or, for jitter-busy, a busy loop of
 * `loops` iterations.
 */
struct qrt_jitter_config {
	int (*now)(void *user, uint64_t *ticks);
	void (*wait)(void *user, uint32_t loops);
	void *user;
	/** The claim's ceiling in millibits (0: the backend's, its .claim). */
	uint32_t ceiling_millibits;
};
/**
 * Timer test at open: deltas taken, and the minimum number of distinct low
 * bytes among them (sleep variant; the busy loop's deltas are short, so its
 * lower claim gets a lower bar).
 */
#define QRT_JITTER_CAL_SAMPLES 64
#define QRT_JITTER_CAL_MIN_DISTINCT 16
#define QRT_JITTER_CAL_MIN_DISTINCT_BUSY 4
/**
 * The busy loop adapts to the clock: it starts at QRT_JITTER_BUSY_LOOPS_MIN
 * iterations and doubles (at most QRT_JITTER_BUSY_DOUBLINGS times) until
 * every one of the timer test's deltas spans at least
 * QRT_JITTER_BUSY_MIN_TICKS ticks and the test passes. A 1 us loop spans
 * ~1000 ticks of a ns clock but only ~10 of Windows' 10 MHz
 * QueryPerformanceCounter, where a fixed loop sometimes failed the test.
 */
/**
 * The claim is measured at open (SP 800-90B's estimators cannot be trusted
 * with a timer on an unknown machine, so the source measures itself): after
 * the timer test, QRT_JITTER_ASSESS_SLEEP (QRT_JITTER_ASSESS_BUSY) samples
 * are collected, not used, and assessed with qrt_sp90b_assess() - MCV,
 * t-tuple, LRS, MultiMCW and lag on the samples, every estimator but t-tuple
 * and LRS on their bits (the ones whose memory the context can hold). Of the
 * lowest estimate H the source claims
 *     claim = min(ceiling, floor(1000 H * QRT_JITTER_CLAIM_NUM /
 *                                QRT_JITTER_CLAIM_DEN)) millibits
 * and refuses itself (QRT_ENOTSUP, with the numbers) when that is below
 * QRT_JITTER_FLOOR_MILLIBITS. Why 1/4: docs/entropy.md, "Claims".
 */
#define QRT_JITTER_ASSESS_SLEEP 1024u
#define QRT_JITTER_ASSESS_BUSY 100000u
#define QRT_JITTER_CLAIM_NUM 1u
#define QRT_JITTER_CLAIM_DEN 4u
#define QRT_JITTER_FLOOR_MILLIBITS 30u
#define QRT_JITTER_BUSY_LOOPS_MIN 1024u
#define QRT_JITTER_BUSY_DOUBLINGS 12u
#define QRT_JITTER_BUSY_MIN_TICKS 64u

/* ---- USB bulk devices via libusb-1.0 (platform/usb_libusb.c) ---------- */

/** A bulk-endpoint device profile. */
typedef struct qrt_usb_profile {
	const char *name;
	uint16_t vid, pid;
	uint8_t interface;
	uint8_t endpoint;       /**< bulk IN endpoint address (0x8N) */
	uint8_t word_bytes;     /**< bytes per sample on the wire (1 or 2, LE) */
	uint8_t sample_bits;    /**< valid low bits per word */
	uint32_t h_millibits;   /**< claimed min-entropy per sample */
	uint32_t timeout_ms;
} qrt_usb_profile;
/** The built-in profiles (ChaosKey raw and cooked endpoints). */
QRT_API extern const qrt_usb_profile qrt_usb_profiles[];
QRT_API extern const size_t qrt_usb_profile_count;
/** config for qrt_backend_usb: a profile (NULL: the first one found). */
struct qrt_usb_config {
	const qrt_usb_profile *profile;
};

/* ---- HID devices via hidapi (platform/hid_hidapi.c) ------------------- */

/** A HID device profile: input reports carrying random bytes. */
typedef struct qrt_hid_profile {
	const char *name;
	uint16_t vid, pid;
	uint8_t report_id;      /**< 0: the device uses no report IDs */
	uint8_t report_len;     /**< bytes per input report incl. the ID byte */
	uint8_t data_offset;    /**< first random byte in the report */
	uint8_t data_len;       /**< random bytes per report */
	uint32_t h_millibits;   /**< claimed min-entropy per byte */
	int timeout_ms;
} qrt_hid_profile;
QRT_API extern const qrt_hid_profile qrt_hid_profiles[];
QRT_API extern const size_t qrt_hid_profile_count;
struct qrt_hid_config {
	const qrt_hid_profile *profile;
};

/* ---- the backends ------------------------------------------------------ */
QRT_API extern const qrt_source_backend qrt_backend_rdrand;
QRT_API extern const qrt_source_backend qrt_backend_rdseed;
QRT_API extern const qrt_source_backend qrt_backend_hwrng;
QRT_API extern const qrt_source_backend qrt_backend_fwh;
QRT_API extern const qrt_source_backend qrt_backend_jitter;
QRT_API extern const qrt_source_backend qrt_backend_jitter_busy;
QRT_API extern const qrt_source_backend qrt_backend_usb;
QRT_API extern const qrt_source_backend qrt_backend_hid;
QRT_API extern const qrt_source_backend qrt_backend_os;

#ifdef __cplusplus
}
#endif

#endif /* QRT_PLATFORM_H */
