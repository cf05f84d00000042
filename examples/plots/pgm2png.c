/* SPDX-License-Identifier: MIT */
/*
 * pgm2png: converts a binary 8-bit PGM (P5, as the experiment programs
 * write them) to PNG with libpng, for the figures in docs/img/ (make plots).
 *
 *   pgm2png [--diverging] IN.pgm OUT.png
 *
 * Grey by default; --diverging maps the grey levels through a blue-white-red
 * palette with white at the middle level (the programs map error 0 there),
 * blue below, red above. Built by examples/experiments.mk only for
 * make plots, so the other builds do not need libpng.
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int read_token(FILE *f, unsigned long *v)
{
	int c;
	*v = 0;
	do {
		c = fgetc(f);
		if (c == '#')
			while (c != '\n' && c != EOF)
				c = fgetc(f);
	} while (c == ' ' || c == '\t' || c == '\n' || c == '\r');
	if (c < '0' || c > '9')
		return -1;
	while (c >= '0' && c <= '9') {
		*v = *v * 10 + (unsigned long)(c - '0');
		if (*v > 1000000ul)
			return -1;
		c = fgetc(f);
	}
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' ? 0 : -1;
}

/* The palette of --diverging: blue (0.23, 0.30, 0.75) at level 0, white at
 * the middle, red (0.71, 0.02, 0.15) at 255, linear in between. */
static void diverging_palette(png_color *pal)
{
	int i;
	for (i = 0; i < 256; i++) {
		double t = (i - 127.5) / 127.5; /* -1 .. 1 */
		double u = t < 0 ? -t : t;      /* 0 at white, 1 at the ends */
		double r = t < 0 ? 0.23 : 0.71, g = t < 0 ? 0.30 : 0.02, b = t < 0 ? 0.75 : 0.15;
		pal[i].red = (png_byte)(255.0 * (1.0 + (r - 1.0) * u) + 0.5);
		pal[i].green = (png_byte)(255.0 * (1.0 + (g - 1.0) * u) + 0.5);
		pal[i].blue = (png_byte)(255.0 * (1.0 + (b - 1.0) * u) + 0.5);
	}
}

static int write_png(FILE *f, const unsigned char *img, unsigned long w, unsigned long h,
		     int diverging)
{
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	png_color pal[256];
	unsigned long y;
	if (!info)
		return -1;
	if (setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		return -1;
	}
	png_init_io(png, f);
	png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8,
		     diverging ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	if (diverging) {
		diverging_palette(pal);
		png_set_PLTE(png, info, pal, 256);
	}
	png_set_compression_level(png, 9);
	png_write_info(png, info);
	for (y = 0; y < h; y++)
		png_write_row(png, img + y * w);
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	return 0;
}

int main(int argc, char **argv)
{
	const char *in, *out;
	int diverging = 0;
	unsigned long w, h, maxv;
	unsigned char *img;
	FILE *f;
	if (argc == 4 && !strcmp(argv[1], "--diverging"))
		diverging = 1;
	else if (argc != 3) {
		fprintf(stderr, "usage: pgm2png [--diverging] IN.pgm OUT.png\n");
		return 2;
	}
	in = argv[argc - 2];
	out = argv[argc - 1];
	f = fopen(in, "rb");
	if (!f) {
		fprintf(stderr, "pgm2png: %s: %s\n", in, strerror(errno));
		return 1;
	}
	if (fgetc(f) != 'P' || fgetc(f) != '5' || read_token(f, &w) || read_token(f, &h) ||
	    read_token(f, &maxv) || maxv != 255 || w == 0 || h == 0) {
		fprintf(stderr, "pgm2png: %s: not an 8-bit binary PGM\n", in);
		return 1;
	}
	img = malloc(w * h);
	if (!img || fread(img, 1, w * h, f) != w * h) {
		fprintf(stderr, "pgm2png: %s: short file\n", in);
		return 1;
	}
	fclose(f);
	f = fopen(out, "wb");
	if (!f) {
		fprintf(stderr, "pgm2png: %s: %s\n", out, strerror(errno));
		return 1;
	}
	if (write_png(f, img, w, h, diverging) != 0 || fclose(f) != 0) {
		fprintf(stderr, "pgm2png: %s: writing the PNG failed\n", out);
		return 1;
	}
	free(img);
	return 0;
}
