/* SPDX-License-Identifier: MIT */
/* qrt-trace: image files. rgb is w * h * 3 floats, linear, row 0 at the
 * top. Each returns 0, or -1 with one line "cannot write PATH: reason"
 * (or the reading error) in err. */
#ifndef TRACE_IMAGE_H
#define TRACE_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#define TRACE_IMAGE_MAX 16384

/* 8-bit sRGB, values clamped to [0, 1]. */
int trace_write_png(const char *path, const float *rgb, int w, int h, char *err, size_t errlen);
/* Portable float map: three little-endian 32-bit floats per pixel. */
int trace_write_pfm(const char *path, const float *rgb, int w, int h, char *err, size_t errlen);
/* Reads a colour PFM (either byte order); *rgb is malloc'ed. */
int trace_read_pfm(const char *path, float **rgb, int *w, int *h, char *err, size_t errlen);

#endif
