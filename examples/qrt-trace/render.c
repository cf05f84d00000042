/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace: the path estimator and the pixel loop (see trace.h).
 *
 * One sample of pixel (x, y) is one camera path: pixel position, time and
 * lens point from the sampler; at each vertex v = 0..K next-event estimation
 * to every point light (no randomness) and every area light (one 2D effect
 * each), then a BSDF direction (2D) and, where the scene asks for it, a
 * Russian-roulette decision (1D). Emission of area lights reached by a BSDF
 * ray is counted only after a mirror or from the camera (elsewhere the
 * light sample has counted it); a material's own `emit` is counted on every
 * hit, since nothing samples it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "trace.h"

#define PI 3.14159265358979323846

/* Rays leave a surface from a point moved off it along the normal (on the
 * side they leave to), by 1e-7 of the point's magnitude (at least 1e-7):
 * far above the rounding of an intersection in double precision, far below
 * any feature of a scene in ordinary units. */
static v3 offset(v3 p, v3 n)
{
	double m = fabs(p.x);
	if (fabs(p.y) > m)
		m = fabs(p.y);
	if (fabs(p.z) > m)
		m = fabs(p.z);
	return v3mad(p, n, 1e-7 * (m > 1 ? m : 1));
}

/* Shirley and Chiu's concentric map of [0,1)^2 onto the unit disk: it keeps
 * strata as strata (areas are preserved and neighbourhoods stay near). */
static void concentric(const double u[2], double *x, double *y)
{
	double a = 2 * u[0] - 1, b = 2 * u[1] - 1, r, phi;
	if (a == 0 && b == 0) {
		*x = *y = 0;
		return;
	}
	if (fabs(a) > fabs(b)) {
		r = a;
		phi = (PI / 4) * (b / a);
	} else {
		r = b;
		phi = (PI / 2) - (PI / 4) * (a / b);
	}
	*x = r * cos(phi);
	*y = r * sin(phi);
}

/* BSDF value times nothing: f(wi, wo) for the material at a vertex. */
static v3 bsdf_eval(const trace_material *m, v3 n, v3 wo, v3 wi)
{
	if (m->kind == TRACE_LAMBERT)
		return v3scale(m->color, 1.0 / PI);
	if (m->kind == TRACE_GLOSSY) {
		/* modified Phong (Lafortune and Willems 1994), normalized so
		 * that a lobe at normal incidence reflects exactly color */
		v3 r = v3sub(v3scale(n, 2 * v3dot(n, wo)), wo);
		double c = v3dot(r, wi);
		if (c <= 0)
			return v3make(0, 0, 0);
		return v3scale(m->color, (m->exponent + 2) / (2 * PI) * pow(c, m->exponent));
	}
	return v3make(0, 0, 0); /* mirror: a delta, never evaluated */
}

struct ctx {
	const trace_scene *sc;
	const trace_plan *pl;
	qrt_sample st;  /* the sample being traced */
	uint64_t draws; /* dimensions drawn (a 2D effect counts 2) */
};

/* Every random number of a render comes through these two. */
static double get1(struct ctx *C, int effect)
{
	C->draws += 1;
	return qrt_sampler_get1d(&C->st, effect);
}

static void get2(struct ctx *C, int effect, double u[2])
{
	C->draws += 2;
	qrt_sampler_get2d(&C->st, effect, u);
}

static void add_point_lights(struct ctx *C, const trace_material *m, v3 p, v3 n, v3 wo,
			     double time, v3 beta, v3 *L)
{
	const trace_scene *sc = C->sc;
	int i;
	for (i = 0; i < sc->nlights; i++) {
		const trace_light *l = &sc->lights[i];
		v3 wi, f;
		double d2, d, c;
		if (l->kind != TRACE_POINT_LIGHT)
			continue;
		wi = v3sub(l->pos, p);
		d2 = v3dot(wi, wi);
		if (!(d2 > 0))
			continue;
		d = sqrt(d2);
		wi = v3scale(wi, 1.0 / d);
		c = v3dot(n, wi);
		if (c <= 0)
			continue;
		f = bsdf_eval(m, n, wo, wi);
		if (f.x == 0 && f.y == 0 && f.z == 0)
			continue;
		if (trace_occluded(sc, offset(p, n), wi, time, d * (1 - 1e-9), -1))
			continue;
		*L = v3add(*L, v3scale(v3mul(beta, v3mul(f, l->power)), c / d2));
	}
}

static void add_area_lights(struct ctx *C, int v, const trace_material *m, v3 p, v3 n,
			    v3 wo, double time, v3 beta, v3 *L)
{
	const trace_scene *sc = C->sc;
	int j;
	for (j = 0; j < C->pl->nlight; j++) {
		double u[2], d2, d, cs, cl;
		const trace_light *l;
		const trace_object *o;
		v3 q, wi, f;
		get2(C, C->pl->light[v][j], u);
		if (j >= sc->nareas || !m)
			continue; /* --plan all: drawn, not needed */
		l = &sc->lights[sc->area_index[j]];
		o = &sc->objs[l->obj];
		q = v3mad(v3mad(o->p, o->a, u[0]), o->b, u[1]);
		wi = v3sub(q, p);
		d2 = v3dot(wi, wi);
		if (!(d2 > 0))
			continue;
		d = sqrt(d2);
		wi = v3scale(wi, 1.0 / d);
		cs = v3dot(n, wi);
		cl = -v3dot(o->n, wi);
		if (cs <= 0 || cl <= 0)
			continue;
		f = bsdf_eval(m, n, wo, wi);
		if (f.x == 0 && f.y == 0 && f.z == 0)
			continue;
		if (trace_occluded(sc, offset(p, n), wi, time, d * (1 - 1e-9), l->obj))
			continue;
		*L = v3add(*L, v3scale(v3mul(beta, v3mul(f, l->power)), cs * cl * l->area / d2));
	}
}

/* One camera path; returns its radiance estimate. */
static v3 path(struct ctx *C, uint32_t x, uint32_t y, int W, int H)
{
	const trace_scene *sc = C->sc;
	const trace_plan *pl = C->pl;
	const trace_camera *cam = &sc->cam;
	v3 L = v3make(0, 0, 0), beta = v3make(1, 1, 1), org, dir;
	double u[2], time = sc->t0, sx, sy;
	int v, specular = 1;

	get2(C, pl->pixel, u);
	sx = (2 * (x + u[0]) / W - 1) * cam->tanv * W / H;
	sy = (1 - 2 * (y + u[1]) / H) * cam->tanv;
	dir = v3mad(v3mad(cam->fwd, cam->right, sx), cam->upv, sy);
	org = cam->eye;
	if (pl->time >= 0)
		time = sc->t0 + get1(C, pl->time) * (sc->t1 - sc->t0);
	if (pl->lens >= 0) {
		/* the point seen in focus, through a point of the lens */
		v3 f = v3mad(cam->eye, dir, cam->focus);
		double lx, ly;
		get2(C, pl->lens, u);
		concentric(u, &lx, &ly);
		org = v3mad(v3mad(cam->eye, cam->right, lx * cam->aperture), cam->upv,
			    ly * cam->aperture);
		dir = v3sub(f, org);
	}
	dir = v3norm(dir);

	for (v = 0;; v++) {
		trace_hit h;
		const trace_object *o;
		const trace_material *m;
		v3 wo;
		if (!trace_intersect(sc, org, dir, time, 1e300, &h)) {
			L = v3add(L, v3mul(beta, sc->background));
			break;
		}
		o = &sc->objs[h.obj];
		if (o->light >= 0) {
			/* an area light: emits on its front side, reflects nothing */
			if (h.front && specular)
				L = v3add(L, v3mul(beta, sc->lights[o->light].power));
			if (pl->all) /* keep drawing what this vertex would draw */
				add_area_lights(C, v, NULL, h.p, h.n, dir, time, beta, &L);
			break;
		}
		m = &sc->mats[o->mat];
		wo = v3scale(dir, -1.0);
		L = v3add(L, v3mul(beta, m->emit));
		if (m->kind != TRACE_MIRROR) {
			add_point_lights(C, m, h.p, h.n, wo, time, beta, &L);
			add_area_lights(C, v, m, h.p, h.n, wo, time, beta, &L);
		} else if (pl->all) {
			add_area_lights(C, v, NULL, h.p, h.n, wo, time, beta, &L);
		}
		if (v == sc->bounces)
			break;

		if (m->kind == TRACE_MIRROR) {
			if (pl->bsdf[v] >= 0)
				get2(C, pl->bsdf[v], u); /* declared, not needed */
			dir = v3sub(v3scale(h.n, 2 * v3dot(h.n, wo)), wo);
			beta = v3mul(beta, m->color);
			specular = 1;
		} else {
			v3 t, b, nl;
			double dx, dy, dz;
			get2(C, pl->bsdf[v], u);
			if (m->kind == TRACE_LAMBERT) {
				/* cosine-weighted: f cos / pdf = color */
				nl = h.n;
				concentric(u, &dx, &dy);
				dz = 1 - dx * dx - dy * dy;
				dz = dz > 0 ? sqrt(dz) : 0;
				beta = v3mul(beta, m->color);
			} else {
				/* around the mirror direction r, pdf (n+1)/(2 pi) cos^n:
				 * f cos / pdf = color (n+2)/(n+1) cos(theta_i) */
				double ca = pow(u[0], 1.0 / (m->exponent + 1)), sa, phi = 2 * PI * u[1];
				nl = v3sub(v3scale(h.n, 2 * v3dot(h.n, wo)), wo);
				sa = sqrt(1 - ca * ca > 0 ? 1 - ca * ca : 0);
				dx = sa * cos(phi);
				dy = sa * sin(phi);
				dz = ca;
			}
			v3basis(nl, &t, &b);
			dir = v3norm(v3add(v3add(v3scale(t, dx), v3scale(b, dy)), v3scale(nl, dz)));
			if (m->kind == TRACE_GLOSSY) {
				double ci = v3dot(dir, h.n);
				if (ci <= 0)
					break; /* below the surface: the sample is 0 */
				beta = v3scale(v3mul(beta, m->color),
					       (m->exponent + 2) / (m->exponent + 1) * ci);
			}
			specular = 0;
		}
		if (pl->rr[v] >= 0) {
			double q = v3max(beta), r = get1(C, pl->rr[v]);
			if (sc->roulette >= 0 && v >= sc->roulette) {
				if (q < 1) {
					if (!(r < q))
						break;
					beta = v3scale(beta, 1.0 / q);
				}
			}
		}
		if (beta.x == 0 && beta.y == 0 && beta.z == 0)
			break;
		org = offset(h.p, h.n);
	}
	return L;
}

/* ---- the pixel loop ---------------------------------------------------- */

struct shared {
	trace_render *R;
	qrt_sampler *S;
	trace_mutex *mu;
	int next_row, rows_done;
	int failed;
	char err[200];
	time_t last;
};


static void progress(struct shared *sh)
{
	int H = sh->R->height, k = sh->rows_done, i, w = 40;
	char bar[64];
	for (i = 0; i < w; i++)
		bar[i] = i < (k * w) / H ? '#' : '.';
	bar[w] = 0;
	fprintf(stderr, "\r[%s] %3d%%", bar, (k * 100) / H);
	if (k == H)
		fputc('\n', stderr);
	fflush(stderr);
}

static void work(void *arg)
{
	struct shared *sh = arg;
	trace_render *R = sh->R;
	struct ctx C;
	int W = R->width, H = R->height;
	C.sc = R->sc;
	C.pl = R->pl;
	C.draws = 0;
	for (;;) {
		int y, x;
		trace_mutex_lock(sh->mu);
		y = sh->next_row++;
		trace_mutex_unlock(sh->mu);
		if (y >= H)
			break;
		for (x = 0; x < W; x++) {
			double s[3] = { 0, 0, 0 }, q[3] = { 0, 0, 0 };
			uint32_t i;
			size_t k = ((size_t)y * (size_t)W + (size_t)x) * 3;
			int c;
			for (i = 0; i < R->spp; i++) {
				v3 l;
				qrt_sampler_start(sh->S, &C.st, (uint32_t)x, (uint32_t)y, i);
				l = path(&C, (uint32_t)x, (uint32_t)y, W, H);
				s[0] += l.x;
				s[1] += l.y;
				s[2] += l.z;
				q[0] += l.x * l.x;
				q[1] += l.y * l.y;
				q[2] += l.z * l.z;
			}
			for (c = 0; c < 3; c++) {
				double mean = s[c] / R->spp;
				R->rgb[k + (size_t)c] = (float)mean;
				if (R->se) {
					double var = 0;
					if (R->spp > 1) {
						var = (q[c] - s[c] * mean) / (R->spp - 1);
						if (var < 0)
							var = 0;
					}
					R->se[k + (size_t)c] = (float)sqrt(var / R->spp);
				}
			}
		}
		trace_mutex_lock(sh->mu);
		R->draws += C.draws;
		C.draws = 0;
		sh->rows_done++;
		if (R->progress) {
			time_t now = time(NULL);
			if (now != sh->last || sh->rows_done == H) {
				sh->last = now;
				progress(sh);
			}
		}
		trace_mutex_unlock(sh->mu);
	}
}

int trace_render_run(trace_render *R, char *err, size_t errlen)
{
	struct shared sh;
	qrt_sampler_params sp;
	qrt_sampler *S = NULL;
	void *scratch = NULL, **args = NULL;
	size_t bytes = 0;
	int k, n = R->threads, r = -1, q;
	if (n < 1 || R->width < 1 || R->height < 1 || R->spp < 1) {
		snprintf(err, errlen, "render: bad size, spp or thread count");
		return -1;
	}
	memset(&sh, 0, sizeof sh);
	memset(&sp, 0, sizeof sp);
	R->draws = 0;
	sp.technique = R->technique;
	sp.spp = R->spp;
	sp.seed = R->seed;
	sp.frame = 0;
	/* one sampler, read-only while the threads share it */
	if ((q = qrt_sampler_scratch_size(&R->pl->qp, &sp, &bytes)) != 0 ||
	    !(S = malloc(sizeof *S)) || (bytes && !(scratch = malloc(bytes))) ||
	    (q = qrt_sampler_init(S, &R->pl->qp, &sp, scratch, bytes)) != 0) {
		snprintf(err, errlen, "sampler %s with spp %u: %s",
			 qrt_technique_name(R->technique) ? qrt_technique_name(R->technique) : "?",
			 R->spp, q ? qrt_strerror(q) : "out of memory");
		goto out;
	}
	sh.R = R;
	sh.S = S;
	sh.last = (time_t)-1;
	if (!(sh.mu = trace_mutex_new())) {
		snprintf(err, errlen, "render: cannot create a mutex");
		goto out;
	}
	if (n > R->height)
		n = R->height;
	if (!(args = calloc((size_t)n, sizeof *args))) {
		snprintf(err, errlen, "render: out of memory");
		goto out;
	}
	for (k = 0; k < n; k++)
		args[k] = &sh;
	if (trace_threads_run(n, work, args) != 0) {
		snprintf(err, errlen, "render: cannot start %d threads", n);
		goto out;
	}
	r = 0;
out:
	free(args);
	if (sh.mu)
		trace_mutex_free(sh.mu);
	free(scratch);
	free(S);
	return r;
}
