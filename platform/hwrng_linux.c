/* SPDX-License-Identifier: MIT */
/* Linux /dev/hwrng backend: qrt_backend_hwrng, see qrt/platform.h.
 * config: optional const struct qrt_hwrng_config * (paths, I/O hooks). */
#define _POSIX_C_SOURCE 200809L
#include "qrt/platform.h"
#include "qrt/sha256.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define DEV_PATH "/dev/hwrng"
#define CURRENT_PATH "/sys/class/misc/hw_random/rng_current"

/* The kernel does not tell us how good the chip is; virtio-rng forwards
 * the host's /dev/random. Credit 4 bits per byte. */
#define HWRNG_H_MILLIBITS 4000u

struct hwrng_ctx {
	struct qrt_hwrng_config cfg;
	int fd;
	char driver[64];
};

static int sys_open(void *user, const char *path)
{
	int fd;
	(void)user;
	fd = open(path, O_RDONLY | O_CLOEXEC);
	return fd < 0 ? -errno : fd;
}

static long sys_read(void *user, int fd, void *buf, size_t n)
{
	ssize_t r;
	(void)user;
	r = read(fd, buf, n);
	return r < 0 ? -(long)errno : (long)r;
}

static void sys_close(void *user, int fd)
{
	(void)user;
	close(fd);
}

static void defaults(struct qrt_hwrng_config *c, const void *config)
{
	memset(c, 0, sizeof *c);
	if (config)
		*c = *(const struct qrt_hwrng_config *)config;
	if (!c->dev_path)
		c->dev_path = DEV_PATH;
	if (!c->current_path)
		c->current_path = CURRENT_PATH;
	if (!c->open_fn)
		c->open_fn = sys_open;
	if (!c->read_fn)
		c->read_fn = sys_read;
	if (!c->close_fn)
		c->close_fn = sys_close;
}

/* The driver name from rng_current ("virtio_rng.0", "intel-rng", "none"). */
static void read_driver(const struct qrt_hwrng_config *c, char *out, size_t cap)
{
	long n;
	int fd = c->open_fn(c->user, c->current_path);
	out[0] = '\0';
	if (fd < 0)
		return;
	n = c->read_fn(c->user, fd, out, cap - 1);
	c->close_fn(c->user, fd);
	if (n <= 0) {
		out[0] = '\0';
		return;
	}
	out[n] = '\0';
	while (n > 0 && (out[n - 1] == '\n' || out[n - 1] == ' '))
		out[--n] = '\0';
}

static const char *describe(const char *driver)
{
	if (!strcmp(driver, "intel-rng"))
		return " (the Intel 82802 firmware-hub RNG)";
	if (!strncmp(driver, "virtio_rng", 10))
		return " (virtio-rng: the hypervisor's generator)";
	return "";
}

static int open_dev(const struct qrt_hwrng_config *c, const char *driver,
		    char *reason, size_t len, int *fd_out)
{
	int fd = c->open_fn(c->user, c->dev_path);
	if (fd >= 0) {
		*fd_out = fd;
		return 0;
	}
	if (fd == -EACCES || fd == -EPERM) {
		snprintf(reason, len, "%s: permission denied (needs root or the "
				      "owning group; driver %s)",
			 c->dev_path, driver[0] ? driver : "unknown");
		return QRT_EACCES;
	}
	if (fd == -ENOENT || fd == -ENODEV || fd == -ENXIO) {
		snprintf(reason, len, "%s: %s (no hardware RNG driver loaded%s%s)",
			 c->dev_path, strerror(-fd), driver[0] ? ", rng_current " : "",
			 driver);
		return QRT_ENODEV;
	}
	snprintf(reason, len, "%s: %s", c->dev_path, strerror(-fd));
	return QRT_EIO;
}

static int hwrng_probe(const void *config, char *reason, size_t len)
{
	struct qrt_hwrng_config c;
	char driver[64];
	int fd, rc;
	defaults(&c, config);
	read_driver(&c, driver, sizeof driver);
	if (!strcmp(driver, "none")) {
		snprintf(reason, len, "rng_current is 'none': no hardware RNG "
				      "driver is bound");
		return QRT_ENODEV;
	}
	rc = open_dev(&c, driver, reason, len, &fd);
	if (rc)
		return rc;
	c.close_fn(c.user, fd);
	snprintf(reason, len, "driver %s%s", driver[0] ? driver : "unknown",
		 describe(driver));
	return 0;
}

static int hwrng_open(void *ctx, const void *config, qrt_source_info *info,
		      char *reason, size_t len)
{
	struct hwrng_ctx *h = (struct hwrng_ctx *)ctx;
	int rc;
	defaults(&h->cfg, config);
	read_driver(&h->cfg, h->driver, sizeof h->driver);
	if (!strcmp(h->driver, "none")) {
		snprintf(reason, len, "rng_current is 'none': no hardware RNG "
				      "driver is bound");
		return QRT_ENODEV;
	}
	rc = open_dev(&h->cfg, h->driver, reason, len, &h->fd);
	if (rc)
		return rc;
	info->sample_bits = 8;
	info->h_millibits = HWRNG_H_MILLIBITS;
	return 0;
}

static int hwrng_read(void *ctx, uint64_t *samples, size_t n, char *reason,
		      size_t len)
{
	struct hwrng_ctx *h = (struct hwrng_ctx *)ctx;
	unsigned char buf[256];
	size_t done = 0, i;
	while (done < n) {
		size_t want = n - done < sizeof buf ? n - done : sizeof buf, got = 0;
		while (got < want) {
			long r = h->cfg.read_fn(h->cfg.user, h->fd, buf + got, want - got);
			if (r == -EINTR)
				continue;
			if (r < 0) {
				snprintf(reason, len, "%s (driver %s%s): read: %s",
					 h->cfg.dev_path, h->driver, describe(h->driver),
					 strerror((int)-r));
				qrt_wipe(buf, sizeof buf);
				return r == -EAGAIN ? QRT_EAGAIN : QRT_EIO;
			}
			if (r == 0) {
				snprintf(reason, len, "%s (driver %s): short read: end of "
						      "file after %lu of %lu bytes",
					 h->cfg.dev_path, h->driver,
					 (unsigned long)(done + got), (unsigned long)n);
				qrt_wipe(buf, sizeof buf);
				return QRT_EIO;
			}
			got += (size_t)r;
		}
		for (i = 0; i < want; i++)
			samples[done + i] = buf[i];
		done += want;
	}
	qrt_wipe(buf, sizeof buf);
	return 0;
}

static void hwrng_close(void *ctx)
{
	struct hwrng_ctx *h = (struct hwrng_ctx *)ctx;
	if (h->fd >= 0)
		h->cfg.close_fn(h->cfg.user, h->fd);
	h->fd = -1;
}

const qrt_source_backend qrt_backend_hwrng = {
	.name = "hwrng",
	.summary = "Linux /dev/hwrng (kernel hw_random driver)",
	.claim = { .sample_bits = 8, .h_millibits = HWRNG_H_MILLIBITS },
	.ctx_size = sizeof(struct hwrng_ctx),
	.probe = hwrng_probe,
	.open = hwrng_open,
	.read = hwrng_read,
	.close = hwrng_close,
};
