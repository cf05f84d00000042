/* SPDX-License-Identifier: MIT */
/* qrt-trace: image files. rgb is w * h * 3 floats, linear, row 0 at the
 * top. Each returns 0, or -1 with one line in err: "PATH: write error:
 * REASON" (REASON strerror of the errno, as examples/common/tool.h words
 * it) or the reading error. */
#ifndef TRACE_IMAGE_H
#define TRACE_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#define TRACE_IMAGE_MAX 16384

/* 8-bit sRGB, values clamped to [0, 1]. */
int trace_write_png(const char *path, const float *rgb, int w, int h, char *err, size_t errlen);
/* 1 when this build writes PNG (it has libpng); 0 under mingw. */
int trace_png_available(void);
/* Portable float map: three little-endian 32-bit floats per pixel. */
int trace_write_pfm(const char *path, const float *rgb, int w, int h, char *err, size_t errlen);
/* Reads a colour PFM (either byte order); *rgb is malloc'ed. */
int trace_read_pfm(const char *path, float **rgb, int *w, int *h, char *err, size_t errlen);

#endif
