/* SPDX-License-Identifier: MIT */
/* The backends of this build (qrt/platform.h): the list comes from the
 * platform (qrtp_backends, platform/registry_*.c), the lookups are shared. */
#include "qrti_platform.h"

#include <string.h>

size_t qrt_platform_backend_count(void)
{
	return qrtp_backend_count;
}

const qrt_source_backend *qrt_platform_backend(size_t i)
{
	return i < qrtp_backend_count ? qrtp_backends[i] : NULL;
}

const qrt_source_backend *qrt_platform_find(const char *name)
{
	size_t i;
	for (i = 0; name && i < qrtp_backend_count; i++)
		if (!strcmp(qrtp_backends[i]->name, name))
			return qrtp_backends[i];
	return NULL;
}
