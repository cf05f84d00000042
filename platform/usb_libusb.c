/* SPDX-License-Identifier: MIT */
/* USB bulk-endpoint entropy devices through libusb-1.0: qrt_backend_usb,
 * see qrt/platform.h. config: optional const struct qrt_usb_config *
 * (a profile; NULL picks the first profile whose device is attached). */
#include "qrt/platform.h"
#include "qrt/sha256.h"

#include <libusb.h>
#include <stdio.h>
#include <string.h>

/* Altus Metrum ChaosKey 1.0: endpoint 0x86 carries raw 12-bit ADC samples
 * of the avalanche-noise amplifier in the low bits of little-endian 16-bit
 * words; 0x85 carries the firmware's whitened ("cooked") bytes. The raw
 * claim is 3 bits of each 12-bit sample; the cooked stream is already
 * conditioned by the device, so we do not trust it beyond 4 bits/byte. */
const qrt_usb_profile qrt_usb_profiles[] = {
	{ "chaoskey-raw", 0x1d50, 0x60c6, 0, 0x86, 2, 12, 3000u, 2000u },
	{ "chaoskey", 0x1d50, 0x60c6, 0, 0x85, 1, 8, 4000u, 2000u },
};
const size_t qrt_usb_profile_count = sizeof qrt_usb_profiles / sizeof qrt_usb_profiles[0];

#define XFER 512 /* bytes per bulk transfer: 8 full-speed packets */

struct usb_ctx {
	libusb_context *lc;
	libusb_device_handle *h;
	const qrt_usb_profile *prof;
	int claimed;
	unsigned char buf[XFER];
	int have, pos; /* bytes of buf not yet handed out */
};

static const char *known(void)
{
	return "known: chaoskey 1d50:60c6";
}

/* Finds the first attached device matching prof (or any profile). */
static int find(libusb_context *lc, const qrt_usb_profile *want,
		libusb_device **dev_out, const qrt_usb_profile **prof_out)
{
	libusb_device **list;
	ssize_t n = libusb_get_device_list(lc, &list), i;
	size_t p;
	int found = 0;
	if (n < 0)
		return (int)n;
	for (i = 0; i < n && !found; i++) {
		struct libusb_device_descriptor d;
		if (libusb_get_device_descriptor(list[i], &d) != 0)
			continue;
		for (p = 0; p < qrt_usb_profile_count && !found; p++) {
			const qrt_usb_profile *pr = want ? want : &qrt_usb_profiles[p];
			if (d.idVendor == pr->vid && d.idProduct == pr->pid) {
				*dev_out = libusb_ref_device(list[i]);
				*prof_out = pr;
				found = 1;
			}
		}
	}
	libusb_free_device_list(list, 1);
	return found;
}

static int map_err(int e)
{
	switch (e) {
	case LIBUSB_ERROR_ACCESS: return QRT_EACCES;
	case LIBUSB_ERROR_NO_DEVICE:
	case LIBUSB_ERROR_NOT_FOUND: return QRT_ENODEV;
	case LIBUSB_ERROR_NOT_SUPPORTED: return QRT_ENOTSUP;
	case LIBUSB_ERROR_TIMEOUT: return QRT_ETIMEDOUT;
	default: return QRT_EIO;
	}
}

static int usb_start(struct usb_ctx *c, const void *config, char *reason,
		     size_t len)
{
	const struct qrt_usb_config *cfg = (const struct qrt_usb_config *)config;
	libusb_device *dev = NULL;
	int rc = libusb_init(&c->lc);
	if (rc) {
		snprintf(reason, len, "libusb_init: %s", libusb_strerror((enum libusb_error)rc));
		c->lc = NULL;
		return QRT_ENODEV;
	}
	rc = find(c->lc, cfg ? cfg->profile : NULL, &dev, &c->prof);
	if (rc <= 0) {
		if (rc < 0)
			snprintf(reason, len, "libusb device list: %s",
				 libusb_strerror((enum libusb_error)rc));
		else if (cfg && cfg->profile)
			snprintf(reason, len, "no USB device %04x:%04x (%s) attached",
				 cfg->profile->vid, cfg->profile->pid, cfg->profile->name);
		else
			snprintf(reason, len, "no USB entropy device attached (%s)", known());
		return QRT_ENODEV;
	}
	rc = libusb_open(dev, &c->h);
	if (rc) {
		snprintf(reason, len, "%s %04x:%04x on bus %u device %u: open: %s",
			 c->prof->name, c->prof->vid, c->prof->pid,
			 libusb_get_bus_number(dev), libusb_get_device_address(dev),
			 libusb_strerror((enum libusb_error)rc));
		libusb_unref_device(dev);
		c->h = NULL;
		return map_err(rc);
	}
	libusb_unref_device(dev);
	return 0;
}

static void usb_stop(struct usb_ctx *c)
{
	if (c->h) {
		if (c->claimed)
			libusb_release_interface(c->h, c->prof->interface);
		libusb_close(c->h);
	}
	if (c->lc)
		libusb_exit(c->lc);
	c->h = NULL;
	c->lc = NULL;
	c->claimed = 0;
}

static int usb_probe(const void *config, char *reason, size_t len)
{
	struct usb_ctx c;
	int rc;
	memset(&c, 0, sizeof c);
	rc = usb_start(&c, config, reason, len);
	usb_stop(&c);
	return rc;
}

static int usb_open(void *ctx, const void *config, qrt_source_info *info,
		    char *reason, size_t len)
{
	struct usb_ctx *c = (struct usb_ctx *)ctx;
	int rc = usb_start(c, config, reason, len);
	if (rc) {
		usb_stop(c);
		return rc;
	}
	/* Linux's own chaoskey driver binds this device and feeds /dev/hwrng;
	 * we do not detach a kernel driver behind the user's back. */
	rc = libusb_claim_interface(c->h, c->prof->interface);
	if (rc) {
		if (rc == LIBUSB_ERROR_BUSY)
			snprintf(reason, len, "%s: interface %u is held by a kernel driver "
					      "(Linux's chaoskey driver feeds /dev/hwrng: use "
					      "source hwrng, or unbind it)",
				 c->prof->name, c->prof->interface);
		else
			snprintf(reason, len, "%s: claim interface %u: %s", c->prof->name,
				 c->prof->interface, libusb_strerror((enum libusb_error)rc));
		usb_stop(c);
		return rc == LIBUSB_ERROR_BUSY ? QRT_EACCES : map_err(rc);
	}
	c->claimed = 1;
	info->sample_bits = c->prof->sample_bits;
	info->h_millibits = c->prof->h_millibits;
	return 0;
}

static int usb_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		    size_t len)
{
	struct usb_ctx *c = (struct usb_ctx *)ctx;
	const qrt_usb_profile *p = c->prof;
	uint64_t mask = ((uint64_t)1 << p->sample_bits) - 1u;
	size_t i = 0;
	while (i < n) {
		if (c->have - c->pos < p->word_bytes) {
			int got = 0, rc;
			rc = libusb_bulk_transfer(c->h, p->endpoint, c->buf, XFER, &got,
						  p->timeout_ms);
			if (rc) {
				snprintf(reason, len, "%s: bulk read from endpoint 0x%02x: %s%s",
					 p->name, p->endpoint,
					 libusb_strerror((enum libusb_error)rc),
					 rc == LIBUSB_ERROR_NO_DEVICE ? " (unplugged)" :
					 rc == LIBUSB_ERROR_PIPE ? " (endpoint stalled)" : "");
				qrt_wipe(c->buf, sizeof c->buf);
				c->have = c->pos = 0;
				return map_err(rc);
			}
			if (got % p->word_bytes) {
				snprintf(reason, len, "%s: transfer of %d bytes is not a "
						      "whole number of %u-byte samples",
					 p->name, got, p->word_bytes);
				qrt_wipe(c->buf, sizeof c->buf);
				c->have = c->pos = 0;
				return QRT_EIO;
			}
			if (got == 0) {
				snprintf(reason, len, "%s: zero-length transfer from "
						      "endpoint 0x%02x", p->name, p->endpoint);
				return QRT_EIO;
			}
			c->have = got;
			c->pos = 0;
		}
		if (p->word_bytes == 2)
			samples[i] = ((uint64_t)c->buf[c->pos] |
				      (uint64_t)c->buf[c->pos + 1] << 8) & mask;
		else
			samples[i] = c->buf[c->pos] & mask;
		c->pos += p->word_bytes;
		i++;
	}
	return 0;
}

static void usb_close(void *ctx)
{
	struct usb_ctx *c = (struct usb_ctx *)ctx;
	usb_stop(c);
	qrt_wipe(c->buf, sizeof c->buf);
}

const qrt_source_backend qrt_backend_usb = {
	.name = "usb",
	.summary = "USB bulk entropy device via libusb-1.0 (ChaosKey raw samples)",
	.claim = { .sample_bits = 12, .h_millibits = 3000u },
	.ctx_size = sizeof(struct usb_ctx),
	.probe = usb_probe,
	.open = usb_open,
	.read = usb_read,
	.close = usb_close,
};
