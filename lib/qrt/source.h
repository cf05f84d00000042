/* SPDX-License-Identifier: MIT */
/*
 * qrt/source.h - the entropy source interface (slides 3-4 of the talk).
 *
 * A backend is a `const` table of function pointers (struct
 * qrt_source_backend), in the spirit of libusb's usbi_os_backend and
 * BearSSL's class pointers: one table per backend, one file per backend
 * under platform/ (or in lib/ for the bare-metal firmware-hub driver). The
 * backend declares how much private context it needs; the caller provides
 * that memory. Nothing here allocates.
 *
 * A qrt_source wraps one backend and the SP 800-90B health state of its raw
 * samples (qrt/health.h). The wrapper is the only way samples leave the
 * library: every raw sample passes the repetition count test and the
 * adaptive proportion test before it, or anything derived from it, is
 * returned. The start-up test (QRT_HEALTH_STARTUP_SAMPLES samples, discarded)
 * runs in qrt_source_open() and again after every intermittent alarm.
 *
 * Failure policy (see also qrt/health.h):
 *  - QRT_EHEALTH_INTERMITTENT: one health alarm during normal operation. The
 *    call's output is wiped (zeroed) and not delivered; the APT window
 *    restarts; the next read first re-runs the start-up test.
 *  - QRT_EHEALTH_PERMANENT: an alarm during a start-up test (including the
 *    re-test after an intermittent alarm, so two alarms within one start-up
 *    window, or any stuck source, end here). The source is failed.
 *  - QRT_EAGAIN from a backend: nothing delivered from that call, state kept.
 *  - Any other backend error (QRT_EIO, QRT_ENODEV for an unplug, ...): the
 *    source is failed with that code.
 * A failed source returns its failure code from every later read, delivers
 * nothing, and keeps the reason text, until qrt_source_close() and a new
 * qrt_source_open().
 */
#ifndef QRT_SOURCE_H
#define QRT_SOURCE_H

#include "qrt/common.h"
#include "qrt/health.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Size of the human-readable reason buffers (including the NUL). */
#define QRT_SOURCE_REASON_MAX 192

/** One word of backend context storage: an array of these has the
 * alignment every backend context needs. */
typedef union qrt_source_ctx_word {
	uint64_t u;
	void *p;
	double d;
	void (*f)(void);
} qrt_source_ctx_word;

/** Helper for QRT_SOURCE_CTX_ALIGN (not for use). */
struct qrt_source_align_probe_ {
	char c;
	qrt_source_ctx_word w;
};

/**
 * Required alignment of the caller-provided backend context: that of
 * qrt_source_ctx_word inside arrays and structs (8 on x86-64 and ARM, 4 on
 * i386). Declare the memory as an array of qrt_source_ctx_word, or use
 * malloc().
 */
#define QRT_SOURCE_CTX_ALIGN offsetof(struct qrt_source_align_probe_, w)

/** What an opened backend delivers: set by the backend's open(). */
typedef struct qrt_source_info {
	uint32_t sample_bits; /**< valid low bits per raw sample, 1..64 */
	/**
	 * Claimed min-entropy per raw sample in thousandths of a bit,
	 * 1 .. 1000 * sample_bits. Every cutoff and the conditioning rate
	 * follow from this claim.
	 */
	uint32_t h_millibits;
	/*
	 * How a source that measures itself at open (jitter, jitter-busy)
	 * settled its claim; all zero (assessed_by -1) for a fixed claim:
	 * h_millibits = min(ceiling_millibits, the fraction of
	 * assessed_millibits that the backend states, qrt/platform.h).
	 */
	uint32_t assessed_millibits; /**< lowest estimate of the start-up assessment */
	uint32_t assessed_samples;   /**< samples that assessment used */
	int32_t assessed_by;         /**< its estimator (enum qrt_sp90b_estimator), + 16 when it
					  ran on the bitstring; -1 when none */
	uint32_t ceiling_millibits;  /**< the ceiling the claim may not exceed */
} qrt_source_info;

/**
 * A backend: one `const` table per source, in the manner of libusb's
 * usbi_os_backend. Fill it with C99 designated initializers
 * (`.probe = rdrand_probe`), so that adding or reordering a field never
 * shifts the others. Each field below is marked REQUIRED or OPTIONAL; the
 * core checks the optional ones for NULL, and qrt_source_probe() and
 * qrt_source_open() refuse (QRT_EINVAL) a table whose required fields are
 * missing. The core never calls the OS itself. `config` is backend-specific
 * (documented with each backend, NULL means "the default device, the real
 * hardware"); backends use it for device paths, USB profiles and the
 * injectable hooks that tests use.
 *
 * Each function that can fail returns 0 or a negative QRT_E... code and then
 * writes a one-line human reason (NUL-terminated, truncated to reason_len)
 * that names the cause, e.g. "CPUID.(EAX=7):EBX bit 18 (RDSEED) is clear".
 */
typedef struct qrt_source_backend {
	/** REQUIRED. Short stable name: "rdrand", "hwrng", "jitter", ... */
	const char *name;
	/** REQUIRED. One-line description for listings. */
	const char *summary;
	/**
	 * REQUIRED. The default claim: what open() reports for config ==
	 * NULL, or for a source that measures itself at open (the jitter
	 * backends) the ceiling it will not exceed.
	 */
	qrt_source_info claim;
	/** REQUIRED. Bytes of private context this backend needs (at least 1). */
	size_t ctx_size;

	/**
	 * REQUIRED. Whether the source exists and could be opened: 0,
	 * QRT_ENODEV (absent), QRT_EACCES (present but not permitted) or
	 * QRT_ENOTSUP (this build or CPU cannot have it). Cheap; opens
	 * nothing that stays open.
	 */
	int (*probe)(const void *config, char *reason, size_t reason_len);

	/**
	 * REQUIRED. Opens the source into ctx (ctx_size bytes, zeroed by the
	 * caller) and fills *info. May run a backend-specific sanity check
	 * (e.g. RDRAND's "8 samples must mostly differ") or measure the
	 * source and settle its claim (the jitter backends). On failure ctx
	 * needs no close().
	 */
	int (*open)(void *ctx, const void *config, qrt_source_info *info,
		    char *reason, size_t reason_len);

	/**
	 * REQUIRED. Reads exactly n raw samples (each in the low
	 * info.sample_bits bits of a uint64_t, higher bits zero) or fails. A
	 * short delivery is a failure (QRT_EIO, with a reason saying how many
	 * arrived), never a smaller n. QRT_EAGAIN means "retry later"; every
	 * other error means the source is gone or broken.
	 */
	int (*read)(void *ctx, uint64_t *samples, size_t n, char *reason,
		    size_t reason_len);

	/**
	 * OPTIONAL (NULL: open() acquires nothing). Releases what open()
	 * acquired. The core wipes the whole context after it, so a backend
	 * need not wipe secrets itself.
	 */
	void (*close)(void *ctx);
} qrt_source_backend;

/** Source states (qrt_source.state). */
enum qrt_source_state {
	QRT_SOURCE_CLOSED = 0,
	QRT_SOURCE_STARTUP = 1, /**< start-up test pending (after an alarm) */
	QRT_SOURCE_READY = 2,
	QRT_SOURCE_FAILED = 3   /**< permanent; see fail_code and reason */
};

/**
 * An opened source: a backend, its context and its health state.
 *
 * The caller owns the struct but writes none of its fields; only the
 * qrt_source_* functions do. A caller may READ every field documented here,
 * at any time after qrt_source_open() (also after it failed: then backend
 * and reason say what was tried and why it failed) and until
 * qrt_source_close(): `backend` (name, summary), `info` (the width and the
 * claim the source settled on), `state`, `fail_code`, `samples_per_block`,
 * the counters and `health` (cutoffs and alarm counts). `ctx` is the
 * backend's private memory: opaque. Prefer qrt_source_reason() to reading
 * `reason` directly.
 */
typedef struct qrt_source {
	const qrt_source_backend *backend;
	void *ctx;                 /**< opaque: caller-provided, backend->ctx_size bytes */
	qrt_source_info info;      /**< what open() reported: width and claim */
	qrt_health health;         /**< health state and cutoffs (qrt/health.h) */
	int state;                 /**< enum qrt_source_state */
	int fail_code;             /**< the error a failed source returns */
	uint32_t samples_per_block; /**< raw samples per 32-byte conditioned block */
	uint64_t samples_read;     /**< raw samples taken from the backend */
	uint64_t samples_discarded; /**< samples wiped because of an alarm or error */
	uint32_t intermittent;     /**< intermittent alarms since open */
	char reason[QRT_SOURCE_REASON_MAX]; /**< the last failure, "" if none */
} qrt_source;

/**
 * Probes a backend (qrt_source_backend.probe) with a NUL-terminated reason.
 * Returns QRT_EINVAL for a NULL backend, a table missing a required field
 * or a reason_len of 0.
 */
QRT_API int qrt_source_probe(const qrt_source_backend *b, const void *config,
			     char *reason, size_t reason_len);

/** The context size a backend needs (0 for NULL). */
QRT_API size_t qrt_source_ctx_size(const qrt_source_backend *b);

/**
 * Opens b into s using ctx_mem (ctx_size >= qrt_source_ctx_size(b) bytes,
 * aligned to QRT_SOURCE_CTX_ALIGN; it is zeroed here), sets up the health
 * tests for the backend's claim with false-alarm rate 2^-alpha_log2
 * (0 means QRT_HEALTH_ALPHA_LOG2_DEFAULT) and runs the start-up test.
 * Returns 0, QRT_EINVAL (bad arguments, a backend table missing a required
 * field, or an invalid claim), QRT_ENOSPC
 * (context too small), the backend's open() error, or the start-up result
 * (then the source is open but failed; close it). s->reason says why.
 */
QRT_API int qrt_source_open(qrt_source *s, const qrt_source_backend *b,
			    const void *config, void *ctx_mem, size_t ctx_size,
			    unsigned alpha_log2);

/**
 * Writes n health-tested raw samples. On any error the n samples are zeroed
 * (nothing from the failed call is delivered) and the code is returned.
 */
QRT_API int qrt_source_read_raw(qrt_source *s, uint64_t *samples, size_t n);

/**
 * Writes len conditioned (full-entropy) bytes: each 32-byte block is
 * SHA-256 of s->samples_per_block health-tested raw samples, enough to
 * carry QRT_CONDITION_INPUT_BITS of claimed min-entropy (the rule in
 * qrt/health.h, qrt_condition_samples()). On error out is zeroed.
 */
QRT_API int qrt_source_read(qrt_source *s, uint8_t *out, size_t len);

/**
 * Closes the backend, wipes the context and the health state. Safe on a
 * closed or failed source and on a source whose open() failed.
 */
QRT_API void qrt_source_close(qrt_source *s);

/** The last failure reason ("" when none); never NULL. */
QRT_API const char *qrt_source_reason(const qrt_source *s);

/** Bytes each raw sample takes in qrt_source_pack(): 1, 2, 4 or 8. */
QRT_API unsigned qrt_source_sample_bytes(uint32_t sample_bits);

/**
 * Packs n samples of sample_bits bits into little-endian words of
 * qrt_source_sample_bytes() bytes each. Returns QRT_ENOSPC if out_len is
 * too small, QRT_EINVAL for a bad width.
 */
QRT_API int qrt_source_pack(const uint64_t *samples, size_t n,
			    uint32_t sample_bits, uint8_t *out, size_t out_len);

#ifdef __cplusplus
}
#endif

#endif /* QRT_SOURCE_H */
