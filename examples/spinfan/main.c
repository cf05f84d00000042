/* SPDX-License-Identifier: MIT */
/*
 * spinfan: the motion-blur experiment of slides 37-41. Renders a spinning
 * fan with 16 samples per pixel over (x, y, t) by each technique, compares
 * with the exact pixel coverage and prints RMS and maximum error beside the
 * talk's, the error's structure across neighbouring pixels and the time
 * each technique costs; on request the error against samples per pixel
 * (--sweep) as data for the plots. See docs/experiments.md.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/tool.h"
#include "scenes/fan.h"
#include "scenes/measure.h"
#include "scenes/render.h"
#include "scenes/report.h"
#include "scenes/pixel_samples.h"
#include "scenes/tables.h"

/* Keeps the generate-only timing loops from being optimized away. */
volatile double timing_sink;

static const char *const sweep_rows[] = {
	"random-time", "stratified", "sobol", "hammersley", "hammersley-fixed", "qs-hilbert",
	"qs-xor", "qs-row-major", "qs-random-order", "qs-hilbert-fixed", "qs-hilbert-owen",
};
static const uint32_t sweep_spp[] = { 4, 16, 64, 256, 1024 };
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))
#define BASE_ROW 1 /* random-time: the talk's base row */

struct run {
	fan_scene sc;
	uint32_t spp, reps;
	uint64_t seed;
	int timing;
	double *ref, *est, *err, *pts;
};

struct result {
	int ran;
	char why[200];
	err_stats st;
	double ns_gen, ns_pix, gen_ratio, pix_ratio;
};

static void run_row(struct run *R, const table_row *row, uint32_t spp, pixel_sampler *S0,
		    struct result *res, int timing)
{
	const fan_scene *sc = &R->sc;
	size_t npix = (size_t)sc->w * sc->h;
	pixel_sampler S;
	double t0, once, sink = 0.0;
	unsigned reps = R->reps;
	int r;
	memset(res, 0, sizeof *res);
	res->ns_gen = res->ns_pix = res->gen_ratio = res->pix_ratio = NAN;
	r = pixel_sampler_init(&S, &row->tech, sc->dims, spp, R->seed, NULL, NULL, 0);
	if (r != 0) {
		snprintf(res->why, sizeof res->why, "cannot be made for %u samples per pixel (%s)",
			 spp, qrt_strerror(r));
		return;
	}
	t0 = report_now_ns();
	r = render_fan(sc, &S, R->pts, R->est);
	once = report_now_ns() - t0;
	if (r != 0) {
		snprintf(res->why, sizeof res->why, "failed: %s", qrt_strerror(r));
		return;
	}
	measure_error(R->est, R->ref, sc->w, sc->h, R->err, &res->st);
	res->ran = 1;
	res->ns_pix = once / npix; /* replaced by the paired timing when there is one */
	if (!timing)
		return;
	if (once > 0.3e9 && reps > 2)
		reps = 2;
	if (once > 2e9)
		reps = 1;
	{
		double nb_render, ns_render, nb_gen, ns_gen;
		r = 0;
		REPORT_PAIRED_NS(reps, r |= render_fan(sc, S0, R->pts, R->est),
				 r |= render_fan(sc, &S, R->pts, R->est), nb_render, ns_render);
		REPORT_PAIRED_NS(reps, r |= render_samples_only(S0, sc->w, sc->h, R->pts, &sink),
				 r |= render_samples_only(&S, sc->w, sc->h, R->pts, &sink), nb_gen,
				 ns_gen);
		timing_sink += sink;
		if (r != 0)
			return;
		res->ns_gen = ns_gen / ((double)npix * spp);
		res->gen_ratio = ns_gen / nb_gen;
		res->ns_pix = ns_render / npix;
		res->pix_ratio = ns_render / nb_render;
	}
	render_fan(sc, &S, R->pts, R->est); /* this technique's estimate again */
}

static int sweep(struct run *R, const char *path)
{
	FILE *f = fopen(path, "w");
	size_t t, q;
	if (!f) {
		fprintf(stderr, "spinfan: cannot write %s\n", path);
		return 1;
	}
	printf("\nRMS error against samples per pixel (%ux%u, one render each, time per "
	       "pixel of that render):\n%-22s", R->sc.w, R->sc.h, "technique");
	for (q = 0; q < N_OF(sweep_spp); q++)
		printf(" %9u", sweep_spp[q]);
	printf("   slope\n");
	fprintf(f, "# spinfan --size %u --seed %llu --sweep: blocks of spp, RMS error, ns per "
		   "pixel\n", R->sc.w, (unsigned long long)R->seed);
	for (t = 0; t < N_OF(sweep_rows); t++) {
		const table_row *row = table_find(fan_rows, fan_nrows, sweep_rows[t]);
		double x[N_OF(sweep_spp)], y[N_OF(sweep_spp)], ns[N_OF(sweep_spp)], slope;
		char notes[600] = "";
		if (!row)
			continue;
		for (q = 0; q < N_OF(sweep_spp); q++) {
			struct result res;
			run_row(R, row, sweep_spp[q], NULL, &res, 0);
			x[q] = sweep_spp[q];
			y[q] = res.ran ? res.st.rms : NAN;
			ns[q] = res.ns_pix;
			if (!res.ran)
				snprintf(notes + strlen(notes), sizeof notes - strlen(notes),
					 "\n    %u spp: %s", sweep_spp[q], res.why);
		}
		slope = measure_loglog_slope(x, y, N_OF(sweep_spp));
		printf("%-22s", row->tech.name);
		for (q = 0; q < N_OF(sweep_spp); q++)
			if (y[q] == y[q])
				printf(" %9.5f", y[q]);
			else
				printf(" %9s", "-");
		printf("   %6.3f%s\n", slope, notes);
		fprintf(f, "%s\"%s (%.2f)\" 0 0\n", t ? "\n\n" : "", row->tech.name, slope);
		for (q = 0; q < N_OF(sweep_spp); q++)
			if (y[q] == y[q])
				fprintf(f, "%u %.6g %.6g\n", sweep_spp[q], y[q], ns[q]);
	}
	if (fclose(f) != 0) {
		fprintf(stderr, "spinfan: cannot write %s\n", path);
		return 1;
	}
	return 0;
}

static int usage(void)
{
	fprintf(stderr,
		"usage: spinfan [--size N] [--fan talk|small] [--blades B] [--width DEG]\n"
		"               [--turn DEG] [--r0 F] [--r1 F] [--spp N] [--seed S] [--reps R]\n"
		"               [--out DIR] [--no-images] [--no-timing] [--rows A,B,...]\n"
		"               [--sweep FILE]\n"
		"  --fan talk (default): B equal blades and gaps (B = 5), radii 0.02-0.75 of\n"
		"  the side, turning one blade width; --fan small: the first version's fan.\n"
		"  --blades, --width, --turn, --r0, --r1 change one thing of the chosen fan\n"
		"  (with --fan talk, --blades also sets width and turn to 180/B degrees).\n");
	return 2;
}

static int row_selected(const char *list, const char *name)
{
	size_t n = strlen(name);
	const char *p = list;
	if (!list)
		return 1;
	while ((p = strstr(p, name)) != NULL) {
		if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == '\0'))
			return 1;
		p += n;
	}
	return 0;
}

int main(int argc, char **argv)
{
	struct run R;
	uint32_t size = 256, seed32 = 1, blades = 0;
	double width_deg = -1.0, turn_deg = -1.0, r0 = -1.0, r1 = -1.0, base_rms;
	fan_params fp;
	fan_ref_info info;
	size_t npix, t;
	int images = 1, i, talk = 1, r, status = 0;
	const char *outdir = "build/experiments", *rows = NULL, *sweep_path = NULL;
	struct result *res;
	pixel_sampler S0;
	char path[1200];

	tool_begin("spinfan"); /* a write error on stdout: one line, exit 1 */
	memset(&R, 0, sizeof R);
	R.spp = 16;
	R.reps = 5;
	R.timing = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		int bad = 0;
		if (!strcmp(a, "--size")) bad = report_parse_u32(a, v, 2, 4096, &size), i++;
		else if (!strcmp(a, "--fan") && v && !strcmp(v, "talk")) talk = 1, i++;
		else if (!strcmp(a, "--fan") && v && !strcmp(v, "small")) talk = 0, i++;
		else if (!strcmp(a, "--blades")) bad = report_parse_u32(a, v, 1, FAN_MAX_BLADES, &blades), i++;
		else if (!strcmp(a, "--width")) bad = report_parse_double(a, v, 0.1, 179.0, &width_deg), i++;
		else if (!strcmp(a, "--turn")) bad = report_parse_double(a, v, 0.0, 360.0 * FAN_MAX_TURNS, &turn_deg), i++;
		else if (!strcmp(a, "--r0")) bad = report_parse_double(a, v, 1e-6, FAN_MAX_RADIUS, &r0), i++;
		else if (!strcmp(a, "--r1")) bad = report_parse_double(a, v, 1e-6, FAN_MAX_RADIUS, &r1), i++;
		else if (!strcmp(a, "--spp")) bad = report_parse_u32(a, v, 1, PIXEL_MAX_SPP, &R.spp), i++;
		else if (!strcmp(a, "--seed")) bad = report_parse_u32(a, v, 0, UINT32_MAX, &seed32), i++;
		else if (!strcmp(a, "--reps")) bad = report_parse_u32(a, v, 1, 100, &R.reps), i++;
		else if (!strcmp(a, "--out") && v) outdir = v, i++;
		else if (!strcmp(a, "--rows") && v) rows = v, i++;
		else if (!strcmp(a, "--sweep") && v) sweep_path = v, i++;
		else if (!strcmp(a, "--no-images")) images = 0;
		else if (!strcmp(a, "--no-timing")) R.timing = 0;
		else return usage();
		if (bad)
			return 2;
	}
	if (rows)
		for (t = 0; t <= strlen(rows);) {
			size_t n = strcspn(rows + t, ",");
			char name[64];
			if (n == 0 || n >= sizeof name) {
				fprintf(stderr, "spinfan: --rows: empty or overlong name\n");
				return 2;
			}
			memcpy(name, rows + t, n);
			name[n] = '\0';
			if (!table_find(fan_rows, fan_nrows, name)) {
				fprintf(stderr, "spinfan: --rows: no row '%s'\n", name);
				return 2;
			}
			t += n + 1;
		}
	if (talk)
		fan_params_talk(&fp, blades ? blades : FAN_TALK_BLADES);
	else {
		fan_params_small(&fp);
		if (blades)
			fp.blades = blades;
	}
	if (width_deg >= 0.0)
		fp.width = width_deg * M_PI / 180.0;
	if (turn_deg >= 0.0)
		fp.turn = turn_deg * M_PI / 180.0;
	if (r0 >= 0.0)
		fp.r0 = r0;
	if (r1 >= 0.0)
		fp.r1 = r1;
	R.seed = seed32;
	if (fan_scene_init(&R.sc, size, size, &fp) != 0) {
		fprintf(stderr, "spinfan: bad scene (a blade below 180 degrees, blades x width below "
				"360, 0 < r0 < r1)\n");
		return 2;
	}
	npix = (size_t)size * size;
	R.ref = malloc(npix * sizeof *R.ref);
	R.est = malloc(npix * sizeof *R.est);
	R.err = malloc(npix * sizeof *R.err);
	R.pts = malloc((size_t)PIXEL_MAX_SPP * PIXEL_MAX_DIMS * sizeof *R.pts);
	res = calloc(fan_nrows, sizeof *res);
	if (!R.ref || !R.est || !R.err || !R.pts || !res) {
		fprintf(stderr, "spinfan: out of memory\n");
		return 1;
	}
	if (images && report_mkdir_p(outdir) != 0)
		return 1;

	r = fan_reference_image(&R.sc, R.ref, &info);
	if (r != 0) {
		if (info.bad_value != 0.0)
			fprintf(stderr, "spinfan: reference %.17g outside [0,1] at (%u,%u)\n",
				info.bad_value, info.bad_x, info.bad_y);
		else
			fprintf(stderr, "spinfan: the reference quadrature has not converged (GL%u vs "
					"GL%u differ by %.2e, %lu pieces at the depth limit)\n",
				FAN_REF_GL1, FAN_REF_GL2, info.max_err, info.unconverged);
		return 1;
	}
	printf("spinning fan (%s): %ux%u pixels, %u blades of %.2f deg from r = %.2f to %.2f px "
	       "(%.3f-%.3f of the side),\nturning %.2f deg during the shutter; mean coverage "
	       "%.4f, %.1f%% of pixels partly covered, %.1f%% touched\n",
	       talk ? "the talk's" : "small", size, size, fp.blades, fp.width * 180.0 / M_PI,
	       R.sc.r0, R.sc.r1, fp.r0, fp.r1, fp.turn * 180.0 / M_PI, info.mean,
	       100.0 * info.partly / npix, 100.0 * info.touched / npix);
	if (talk && fp.turn == fp.width && 2.0 * fp.blades * fp.width > 2.0 * M_PI - 1e-9 &&
	    2.0 * fp.blades * fp.width < 2.0 * M_PI + 1e-9)
		printf("derivation (docs/experiments.md): random time gives sqrt(1/96) = %.4f over "
		       "the covered pixels, sqrt(%.4f/96) = %.4f over all\n",
		       sqrt(1.0 / 96.0), (double)info.touched / npix,
		       sqrt((double)info.touched / npix / 96.0));
	printf("sampled dimensions: %u (%s)\n", R.sc.dims,
	       R.sc.dims == 3 ? "pixel x, pixel y, time" : "pixel x, pixel y: the fan does not move");
	printf("%u samples per pixel, seed %u; ", R.spp, seed32);
	if (R.timing)
		printf("timing: best of %u runs, each paired with random sampling\n", R.reps);
	else
		printf("no timing\n");
	printf("reference: exact clipped area, GL%u per smooth piece in t, bisected until GL%u "
	       "agrees to 1e-13 (%lu breakpoints, at most %lu in a pixel); largest pixel sum of "
	       "|GL%u - GL%u| = %.2e\n",
	       FAN_REF_GL2, FAN_REF_GL1, info.events, info.max_events, FAN_REF_GL2, FAN_REF_GL1,
	       info.max_err);
	printf("blur k: RMS of the k x k block means of the error (uncorrelated errors give "
	       "RMS/k); lf8 = (8 blur8 / RMS)^2, 1 for uncorrelated errors\n\n");
	if (images) {
		snprintf(path, sizeof path, "%s/spinfan_ref.pgm", outdir);
		if (report_write_pgm(path, R.ref, size, size, 0.0, 1.0) != 0)
			return 1;
	}

	if (pixel_sampler_init(&S0, &fan_rows[0].tech, R.sc.dims, R.spp, R.seed, NULL, NULL, 0) !=
	    0)
		return 1;
	for (t = 0; t < fan_nrows; t++) {
		if (!row_selected(rows, fan_rows[t].tech.name) && t != BASE_ROW)
			continue;
		run_row(&R, &fan_rows[t], R.spp, &S0, &res[t], R.timing);
		if (res[t].ran && images) {
			snprintf(path, sizeof path, "%s/spinfan_%s_err.pgm", outdir, fan_rows[t].tech.name);
			if (report_write_pgm(path, R.err, size, size, -0.25, 0.25) != 0)
				return 1;
			snprintf(path, sizeof path, "%s/spinfan_%s.pgm", outdir, fan_rows[t].tech.name);
			if (report_write_pgm(path, R.est, size, size, 0.0, 1.0) != 0)
				return 1;
		}
	}
	/* error ratios against the talk's baseline, random time; time ratios
	 * against fully random sampling */
	base_rms = res[BASE_ROW].ran ? res[BASE_ROW].st.rms : NAN;
	printf("%-21s %7s %6s %6s | %7s %7s %7s %5s | %7s %6s %6s | %8s %6s %8s %6s\n", "technique",
	       "RMSerr", "maxerr", "/rtime", "blur2", "blur4", "blur8", "lf8", "talkRMS",
	       "tMax", "/rtime", "gen_ns/s", "/rand", "ns/pixel", "/rand");
	for (t = 0; t < fan_nrows; t++) {
		const table_row *row = &fan_rows[t];
		const struct result *q = &res[t];
		if (!row_selected(rows, row->tech.name) && t != BASE_ROW)
			continue;
		if (!q->ran) {
			printf("%-21s %s\n", row->tech.name, q->why);
			continue;
		}
		printf("%-21s %7.4f %6.3f %6.3f | %7.4f %7.4f %7.4f %5.2f | ", row->tech.name,
		       q->st.rms, q->st.max, q->st.rms / base_rms, q->st.block[1], q->st.block[2],
		       q->st.block[3], measure_lowfreq(&q->st, 3));
		if (row->talk)
			printf("%7.4f %6.3f %6.3f | ", row->talk_rms, row->talk_max,
			       row->talk_rms / fan_rows[BASE_ROW].talk_rms);
		else
			printf("%7s %6s %6s | ", "-", "-", "-");
		if (R.timing)
			printf("%8.2f %6.2f %8.1f %6.2f\n", q->ns_gen, q->gen_ratio, q->ns_pix,
			       q->pix_ratio);
		else
			printf("%8s %6s %8s %6s\n", "-", "-", "-", "-");
	}
	if (res[BASE_ROW].ran) {
		printf("\nbeside the talk (slide 41): the talk's rows against qrt's randomized "
		       "ones; variants below\n");
		report_beside_header("Random Time");
		for (t = 0; t < fan_nrows; t++)
			if (fan_rows[t].talk && fan_rows[t].beside && res[t].ran)
				report_beside_row(fan_rows[t].talk, fan_rows[t].talk_rms,
						  fan_rows[BASE_ROW].talk_rms, fan_rows[t].tech.name,
						  res[t].st.rms, base_rms);
		for (t = 0; t < fan_nrows; t++)
			if (fan_rows[t].talk && !fan_rows[t].beside && res[t].ran)
				report_beside_row(fan_rows[t].talk, fan_rows[t].talk_rms,
						  fan_rows[BASE_ROW].talk_rms, fan_rows[t].tech.name,
						  res[t].st.rms, base_rms);
		printf("(absolute: the talk's Random Time is %.3f; qrt's %.4f)\n",
		       fan_rows[BASE_ROW].talk_rms, base_rms);
	}
	if (sweep_path && sweep(&R, sweep_path) != 0)
		status = 1;
	free(res);
	free(R.ref);
	free(R.est);
	free(R.err);
	free(R.pts);
	return status;
}
