/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace: images out (PNG through libpng, 8-bit sRGB; PFM, linear 32-bit
 * float) and in (PFM, for references). See image.h.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef TRACE_NO_PNG
#include <png.h>
#include <setjmp.h>
#endif

#include "image.h"

/* Closes f and reports any write error that stdio kept buffered. */
static int finish(FILE *f, const char *path, char *err, size_t errlen)
{
	int bad = ferror(f) != 0, e = errno;
	if (fclose(f) != 0) {
		bad = 1;
		e = errno;
	}
	if (bad) {
		snprintf(err, errlen, "cannot write %s: %s", path, strerror(e ? e : EIO));
		return -1;
	}
	return 0;
}

static void put_le32(unsigned char *p, float v)
{
	uint32_t u;
	memcpy(&u, &v, 4);
	p[0] = (unsigned char)u;
	p[1] = (unsigned char)(u >> 8);
	p[2] = (unsigned char)(u >> 16);
	p[3] = (unsigned char)(u >> 24);
}

static float get32(const unsigned char *p, int little)
{
	uint32_t u = little ? (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
				      (uint32_t)p[3] << 24
			    : (uint32_t)p[3] | (uint32_t)p[2] << 8 | (uint32_t)p[1] << 16 |
				      (uint32_t)p[0] << 24;
	float v;
	memcpy(&v, &u, 4);
	return v;
}

int trace_write_pfm(const char *path, const float *rgb, int w, int h, char *err, size_t errlen)
{
	FILE *f = fopen(path, "wb");
	unsigned char *row;
	int y, x;
	if (!f) {
		snprintf(err, errlen, "cannot open %s: %s", path, strerror(errno));
		return -1;
	}
	row = malloc((size_t)w * 12);
	if (!row) {
		fclose(f);
		snprintf(err, errlen, "cannot write %s: out of memory", path);
		return -1;
	}
	/* scale -1: little-endian samples; rows from the bottom up */
	fprintf(f, "PF\n%d %d\n-1.0\n", w, h);
	for (y = h - 1; y >= 0; y--) {
		for (x = 0; x < w * 3; x++)
			put_le32(row + 4 * x, rgb[(size_t)y * (size_t)w * 3 + (size_t)x]);
		if (fwrite(row, 12, (size_t)w, f) != (size_t)w)
			break;
	}
	free(row);
	return finish(f, path, err, errlen);
}

int trace_read_pfm(const char *path, float **rgb, int *w, int *h, char *err, size_t errlen)
{
	FILE *f = fopen(path, "rb");
	char magic[3] = { 0, 0, 0 };
	double scale;
	unsigned char *row = NULL;
	float *img = NULL;
	int W, H, y, x, c;
	if (!f) {
		snprintf(err, errlen, "cannot open %s: %s", path, strerror(errno));
		return -1;
	}
	if (fread(magic, 1, 2, f) != 2 || strcmp(magic, "PF") != 0 ||
	    fscanf(f, "%d %d %lf", &W, &H, &scale) != 3 || W < 1 || H < 1 ||
	    W > TRACE_IMAGE_MAX || H > TRACE_IMAGE_MAX || scale == 0 || !isfinite(scale) ||
	    (c = fgetc(f)) == EOF || !(c == '\n' || c == ' ' || c == '\r' || c == '\t')) {
		fclose(f);
		snprintf(err, errlen, "%s: not a colour PFM image (PF, width, height, scale)", path);
		return -1;
	}
	row = malloc((size_t)W * 12);
	img = malloc((size_t)W * (size_t)H * 12);
	if (!row || !img) {
		snprintf(err, errlen, "%s: out of memory", path);
		goto fail;
	}
	for (y = H - 1; y >= 0; y--) {
		if (fread(row, 12, (size_t)W, f) != (size_t)W) {
			snprintf(err, errlen, "%s: shorter than %d x %d pixels", path, W, H);
			goto fail;
		}
		for (x = 0; x < W * 3; x++)
			img[(size_t)y * (size_t)W * 3 + (size_t)x] = get32(row + 4 * x, scale < 0);
	}
	free(row);
	fclose(f);
	*rgb = img;
	*w = W;
	*h = H;
	return 0;
fail:
	free(row);
	free(img);
	fclose(f);
	return -1;
}

#ifdef TRACE_NO_PNG
int trace_write_png(const char *path, const float *rgb, int w, int h, char *err, size_t errlen)
{
	(void)rgb;
	(void)w;
	(void)h;
	snprintf(err, errlen, "cannot write %s: this build has no libpng (write a .pfm)", path);
	return -1;
}
#else
/* The sRGB transfer function (IEC 61966-2-1), clamped to [0, 1]. */
static unsigned char to_srgb8(float v)
{
	double x = v, s;
	if (!(x > 0))
		x = 0;
	if (x > 1)
		x = 1;
	s = x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1 / 2.4) - 0.055;
	return (unsigned char)floor(s * 255 + 0.5);
}

struct png_err {
	jmp_buf jb;
	char msg[120];
};

static void on_png_error(png_structp p, png_const_charp msg)
{
	struct png_err *e = png_get_error_ptr(p);
	snprintf(e->msg, sizeof e->msg, "%s", msg);
	longjmp(e->jb, 1);
}

static void on_png_warning(png_structp p, png_const_charp msg)
{
	(void)p;
	(void)msg;
}

int trace_write_png(const char *path, const float *rgb, int w, int h, char *err, size_t errlen)
{
	FILE *volatile f = fopen(path, "wb");
	unsigned char *volatile row = NULL;
	png_structp png = NULL;
	png_infop info = NULL;
	struct png_err pe;
	int y, x;
	if (!f) {
		snprintf(err, errlen, "cannot open %s: %s", path, strerror(errno));
		return -1;
	}
	pe.msg[0] = 0;
	png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &pe, on_png_error, on_png_warning);
	if (png)
		info = png_create_info_struct(png);
	row = malloc((size_t)w * 3);
	if (!png || !info || !row) {
		snprintf(err, errlen, "cannot write %s: out of memory", path);
		goto fail;
	}
	if (setjmp(pe.jb)) {
		snprintf(err, errlen, "cannot write %s: %s", path,
			 ferror(f) ? strerror(errno ? errno : EIO) : pe.msg);
		goto fail;
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB,
		     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
	png_write_info(png, info);
	for (y = 0; y < h; y++) {
		for (x = 0; x < w * 3; x++)
			row[x] = to_srgb8(rgb[(size_t)y * (size_t)w * 3 + (size_t)x]);
		png_write_row(png, row);
	}
	png_write_end(png, info);
	png_destroy_write_struct(&png, &info);
	free(row);
	return finish(f, path, err, errlen);
fail:
	png_destroy_write_struct(png ? &png : NULL, info ? &info : NULL);
	free(row);
	fclose(f);
	return -1;
}
#endif
