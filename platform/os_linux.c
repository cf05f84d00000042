/* SPDX-License-Identifier: MIT */
/* The Linux generator of the os backend, getrandom(2); the backend itself
 * is shared code (lib/entropy/os.c, qrti_platform.h). */
#define _DEFAULT_SOURCE
#include "entropy/qrti_platform.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>

const char qrtp_os_summary[] = "the operating system's generator: getrandom(2)";

int qrtp_os_random(uint8_t *buf, size_t n, int nonblock, char *reason, size_t len)
{
	size_t done = 0;
	while (done < n) {
		ssize_t r = getrandom(buf + done, n - done, nonblock ? GRND_NONBLOCK : 0);
		int e = errno;
		if (r < 0 && e == EINTR)
			continue;
		if (r <= 0) {
			snprintf(reason, len, "getrandom(2): %s",
				 r < 0 ? strerror(e) : "returned no bytes");
			if (r < 0 && e == ENOSYS)
				return QRT_ENOTSUP;
			return r < 0 && e == EAGAIN ? QRT_EAGAIN : QRT_EIO;
		}
		done += (size_t)r;
	}
	return 0;
}
