/* SPDX-License-Identifier: MIT */
/* The backends of a Linux build: see qrt/platform.h. */
#include "qrt/platform.h"

#include <string.h>

static const qrt_source_backend *const backends[] = {
	&qrt_backend_rdrand, &qrt_backend_rdseed, &qrt_backend_hwrng,
	&qrt_backend_fwh,    &qrt_backend_jitter, &qrt_backend_jitter_busy,
	&qrt_backend_usb,    &qrt_backend_hid,    &qrt_backend_os,
};

size_t qrt_platform_backend_count(void)
{
	return sizeof backends / sizeof backends[0];
}

const qrt_source_backend *qrt_platform_backend(size_t i)
{
	return i < qrt_platform_backend_count() ? backends[i] : NULL;
}

const qrt_source_backend *qrt_platform_find(const char *name)
{
	size_t i;
	for (i = 0; name && i < qrt_platform_backend_count(); i++)
		if (!strcmp(backends[i]->name, name))
			return backends[i];
	return NULL;
}
