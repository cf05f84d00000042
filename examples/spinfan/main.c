/* SPDX-License-Identifier: MIT */
/*
 * spinfan: the motion-blur experiment of slides 37-41. Renders a spinning
 * fan with 16 samples per pixel over (x, y, t) by each technique, compares
 * with the exact pixel coverage and prints RMS and maximum error beside the
 * talk's, with the time each technique costs. See docs/experiments.md.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/fan.h"
#include "scenes/report.h"
#include "scenes/sampling.h"
#include "scenes/zoneplate.h" /* Gauss-Legendre nodes */

static const exp_tech techs[] = {
	{ "random", EXP_RANDOM, 0, 0 },
	{ "random-time", EXP_JITTER, 0, 0 },
	{ "hammersley", EXP_HAMMERSLEY, 0, 0 },
	{ "hammersley-c", EXP_HAMMERSLEY_C, 0, 0 },
	{ "qs-hilbert", EXP_QS, QRT_MAP_HILBERT, QRT_SCRAMBLE_NONE },
	{ "qs-morton", EXP_QS, QRT_MAP_MORTON, QRT_SCRAMBLE_NONE },
	{ "qs-gray", EXP_QS, QRT_MAP_GRAY, QRT_SCRAMBLE_NONE },
	{ "qs-xor", EXP_QS, QRT_MAP_XOR, QRT_SCRAMBLE_NONE },
	{ "qs-xor-owen", EXP_QS, QRT_MAP_XOR, QRT_SCRAMBLE_OWEN },
};
#define NTECH (sizeof techs / sizeof techs[0])

/* Keeps the generate-only timing loops from being optimized away. */
volatile double exp_sink;

/* Slide 41: RMS and maximum error. */
static int talk_row(const char *name, double *rms, double *mx)
{
	if (!strcmp(name, "random-time")) { *rms = 0.102; *mx = 0.530; return 1; }
	if (!strcmp(name, "hammersley")) { *rms = 0.0409; *mx = 0.247; return 1; }
	if (!strcmp(name, "qs-hilbert")) { *rms = 0.0277; *mx = 0.267; return 1; }
	if (!strcmp(name, "qs-xor")) { *rms = 0.0277; *mx = 0.191; return 1; }
	return 0;
}

struct run {
	fan_scene sc;
	uint32_t spp, reps;
	uint64_t seed;
	double *ref, *est, *img, *pts;
};

static int render(struct run *R, exp_sampler *S)
{
	const fan_scene *sc = &R->sc;
	uint32_t px, py, s;
	for (py = 0; py < sc->h; py++)
		for (px = 0; px < sc->w; px++) {
			unsigned hits = 0;
			int r = exp_sampler_pixel(S, px, py, R->pts);
			if (r != 0)
				return r;
			for (s = 0; s < R->spp; s++) {
				const double *p = R->pts + (size_t)s * S->dims;
				double t = S->dims > 2 ? p[2] : 0.0;
				hits += (unsigned)fan_covered(sc, px + p[0], py + p[1], t);
			}
			R->est[(size_t)py * sc->w + px] = (double)hits / (double)R->spp;
		}
	return 0;
}

static int generate_only(struct run *R, exp_sampler *S, double *sink)
{
	uint32_t px, py;
	double acc = 0.0;
	for (py = 0; py < R->sc.h; py++)
		for (px = 0; px < R->sc.w; px++) {
			int r = exp_sampler_pixel(S, px, py, R->pts);
			if (r != 0)
				return r;
			acc += R->pts[0] + R->pts[(size_t)R->spp * S->dims - 1];
		}
	*sink += acc;
	return 0;
}

static int usage(void)
{
	fprintf(stderr, "usage: spinfan [--size N] [--blades B] [--width DEG] [--turn DEG]\n"
			"               [--spp N] [--seed S] [--reps R] [--out DIR] [--no-images] [--no-timing]\n");
	return 2;
}

int main(int argc, char **argv)
{
	struct run R;
	uint32_t size = 256, seed32 = 1, blades = 3, ngl = 8, px, py;
	double width_deg = 40.0, turn_deg = 60.0, gl_x[ZP_GL_MAX], gl_w[ZP_GL_MAX];
	double gl2_x[ZP_GL_MAX], gl2_w[ZP_GL_MAX], d_gl = 0.0, sink = 0.0, base_rms = 0.0;
	double mean_cov = 0.0;
	unsigned long events = 0, maxev = 0, unconverged = 0;
	fan_quad quad;
	size_t npix, t, nblur = 0;
	int images = 1, timing = 1, i;
	const char *outdir = "build/experiments";
	struct { double rms, max, gen, pix, genratio, pixratio; } res[NTECH];
	exp_sampler S0;
	char path[1200];

	tool_begin("spinfan"); /* a write error on stdout: one line, exit 1 */
	memset(&R, 0, sizeof R);
	R.spp = 16;
	R.reps = 5;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		int bad = 0;
		if (!strcmp(a, "--size")) bad = exp_parse_u32(a, v, 2, 4096, &size), i++;
		else if (!strcmp(a, "--blades")) bad = exp_parse_u32(a, v, 1, FAN_MAX_BLADES, &blades), i++;
		else if (!strcmp(a, "--width")) bad = exp_parse_double(a, v, 0.1, 359.0, &width_deg), i++;
		else if (!strcmp(a, "--turn")) bad = exp_parse_double(a, v, 0.0, 360.0 * FAN_MAX_TURNS, &turn_deg), i++;
		else if (!strcmp(a, "--spp")) bad = exp_parse_u32(a, v, 1, EXP_MAX_SPP, &R.spp), i++;
		else if (!strcmp(a, "--seed")) bad = exp_parse_u32(a, v, 0, UINT32_MAX, &seed32), i++;
		else if (!strcmp(a, "--reps")) bad = exp_parse_u32(a, v, 1, 100, &R.reps), i++;
		else if (!strcmp(a, "--out") && v) outdir = v, i++;
		else if (!strcmp(a, "--no-images")) images = 0;
		else if (!strcmp(a, "--no-timing")) timing = 0;
		else return usage();
		if (bad)
			return 2;
	}
	R.seed = seed32;
	if (fan_scene_init(&R.sc, size, size, blades, width_deg * M_PI / 180.0,
			   turn_deg * M_PI / 180.0) != 0) {
		fprintf(stderr, "spinfan: bad scene (blades x width must be below 360 degrees)\n");
		return 2;
	}
	npix = (size_t)size * size;
	R.ref = malloc(npix * sizeof *R.ref);
	R.est = malloc(npix * sizeof *R.est);
	R.img = malloc(npix * sizeof *R.img);
	R.pts = malloc((size_t)R.spp * EXP_MAX_DIMS * sizeof *R.pts);
	if (!R.ref || !R.est || !R.img || !R.pts) {
		fprintf(stderr, "spinfan: out of memory\n");
		return 1;
	}
	if (images && exp_mkdir_p(outdir) != 0)
		return 1;

	/* Reference: GL on every smooth piece, checked against a higher order. */
	zp_gauss_legendre(ngl, gl_x, gl_w);
	zp_gauss_legendre(ngl + 8, gl2_x, gl2_w);
	quad.n1 = ngl;
	quad.x1 = gl_x;
	quad.w1 = gl_w;
	quad.n2 = ngl + 8;
	quad.x2 = gl2_x;
	quad.w2 = gl2_w;
	for (py = 0; py < size; py++)
		for (px = 0; px < size; px++) {
			unsigned ne, nbad;
			double err;
			double v = fan_ref_adaptive(&R.sc, px, py, &quad, 1e-13, &err, &nbad, &ne);
			if (err > d_gl)
				d_gl = err;
			unconverged += nbad;
			if (!(v >= -1e-12 && v <= 1.0 + 1e-12)) {
				fprintf(stderr, "spinfan: reference %.17g outside [0,1] at (%u,%u)\n",
					v, px, py);
				return 1;
			}
			R.ref[(size_t)py * size + px] = v;
			events += ne;
			if (ne > maxev)
				maxev = ne;
			if (v > 1e-12 && v < 1.0 - 1e-12)
				nblur++;
			mean_cov += v;
		}

	printf("spinning fan: %ux%u pixels, %u blades of %.1f deg from r = %.1f to %.1f px,\n"
	       "turning %.1f deg during the shutter; mean coverage %.4f, %.1f%% of pixels partly "
	       "covered\n",
	       size, size, blades, width_deg, R.sc.r0, R.sc.r1, turn_deg, mean_cov / npix,
	       100.0 * nblur / npix);
	printf("sampled dimensions: %u (%s)\n", R.sc.dims,
	       R.sc.dims == 3 ? "pixel x, pixel y, time" : "pixel x, pixel y: the fan does not move");
	printf("%u samples per pixel, seed %u; ", R.spp, seed32);
	if (timing)
		printf("timing: best of %u runs, each paired with random sampling\n", R.reps);
	else
		printf("no timing\n");
	printf("reference: exact clipped area, GL%u per smooth piece in t, bisected until GL%u "
	       "agrees to 1e-13 (%lu breakpoints, at most %lu in a pixel); largest pixel sum of "
	       "|GL%u - GL%u| = %.2e\n\n",
	       ngl + 8, ngl, events, maxev, ngl + 8, ngl, d_gl);
	if (!(d_gl < 1e-8) || unconverged) {
		fprintf(stderr, "spinfan: the reference quadrature has not converged (GL%u vs GL%u "
				"differ by %.2e, %lu pieces at the depth limit)\n", ngl, ngl + 8, d_gl,
			unconverged);
		return 1;
	}
	if (images) {
		snprintf(path, sizeof path, "%s/spinfan_ref.pgm", outdir);
		if (exp_write_pgm(path, R.ref, size, size, 0.0, 1.0) != 0)
			return 1;
	}

	if (exp_sampler_init(&S0, &techs[0], R.sc.dims, R.spp, R.seed, NULL, NULL, 0) != 0)
		return 1;
	for (t = 0; t < NTECH; t++) {
		exp_sampler S;
		double ns_render, ns_gen, nb_render, nb_gen, se = 0.0, mx = 0.0;
		int r = exp_sampler_init(&S, &techs[t], R.sc.dims, R.spp, R.seed, NULL, NULL, 0);
		if (r != 0) {
			fprintf(stderr, "spinfan: %s: %s\n", techs[t].name, qrt_strerror(r));
			return 1;
		}
		/* one render for the errors (renders are deterministic), then
		 * timing runs, each paired with one of random sampling (S0) so
		 * the ratio compares like with like under a changing load;
		 * techniques slower than 0.3 s a render get 2 pairs, over 2 s 1 */
		{
			double t0 = exp_now_ns(), once;
			unsigned reps = R.reps;
			r = render(&R, &S);
			once = exp_now_ns() - t0;
			if (once > 0.3e9 && reps > 2)
				reps = 2;
			if (once > 2e9)
				reps = 1;
			ns_render = ns_gen = nb_render = nb_gen = NAN;
			if (r == 0 && timing) {
				EXP_PAIRED_NS(reps, r |= render(&R, &S0), r |= render(&R, &S),
					      nb_render, ns_render);
				EXP_PAIRED_NS(reps, r |= generate_only(&R, &S0, &sink),
					      r |= generate_only(&R, &S, &sink), nb_gen, ns_gen);
			}
		}
		if (r != 0) {
			fprintf(stderr, "spinfan: %s: %s\n", techs[t].name, qrt_strerror(r));
			return 1;
		}
		for (px = 0; px < npix; px++) {
			double e = R.est[px] - R.ref[px];
			se += e * e;
			if (fabs(e) > mx)
				mx = fabs(e);
			R.img[px] = e;
		}
		res[t].rms = sqrt(se / npix);
		res[t].max = mx;
		res[t].gen = ns_gen / ((double)npix * R.spp);
		res[t].pix = ns_render / npix;
		res[t].genratio = ns_gen / nb_gen;
		res[t].pixratio = ns_render / nb_render;
		if (images) {
			snprintf(path, sizeof path, "%s/spinfan_%s_err.pgm", outdir, techs[t].name);
			if (exp_write_pgm(path, R.img, size, size, -0.5, 0.5) != 0)
				return 1;
			snprintf(path, sizeof path, "%s/spinfan_%s.pgm", outdir, techs[t].name);
			if (exp_write_pgm(path, R.est, size, size, 0.0, 1.0) != 0)
				return 1;
		}
	}
	/* error ratios against the talk's baseline, random time; time ratios
	 * against fully random sampling */
	base_rms = res[1].rms;
	printf("%-12s %8s %8s %7s | %7s %7s %7s | %8s %6s %8s %6s\n", "technique", "RMSerr",
	       "maxerr", "/rtime", "talkRMS", "talkMax", "/rtime", "gen_ns/s", "/rand",
	       "ns/pixel", "/rand");
	for (t = 0; t < NTECH; t++) {
		double trms, tmax;
		printf("%-12s %8.4f %8.4f %7.3f | ", techs[t].name, res[t].rms, res[t].max,
		       res[t].rms / base_rms);
		if (talk_row(techs[t].name, &trms, &tmax))
			printf("%7.4f %7.3f %7.3f | ", trms, tmax, trms / 0.102);
		else
			printf("%7s %7s %7s | ", "-", "-", "-");
		if (timing)
			printf("%8.2f %6.2f %8.1f %6.2f\n", res[t].gen, res[t].genratio, res[t].pix,
			       res[t].pixratio);
		else
			printf("%8s %6s %8s %6s\n", "-", "-", "-", "-");
	}
	exp_sink = sink;
	free(R.ref);
	free(R.est);
	free(R.img);
	free(R.pts);
	return 0;
}
