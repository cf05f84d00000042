/* SPDX-License-Identifier: MIT */
/* Intel 82802 firmware-hub RNG, bare metal: see qrt/fwh.h. */
#include "qrt/fwh.h"
#include "qrt/platform.h"
#include "qrt/sha256.h"
#include "qrti_text.h"

#include <string.h>

int qrt_fwh_read_bytes(const struct qrt_fwh_hooks *hk, uint8_t *out, size_t n,
		       uint32_t *polls)
{
	uint32_t total = 0;
	size_t i;
	if (!hk || !hk->read8 || !hk->delay_us || (!out && n))
		return QRT_EINVAL;
	for (i = 0; i < n; i++) {
		unsigned k;
		int ready = 0;
		for (k = 0; k < QRT_FWH_POLLS; k++) {
			total++;
			if (hk->read8(hk->user, QRT_FWH_STATUS) &
			    QRT_FWH_DATA_PRESENT) {
				ready = 1;
				break;
			}
			hk->delay_us(hk->user, QRT_FWH_POLL_US);
		}
		if (!ready) {
			if (polls)
				*polls = total;
			qrt_wipe(out, n);
			return QRT_ETIMEDOUT;
		}
		out[i] = hk->read8(hk->user, QRT_FWH_DATA);
	}
	if (polls)
		*polls = total;
	return 0;
}

struct fwh_ctx {
	struct qrt_fwh_hooks hk;
};

/* Four bits per byte: half the width. The 82802's von Neumann corrected
 * output was measured near 8 bits/byte (Jun and Kocher, 1999), but the
 * claim is ours to defend without a device to measure. */
#define FWH_H_MILLIBITS 4000u

static int fwh_check(const struct qrt_fwh_hooks *hk, char *reason, size_t len)
{
	uint8_t hw;
	if (!hk) {
		qrti_text_set(reason, len,
			      "bare metal only: needs firmware register hooks "
			      "(on Linux this chip is hwrng, driver intel-rng)");
		return QRT_ENOTSUP;
	}
	if (!hk->read8 || !hk->write8 || !hk->delay_us) {
		qrti_text_set(reason, len, "incomplete register hooks");
		return QRT_EINVAL;
	}
	hw = hk->read8(hk->user, QRT_FWH_HW_STATUS);
	if (!(hw & QRT_FWH_PRESENT)) {
		qrti_text_set(reason, len, "no firmware-hub RNG: hw status ");
		qrti_text_hex(reason, len, hw, 1);
		qrti_text_cat(reason, len, " at 0xffbc015f lacks the present bit 0x40");
		return QRT_ENODEV;
	}
	return 0;
}

static int fwh_probe(const void *config, char *reason, size_t len)
{
	return fwh_check((const struct qrt_fwh_hooks *)config, reason, len);
}

static int fwh_open(void *ctx, const void *config, qrt_source_info *info,
		    char *reason, size_t len)
{
	struct fwh_ctx *c = (struct fwh_ctx *)ctx;
	const struct qrt_fwh_hooks *hk = (const struct qrt_fwh_hooks *)config;
	uint8_t hw;
	int rc = fwh_check(hk, reason, len);
	if (rc)
		return rc;
	hw = hk->read8(hk->user, QRT_FWH_HW_STATUS);
	if (!(hw & QRT_FWH_ENABLED)) {
		hk->write8(hk->user, QRT_FWH_HW_STATUS,
			   (uint8_t)(hw | QRT_FWH_ENABLED));
		hw = hk->read8(hk->user, QRT_FWH_HW_STATUS);
		if (!(hw & QRT_FWH_ENABLED)) {
			qrti_text_set(reason, len,
				      "firmware-hub RNG did not enable: hw status ");
			qrti_text_hex(reason, len, hw, 1);
			return QRT_EIO;
		}
	}
	c->hk = *hk;
	info->sample_bits = 8;
	info->h_millibits = FWH_H_MILLIBITS;
	return 0;
}

static int fwh_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		    size_t len)
{
	struct fwh_ctx *c = (struct fwh_ctx *)ctx;
	uint8_t b[64];
	size_t done = 0;
	while (done < n) {
		size_t k = n - done < sizeof b ? n - done : sizeof b, i;
		uint32_t polls = 0;
		int rc = qrt_fwh_read_bytes(&c->hk, b, k, &polls);
		if (rc) {
			qrti_text_set(reason, len, "firmware-hub RNG: no data after ");
			qrti_text_u64(reason, len, QRT_FWH_POLLS);
			qrti_text_cat(reason, len, " polls of 10 us (byte ");
			qrti_text_u64(reason, len, done + 1);
			qrti_text_cat(reason, len, ")");
			return rc;
		}
		for (i = 0; i < k; i++)
			samples[done + i] = b[i];
		done += k;
	}
	qrt_wipe(b, sizeof b);
	return 0;
}

const qrt_source_backend qrt_backend_fwh = {
	.name = "fwh",
	.summary = "Intel 82802 firmware-hub RNG registers (bare metal, hooks)",
	.claim = { .sample_bits = 8, .h_millibits = FWH_H_MILLIBITS },
	.ctx_size = sizeof(struct fwh_ctx),
	.probe = fwh_probe,
	.open = fwh_open,
	.read = fwh_read,
};
