/* SPDX-License-Identifier: MIT */
/* qrt-trace: the dimension plan a scene calls for (see trace.h). */
#include <stdio.h>
#include <string.h>

#include "trace.h"

static int add(trace_plan *pl, int *handle, const char *name, unsigned size)
{
	int h = qrt_plan_add(&pl->qp, name, size);
	*handle = h;
	return h < 0 ? h : 0;
}

int trace_plan_build(trace_plan *pl, const trace_scene *sc, int all)
{
	int i, v, j, r, moves = 0, scatters = 0;
	char nm[40]; /* longer than any name this makes; qrt_plan_add checks */
	memset(pl, 0, sizeof *pl);
	qrt_plan_init(&pl->qp);
	pl->all = all;
	pl->time = pl->lens = -1;
	for (v = 0; v <= TRACE_MAX_BOUNCES; v++)
		for (j = 0; j < TRACE_MAX_AREA_LIGHTS; j++)
			pl->light[v][j] = -1;
	for (v = 0; v < TRACE_MAX_BOUNCES; v++)
		pl->bsdf[v] = pl->rr[v] = -1;
	if (sc->t1 > sc->t0)
		for (i = 0; i < sc->nobjs; i++) {
			v3 u = sc->objs[i].vel;
			if (u.x != 0 || u.y != 0 || u.z != 0)
				moves = 1;
		}
	for (i = 0; i < sc->nmats; i++)
		if (sc->mats[i].kind != TRACE_MIRROR)
			scatters = 1;
	pl->nlight = sc->nareas;
	if (all && pl->nlight == 0)
		pl->nlight = 1;

	/* The order of declaration does not matter: qrt_plan puts pixel, time,
	 * lens first, then vertex by vertex light, bsdf, rr and the extras
	 * (light1_V, ...) of that vertex. */
	if ((r = add(pl, &pl->pixel, "pixel", 2)) != 0)
		return r;
	if ((moves || all) && (r = add(pl, &pl->time, "time", 1)) != 0)
		return r;
	if ((sc->cam.aperture > 0 || all) && (r = add(pl, &pl->lens, "lens", 2)) != 0)
		return r;
	for (v = 0; v <= sc->bounces; v++) {
		for (j = 0; j < pl->nlight; j++) {
			if (j == 0)
				snprintf(nm, sizeof nm, "light%d", v);
			else
				snprintf(nm, sizeof nm, "light%d_%d", j, v);
			if ((r = add(pl, &pl->light[v][j], nm, 2)) != 0)
				return r;
		}
		if (v == sc->bounces)
			break;
		if (scatters || all) {
			snprintf(nm, sizeof nm, "bsdf%d", v);
			if ((r = add(pl, &pl->bsdf[v], nm, 2)) != 0)
				return r;
		}
		if ((sc->roulette >= 0 && v >= sc->roulette) || all) {
			snprintf(nm, sizeof nm, "rr%d", v);
			if ((r = add(pl, &pl->rr[v], nm, 1)) != 0)
				return r;
		}
	}
	return 0;
}

char *trace_plan_describe(const trace_plan *pl, char *buf, size_t n)
{
	if (n > 0 && qrt_plan_format(&pl->qp, buf, n) < 0)
		buf[0] = 0;
	return buf;
}
