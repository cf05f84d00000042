/* SPDX-License-Identifier: MIT */
/*
 * zoneplate: the 2D experiment of slides 11-25 and 34. Renders the zone
 * plate sin(x^2 + y^2) with 16 box-filtered samples per pixel by each
 * sampling pattern, compares with the exact pixel integrals and prints the
 * error table beside the talk's, with the time each pattern costs.
 * See docs/experiments.md.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/optimized.h"
#include "scenes/report.h"
#include "scenes/sampling.h"
#include "scenes/zoneplate.h"

static const exp_tech techs[] = {
	{ "random", EXP_RANDOM, 0, 0 },
	{ "jittered", EXP_JITTER, 0, 0 },
	{ "poisson", EXP_POISSON, 0, 0 },
	{ "poisson-torus", EXP_POISSON_TORUS, 0, 0 },
	{ "hammersley", EXP_HAMMERSLEY, 0, 0 },
	{ "hammersley-c", EXP_HAMMERSLEY_C, 0, 0 },
	{ "bestcand", EXP_BESTCAND, 0, 0 },
	{ "cmj", EXP_CMJ, 0, 0 },
	{ "optimized", EXP_TABLE, 0, 0 },
};
#define NTECH (sizeof techs / sizeof techs[0])

/* Keeps the generate-only timing loops from being optimized away. */
volatile double exp_sink;

/* The talk's RMS Error column (slides 25 and 34). */
static double talk_rms(const char *name)
{
	if (!strcmp(name, "random")) return 0.153;
	if (!strcmp(name, "jittered")) return 0.064;
	if (!strcmp(name, "poisson") || !strcmp(name, "poisson-torus")) return 0.061;
	if (!strcmp(name, "hammersley")) return 0.045;
	if (!strcmp(name, "optimized")) return 0.017;
	return -1.0;
}

struct run {
	zp_scene sc;
	uint32_t spp, reps;
	uint64_t seed;
	const char *outdir;
	double *ref, *sigma, *est, *img, *pts;
};

/* One full render: samples, shading, box filter. */
static int render(struct run *R, exp_sampler *S)
{
	const zp_scene *sc = &R->sc;
	uint32_t px, py, s;
	for (py = 0; py < sc->h; py++)
		for (px = 0; px < sc->w; px++) {
			double sum = 0.0;
			double bx = sc->x0 + (double)px * sc->pix, by = sc->y0 + (double)py * sc->pix;
			int r = exp_sampler_pixel(S, px, py, R->pts);
			if (r != 0)
				return r;
			for (s = 0; s < R->spp; s++) {
				const double *p = R->pts + (size_t)s * S->dims;
				sum += zp_f(bx + p[0] * sc->pix, by + p[1] * sc->pix);
			}
			R->est[(size_t)py * sc->w + px] = sum / (double)R->spp;
		}
	return 0;
}

/* Sample generation alone (what the pattern costs without the scene). */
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
	fprintf(stderr,
		"usage: zoneplate [--size N] [--nyq K] [--spp N] [--seed S] [--reps R]\n"
		"                 [--out DIR] [--no-images] [--no-timing]\n");
	return 2;
}

int main(int argc, char **argv)
{
	struct run R;
	uint32_t size = 256, seed32 = 1, ngl = 16, px, py;
	double nyq = 1.0, gl_x[ZP_GL_MAX], gl_w[ZP_GL_MAX], gl2_x[ZP_GL_MAX], gl2_w[ZP_GL_MAX];
	double d_gl = 0.0, d_fr = 0.0, d_fr2 = 0.0, sink = 0.0, base_rms = 0.0;
	exp_sampler S0;
	int images = 1, timing = 1, i;
	size_t npix, t;
	void *scratch = NULL;
	size_t scratch_bytes = 0;
	char path[1200];

	tool_begin("zoneplate"); /* a write error on stdout: one line, exit 1 */
	memset(&R, 0, sizeof R);
	R.spp = 16;
	R.reps = 5;
	R.outdir = "build/experiments";
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		int bad = 0;
		if (!strcmp(a, "--size")) bad = exp_parse_u32(a, v, 1, 4096, &size), i++;
		else if (!strcmp(a, "--nyq")) bad = exp_parse_double(a, v, 0.01, 64.0, &nyq), i++;
		else if (!strcmp(a, "--spp")) bad = exp_parse_u32(a, v, 1, EXP_MAX_SPP, &R.spp), i++;
		else if (!strcmp(a, "--seed")) bad = exp_parse_u32(a, v, 0, UINT32_MAX, &seed32), i++;
		else if (!strcmp(a, "--reps")) bad = exp_parse_u32(a, v, 1, 100, &R.reps), i++;
		else if (!strcmp(a, "--out") && v) R.outdir = v, i++;
		else if (!strcmp(a, "--no-images")) images = 0;
		else if (!strcmp(a, "--no-timing")) timing = 0;
		else return usage();
		if (bad)
			return 2;
	}
	R.seed = seed32;
	if (zp_scene_init(&R.sc, size, size, nyq) != 0) {
		fprintf(stderr, "zoneplate: bad scene size\n");
		return 2;
	}
	npix = (size_t)size * size;
	R.ref = malloc(npix * sizeof *R.ref);
	R.sigma = malloc(npix * sizeof *R.sigma);
	R.est = malloc(npix * sizeof *R.est);
	R.img = malloc(npix * sizeof *R.img);
	R.pts = malloc((size_t)R.spp * EXP_MAX_DIMS * sizeof *R.pts);
	for (t = 0; t < NTECH; t++) {
		size_t b = exp_sampler_scratch_size(&techs[t], R.spp);
		if (b > scratch_bytes)
			scratch_bytes = b;
	}
	scratch = malloc(scratch_bytes ? scratch_bytes : 1);
	if (!R.ref || !R.sigma || !R.est || !R.img || !R.pts || !scratch) {
		fprintf(stderr, "zoneplate: out of memory\n");
		return 1;
	}
	if (images && exp_mkdir_p(R.outdir) != 0)
		return 1;

	/* Reference: 16 x 16 Gauss-Legendre per pixel, checked against 24 x 24
	 * and against the Fresnel product on every pixel. */
	zp_gauss_legendre(ngl, gl_x, gl_w);
	zp_gauss_legendre(ngl + 8, gl2_x, gl2_w);
	for (py = 0; py < size; py++)
		for (px = 0; px < size; px++) {
			size_t k = (size_t)py * size + px;
			zp_moments m = zp_ref_gl(&R.sc, px, py, ngl, gl_x, gl_w);
			zp_moments m2 = zp_ref_gl(&R.sc, px, py, ngl + 8, gl2_x, gl2_w);
			zp_moments mf = zp_ref_fresnel(&R.sc, px, py);
			R.ref[k] = m.mean;
			R.sigma[k] = zp_sigma(m, R.spp);
			if (fabs(m.mean - m2.mean) > d_gl) d_gl = fabs(m.mean - m2.mean);
			if (!(fabs(m.mean - mf.mean) <= d_fr)) d_fr = fabs(m.mean - mf.mean);
			if (!(fabs(m.mean2 - mf.mean2) <= d_fr2)) d_fr2 = fabs(m.mean2 - mf.mean2);
			if (!(R.sigma[k] > 0.0)) {
				fprintf(stderr, "zoneplate: pixel (%u,%u) has sigma 0\n", px, py);
				return 1;
			}
		}

	printf("zone plate sin(x^2+y^2): %ux%u pixels over [-%.4f, %.4f]^2, pixel %.6f;\n"
	       "frequency %.2f x Nyquist at the edge midpoints, %.2f x in the corners\n",
	       size, size, R.sc.R, R.sc.R, R.sc.pix, nyq, nyq * sqrt(2.0));
	{
		size_t nfar = 0;
		for (py = 0; py < size; py++)
			for (px = 0; px < size; px++) {
				double cx = R.sc.x0 + (px + 0.5) * R.sc.pix;
				double cy = R.sc.y0 + (py + 0.5) * R.sc.pix;
				nfar += cx * cx + cy * cy >= R.sc.R * R.sc.R;
			}
		printf("%.1f%% of pixels have r >= R (local frequency >= %.2f x Nyquist)\n",
		       100.0 * nfar / npix, nyq);
	}
	printf("sampled dimensions: %u (pixel x, pixel y; no time/lens/light)\n", R.sc.dims);
	printf("%u samples per pixel, seed %u; ", R.spp, seed32);
	if (timing)
		printf("timing: best of %u runs, each paired with random sampling\n", R.reps);
	else
		printf("no timing\n");
	printf("reference: %ux%u Gauss-Legendre; max |GL%u - GL%u| = %.2e, "
	       "max |GL - Fresnel| = %.2e (mean), %.2e (mean of f^2)\n\n",
	       ngl, ngl, ngl, ngl + 8, d_gl, d_fr, d_fr2);
	/* a reference that the two methods do not agree on is no reference:
	 * refuse rather than print errors measured against it */
	if (!(d_gl < 1e-8 && d_fr < 1e-8 && d_fr2 < 1e-8)) {
		fprintf(stderr, "zoneplate: the pixel references disagree by %.2e at this scale "
				"(more than 1e-8); use a smaller --nyq or a larger --size\n",
			fmax(d_gl, fmax(d_fr, d_fr2)));
		return 1;
	}
	if (images) {
		snprintf(path, sizeof path, "%s/zoneplate_ref.pgm", R.outdir);
		if (exp_write_pgm(path, R.ref, size, size, -1.0, 1.0) != 0)
			return 1;
	}

	if (exp_sampler_init(&S0, &techs[0], R.sc.dims, R.spp, R.seed, NULL, NULL, 0) != 0)
		return 1;
	printf("%-13s %7s %7s %8s %8s %8s %7s | %6s %6s | %8s %6s %8s %6s\n", "pattern",
	       "RMSerr", "maxerr", "RMSe/sig", "  r<R", "  r>=R", "/random", "talk", "/rand",
	       "gen_ns/s", "/rand", "ns/pixel", "/rand");
	for (t = 0; t < NTECH; t++) {
		exp_sampler S;
		uint64_t retries = 0;
		double ns_render, ns_gen, nb_render, nb_gen, se = 0.0, se_s = 0.0, mx = 0.0, lo = 0.0, hi = 0.0;
		size_t nlo = 0, nhi = 0;
		const double *table = NULL;
		struct qrt_optimized_info info;
		int r;
		if (techs[t].kind == EXP_TABLE) {
			r = qrt_optimized_pattern(R.spp, &table, &info);
			if (r != 0) {
				printf("%-12s no optimized table of %u points ships (%s)\n",
				       techs[t].name, R.spp, qrt_strerror(r));
				continue;
			}
			printf("  (optimized: qrt_optimized_pattern(%u), edge discrepancy %.4f, "
			       "star %.4f, optimizer seed %llu)\n", R.spp, info.edge, info.star,
			       (unsigned long long)info.seed);
		}
		r = exp_sampler_init(&S, &techs[t], R.sc.dims, R.spp, R.seed, table, scratch,
				     scratch_bytes);
		if (r != 0) {
			fprintf(stderr, "zoneplate: %s: %s\n", techs[t].name, qrt_strerror(r));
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
			retries = S.poisson_retries; /* of this one render */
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
			fprintf(stderr, "zoneplate: %s: %s\n", techs[t].name, qrt_strerror(r));
			return 1;
		}
		for (py = 0; py < size; py++)
			for (px = 0; px < size; px++) {
				size_t k = (size_t)py * size + px;
				double e = R.est[k] - R.ref[k], es = e / R.sigma[k];
				double cx = R.sc.x0 + (px + 0.5) * R.sc.pix, cy = R.sc.y0 + (py + 0.5) * R.sc.pix;
				se += e * e;
				se_s += es * es;
				if (fabs(e) > mx)
					mx = fabs(e);
				if (cx * cx + cy * cy < R.sc.R * R.sc.R)
					lo += es * es, nlo++;
				else
					hi += es * es, nhi++;
				R.img[k] = es;
			}
		if (t == 0)
			base_rms = sqrt(se / npix);
		printf("%-13s %7.4f %7.4f %8.4f %8.4f %8.4f %7.3f | ", techs[t].name,
		       sqrt(se / npix), mx, sqrt(se_s / npix), nlo ? sqrt(lo / nlo) : 0.0,
		       nhi ? sqrt(hi / nhi) : 0.0, sqrt(se / npix) / base_rms);
		if (talk_rms(techs[t].name) > 0)
			printf("%6.3f %6.3f | ", talk_rms(techs[t].name),
			       talk_rms(techs[t].name) / talk_rms("random"));
		else
			printf("%6s %6s | ", "-", "-");
		if (timing)
			printf("%9.2f %6.2f %9.1f %6.2f\n", ns_gen / ((double)npix * R.spp), ns_gen / nb_gen,
			       ns_render / npix, ns_render / nb_render);
		else
			printf("%9s %6s %9s %6s\n", "-", "-", "-", "-");
		if (retries)
			printf("  (%s: %llu dart-throwing run(s) stopped short of the count "
			       "and were rerun with a new seed)\n",
			       techs[t].name, (unsigned long long)retries);
		if (images) {
			snprintf(path, sizeof path, "%s/zoneplate_%s_err.pgm", R.outdir, techs[t].name);
			if (exp_write_pgm(path, R.img, size, size, -4.0, 4.0) != 0)
				return 1;
			snprintf(path, sizeof path, "%s/zoneplate_%s.pgm", R.outdir, techs[t].name);
			if (exp_write_pgm(path, R.est, size, size, -1.0, 1.0) != 0)
				return 1;
		}
	}
	if (timing) {
		/* what this scene saves by not sampling time: samplers made for
		 * the 2 dimensions it asks for against the same made for 3 */
		static const exp_tech extra[] = {
			{ "jittered", EXP_JITTER, 0, 0 },
			{ "qs-hilbert", EXP_QS, QRT_MAP_HILBERT, QRT_SCRAMBLE_NONE },
		};
		size_t e;
		printf("\nan unneeded time dimension would cost (generation, ns/sample):\n");
		for (e = 0; e < sizeof extra / sizeof extra[0]; e++) {
			exp_sampler S2, S3;
			double ns2, ns3;
			int r = exp_sampler_init(&S2, &extra[e], 2, R.spp, R.seed, NULL, NULL, 0);
			r |= exp_sampler_init(&S3, &extra[e], 3, R.spp, R.seed, NULL, NULL, 0);
			if (r != 0)
				return 1;
			EXP_PAIRED_NS(R.reps, r |= generate_only(&R, &S2, &sink),
				      r |= generate_only(&R, &S3, &sink), ns2, ns3);
			if (r != 0)
				return 1;
			printf("  %-11s x,y: %6.1f   x,y,t: %6.1f   (%.2fx)\n", extra[e].name,
			       ns2 / ((double)npix * R.spp), ns3 / ((double)npix * R.spp), ns3 / ns2);
		}
	}
	exp_sink = sink;
	free(R.ref);
	free(R.sigma);
	free(R.est);
	free(R.img);
	free(R.pts);
	free(scratch);
	return 0;
}
