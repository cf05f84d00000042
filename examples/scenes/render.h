/* SPDX-License-Identifier: MIT */
/*
 * scenes/render.h - one render of each scene with a per-pixel sampler: the
 * box-filtered estimate of every pixel, est[py * w + px]. pts is the
 * caller's room for one pixel's samples (spp * dims doubles). The code is
 * in render.c, linked by the programs and the tests.
 */
#ifndef SCENES_RENDER_H
#define SCENES_RENDER_H

#include "scenes/fan.h"
#include "scenes/pixel_samples.h"
#include "scenes/zoneplate.h"

/** The zone plate: the mean of f over the pixel's samples. */
int render_zoneplate(const zp_scene *sc, pixel_sampler *S, double *pts, double *est);

/** The fan: the fraction of the pixel's samples (x, y, t) on a blade. */
int render_fan(const fan_scene *sc, pixel_sampler *S, double *pts, double *est);

/**
 * Sample generation alone over a w x h image (what a technique costs
 * without a scene); *sink accumulates a value so it is not optimized away.
 */
int render_samples_only(pixel_sampler *S, uint32_t w, uint32_t h, double *pts, double *sink);

#endif /* SCENES_RENDER_H */
