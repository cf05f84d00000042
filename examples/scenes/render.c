/* SPDX-License-Identifier: MIT */
/* One render of each scene; see scenes/render.h. */
#include <stddef.h>
#include <stdint.h>

#include "scenes/render.h"

int render_zoneplate(const zp_scene *sc, pixel_sampler *S, double *pts, double *est)
{
	uint32_t px, py, s;
	for (py = 0; py < sc->h; py++)
		for (px = 0; px < sc->w; px++) {
			double sum = 0.0;
			double bx = sc->x0 + (double)px * sc->pix, by = sc->y0 + (double)py * sc->pix;
			int r = pixel_sampler_fill(S, px, py, pts);
			if (r != 0)
				return r;
			for (s = 0; s < S->spp; s++) {
				const double *p = pts + (size_t)s * S->dims;
				sum += zp_f(bx + p[0] * sc->pix, by + p[1] * sc->pix);
			}
			est[(size_t)py * sc->w + px] = sum / (double)S->spp;
		}
	return 0;
}

int render_fan(const fan_scene *sc, pixel_sampler *S, double *pts, double *est)
{
	uint32_t px, py, s;
	for (py = 0; py < sc->h; py++)
		for (px = 0; px < sc->w; px++) {
			unsigned hits = 0;
			int r = pixel_sampler_fill(S, px, py, pts);
			if (r != 0)
				return r;
			for (s = 0; s < S->spp; s++) {
				const double *p = pts + (size_t)s * S->dims;
				double t = S->dims > 2 ? p[2] : 0.0;
				hits += (unsigned)fan_covered(sc, px + p[0], py + p[1], t);
			}
			est[(size_t)py * sc->w + px] = (double)hits / (double)S->spp;
		}
	return 0;
}

int render_samples_only(pixel_sampler *S, uint32_t w, uint32_t h, double *pts, double *sink)
{
	uint32_t px, py;
	double acc = 0.0;
	for (py = 0; py < h; py++)
		for (px = 0; px < w; px++) {
			int r = pixel_sampler_fill(S, px, py, pts);
			if (r != 0)
				return r;
			acc += pts[0] + pts[(size_t)S->spp * S->dims - 1];
		}
	*sink += acc;
	return 0;
}
