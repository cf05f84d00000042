/* SPDX-License-Identifier: MIT */
/* HID-class entropy devices through hidapi (hidraw): qrt_backend_hid, see
 * qrt/platform.h. config: optional const struct qrt_hid_config *. */
#include "qrt/platform.h"
#include "qrt/sha256.h"

#include <hidapi.h>
#include <stdio.h>
#include <string.h>
#include <wchar.h>

/* pid.codes 1209:0001 is the shared test PID; the profile describes a
 * device sending 64-byte input reports with report ID 1 followed by 63
 * random bytes (our umockdev model, tests/umockdev/hid-rng.*). Real
 * devices get a row here with their own layout and claim. */
const qrt_hid_profile qrt_hid_profiles[] = {
	{ "pidcodes-test-rng", 0x1209, 0x0001, 1, 64, 1, 63, 4000u, 1000 },
};
const size_t qrt_hid_profile_count = sizeof qrt_hid_profiles / sizeof qrt_hid_profiles[0];

struct hid_ctx {
	hid_device *dev;
	const qrt_hid_profile *prof;
	int inited;
	unsigned char buf[256];
	int have, pos;
};

/* Enumerates everything and filters here: hidapi 0.13's hidraw backend
 * returned nothing for a VID/PID filter on devices it lists unfiltered. */
static int locate(const struct qrt_hid_config *cfg, char *path, size_t cap,
		  const qrt_hid_profile **prof)
{
	struct hid_device_info *list = hid_enumerate(0, 0), *d;
	int found = 0;
	for (d = list; d && !found; d = d->next) {
		size_t p;
		for (p = 0; p < qrt_hid_profile_count && !found; p++) {
			const qrt_hid_profile *pr = cfg && cfg->profile ? cfg->profile
									: &qrt_hid_profiles[p];
			if (d->vendor_id == pr->vid && d->product_id == pr->pid) {
				snprintf(path, cap, "%s", d->path);
				*prof = pr;
				found = 1;
			}
		}
	}
	hid_free_enumeration(list);
	return found;
}

static int start(struct hid_ctx *c, const void *config, char *reason, size_t len)
{
	const struct qrt_hid_config *cfg = (const struct qrt_hid_config *)config;
	char path[256];
	if (hid_init() != 0) {
		snprintf(reason, len, "hid_init failed");
		return QRT_ENODEV;
	}
	c->inited = 1;
	if (!locate(cfg, path, sizeof path, &c->prof)) {
		if (cfg && cfg->profile)
			snprintf(reason, len, "no HID device %04x:%04x (%s) attached",
				 cfg->profile->vid, cfg->profile->pid, cfg->profile->name);
		else
			snprintf(reason, len, "no HID entropy device attached (known: "
					      "pidcodes-test-rng 1209:0001)");
		return QRT_ENODEV;
	}
	c->dev = hid_open_path(path);
	if (!c->dev) {
		snprintf(reason, len, "%s: cannot open %s (permission denied or gone)",
			 c->prof->name, path);
		return QRT_EACCES;
	}
	return 0;
}

static void stop(struct hid_ctx *c)
{
	if (c->dev)
		hid_close(c->dev);
	if (c->inited)
		hid_exit();
	c->dev = NULL;
	c->inited = 0;
}

static int hid_probe(const void *config, char *reason, size_t len)
{
	struct hid_ctx c;
	int rc;
	memset(&c, 0, sizeof c);
	rc = start(&c, config, reason, len);
	stop(&c);
	return rc;
}

static int hidb_open(void *ctx, const void *config, qrt_source_info *info,
		     char *reason, size_t len)
{
	struct hid_ctx *c = (struct hid_ctx *)ctx;
	int rc = start(c, config, reason, len);
	if (rc) {
		stop(c);
		return rc;
	}
	info->sample_bits = 8;
	info->h_millibits = c->prof->h_millibits;
	return 0;
}

static int hidb_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		     size_t len)
{
	struct hid_ctx *c = (struct hid_ctx *)ctx;
	const qrt_hid_profile *p = c->prof;
	size_t i = 0;
	while (i < n) {
		if (c->pos >= c->have) {
			int got = hid_read_timeout(c->dev, c->buf, p->report_len, p->timeout_ms);
			if (got < 0) {
				const wchar_t *e = hid_error(c->dev);
				snprintf(reason, len, "%s: read failed (unplugged?): %ls",
					 p->name, e ? e : L"unknown error");
				qrt_wipe(c->buf, sizeof c->buf);
				c->have = c->pos = 0;
				return QRT_EIO;
			}
			if (got == 0) {
				snprintf(reason, len, "%s: no input report within %d ms",
					 p->name, p->timeout_ms);
				return QRT_ETIMEDOUT;
			}
			if (got != p->report_len || (p->report_id && c->buf[0] != p->report_id)) {
				snprintf(reason, len, "%s: malformed report: %d bytes, id %u "
						      "(want %u bytes, id %u)",
					 p->name, got, c->buf[0], p->report_len, p->report_id);
				qrt_wipe(c->buf, sizeof c->buf);
				c->have = c->pos = 0;
				return QRT_EIO;
			}
			c->pos = p->data_offset;
			c->have = p->data_offset + p->data_len;
		}
		samples[i++] = c->buf[c->pos++];
	}
	return 0;
}

static void hidb_close(void *ctx)
{
	struct hid_ctx *c = (struct hid_ctx *)ctx;
	stop(c);
	qrt_wipe(c->buf, sizeof c->buf);
}

const qrt_source_backend qrt_backend_hid = {
	.name = "hid",
	.summary = "HID entropy device via hidapi (hidraw)",
	.claim = { .sample_bits = 8, .h_millibits = 4000u },
	.ctx_size = sizeof(struct hid_ctx),
	.probe = hid_probe,
	.open = hidb_open,
	.read = hidb_read,
	.close = hidb_close,
};
