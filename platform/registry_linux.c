/* SPDX-License-Identifier: MIT */
/* The backends of a Linux build, in listing order (the lookups are shared:
 * lib/entropy/registry.c). */
#include "entropy/qrti_platform.h"

const qrt_source_backend *const qrtp_backends[] = {
	&qrt_backend_rdrand, &qrt_backend_rdseed, &qrt_backend_hwrng,
	&qrt_backend_fwh,    &qrt_backend_jitter, &qrt_backend_jitter_busy,
	&qrt_backend_usb,    &qrt_backend_hid,    &qrt_backend_os,
};
const size_t qrtp_backend_count = sizeof qrtp_backends / sizeof qrtp_backends[0];
