/* SPDX-License-Identifier: MIT */
/*
 * zoneplate: the 2D experiment of slides 11-25 and 34. Renders the zone
 * plate sin(x^2 + y^2) with 16 box-filtered samples per pixel by each
 * sampling pattern, compares with the exact pixel integrals and prints the
 * error table beside the talk's, with the time each pattern costs; on
 * request the error against samples per pixel (--sweep) and against the
 * local frequency (--freq) as data files for the plots.
 * See docs/experiments.md.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/tool.h"
#include "qrt/optimized.h"
#include "scenes/measure.h"
#include "scenes/render.h"
#include "scenes/report.h"
#include "scenes/pixel_samples.h"
#include "scenes/tables.h"
#include "scenes/zoneplate.h"

/* Keeps the generate-only timing loops from being optimized away. */
volatile double timing_sink;

/* The rows of the spp sweep and their spp values (make plots). */
static const char *const sweep_rows[] = {
	"random", "jittered", "poisson", "hammersley", "hammersley-owen", "hammersley-fixed",
	"cmj", "sobol", "pmj02", "optimized", "optimized-fixed",
};
static const uint32_t sweep_spp[] = { 4, 16, 64, 256, 1024 };
#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

struct run {
	zp_scene sc;
	uint32_t spp, reps;
	uint64_t seed;
	int timing;
	double *ref, *mean2, *sigma, *est, *err, *img, *pts;
	void *scratch;
	size_t scratch_bytes;
};

struct result {
	int ran;          /* 0: the row could not run; why[] says why */
	char why[200];
	err_stats st;
	double es, es_lo, es_hi;  /* RMS of error/sigma: all, r < R, r >= R */
	double ns_gen, ns_pix, gen_ratio, pix_ratio;
	uint64_t retries;
	const double *table;      /* TECH_TABLE: the optimized pattern */
	struct qrt_optimized_info info;
	double *kept_err;         /* --freq: this row's error image */
};

/* The row's sampler, or a reason it has none at this spp. */
static int make_sampler(struct run *R, const table_row *row, uint32_t spp, pixel_sampler *S,
			struct result *res)
{
	int r;
	res->table = NULL;
	if (row->tech.kind == TECH_TABLE) {
		r = qrt_optimized_pattern(spp, &res->table, &res->info);
		if (r != 0) {
			snprintf(res->why, sizeof res->why,
				 "no optimized table of %u points ships (qrt_optimized_pattern: %s)",
				 spp, qrt_strerror(r));
			return r;
		}
	}
	r = pixel_sampler_init(S, &row->tech, R->sc.dims, spp, R->seed, res->table, R->scratch,
			       R->scratch_bytes);
	if (r != 0)
		snprintf(res->why, sizeof res->why, "cannot be made for %u samples per pixel (%s)",
			 spp, qrt_strerror(r));
	return r;
}

/* Renders once for the errors; a technique that cannot reach the count says
 * so in its row (res->why) and the caller goes on with the next. */
static int render_row(struct run *R, const table_row *row, uint32_t spp, pixel_sampler *S,
		      struct result *res)
{
	int r = render_zoneplate(&R->sc, S, R->pts, R->est);
	(void)row;
	res->retries = S->poisson_retries;
	if (r == QRT_ETIMEDOUT)
		snprintf(res->why, sizeof res->why,
			 "cannot reach %u points: dart throwing at radius %.2f of the packing "
			 "distance stopped short in all %d tries for a pixel",
			 spp, PIXEL_POISSON_FRACTION, PIXEL_POISSON_TRIES);
	else if (r != 0)
		snprintf(res->why, sizeof res->why, "failed: %s", qrt_strerror(r));
	return r;
}

static void run_row(struct run *R, const table_row *row, pixel_sampler *S0, struct result *res)
{
	const zp_scene *sc = &R->sc;
	pixel_sampler S;
	size_t npix = (size_t)sc->w * sc->h, k;
	double t0, once, se_s = 0.0, lo = 0.0, hi = 0.0, sink = 0.0;
	size_t nlo = 0, nhi = 0;
	unsigned reps = R->reps;
	int r;
	memset(res, 0, sizeof *res);
	if (make_sampler(R, row, R->spp, &S, res) != 0)
		return;
	t0 = report_now_ns();
	if (render_row(R, row, R->spp, &S, res) != 0)
		return;
	once = report_now_ns() - t0;
	measure_error(R->est, R->ref, sc->w, sc->h, R->err, &res->st);
	for (k = 0; k < npix; k++) {
		double es = R->err[k] / R->sigma[k];
		double cx = sc->x0 + ((double)(k % sc->w) + 0.5) * sc->pix;
		double cy = sc->y0 + ((double)(k / sc->w) + 0.5) * sc->pix;
		se_s += es * es;
		if (cx * cx + cy * cy < sc->R * sc->R)
			lo += es * es, nlo++;
		else
			hi += es * es, nhi++;
		R->img[k] = es;
	}
	res->es = sqrt(se_s / npix);
	res->es_lo = nlo ? sqrt(lo / nlo) : 0.0;
	res->es_hi = nhi ? sqrt(hi / nhi) : 0.0;
	res->ran = 1;
	res->ns_gen = res->ns_pix = res->gen_ratio = res->pix_ratio = NAN;
	if (!R->timing)
		return;
	/* timing runs, each paired with one of random sampling (S0) so the
	 * ratio compares like with like under a changing load; techniques
	 * slower than 0.3 s a render get 2 pairs, over 2 s 1 */
	if (once > 0.3e9 && reps > 2)
		reps = 2;
	if (once > 2e9)
		reps = 1;
	{
		double nb_render, ns_render, nb_gen, ns_gen;
		r = 0;
		REPORT_PAIRED_NS(reps, r |= render_zoneplate(sc, S0, R->pts, R->est),
				 r |= render_zoneplate(sc, &S, R->pts, R->est), nb_render, ns_render);
		REPORT_PAIRED_NS(reps, r |= render_samples_only(S0, sc->w, sc->h, R->pts, &sink),
				 r |= render_samples_only(&S, sc->w, sc->h, R->pts, &sink), nb_gen,
				 ns_gen);
		timing_sink += sink;
		if (r != 0)
			return;
		res->ns_gen = ns_gen / ((double)npix * R->spp);
		res->gen_ratio = ns_gen / nb_gen;
		res->ns_pix = ns_render / npix;
		res->pix_ratio = ns_render / nb_render;
	}
	/* the estimate of this technique again (the timing renders of S0 ran
	 * after it); renders are deterministic */
	render_zoneplate(sc, &S, R->pts, R->est);
}

/* RMS error against spp for the sweep rows; data for make plots. */
static int sweep(struct run *R, const char *path)
{
	FILE *f = fopen(path, "w");
	size_t t, q;
	if (!f) {
		fprintf(stderr, "zoneplate: cannot write %s\n", path);
		return 1;
	}
	printf("\nRMS error against samples per pixel (%ux%u, one render each, time per "
	       "pixel of that render):\n%-18s", R->sc.w, R->sc.h, "technique");
	for (q = 0; q < N_OF(sweep_spp); q++)
		printf(" %9u", sweep_spp[q]);
	printf("   slope\n");
	fprintf(f, "# zoneplate --size %u --nyq %g --seed %llu --sweep: blocks of spp, RMS "
		   "error, ns per pixel\n", R->sc.w, R->sc.nyq, (unsigned long long)R->seed);
	for (t = 0; t < N_OF(sweep_rows); t++) {
		const table_row *row = table_find(zp_rows, zp_nrows, sweep_rows[t]);
		double x[N_OF(sweep_spp)], y[N_OF(sweep_spp)], ns[N_OF(sweep_spp)], slope;
		char notes[600] = "";
		if (!row)
			continue;
		for (q = 0; q < N_OF(sweep_spp); q++) {
			pixel_sampler S;
			struct result res;
			double t0;
			x[q] = sweep_spp[q];
			y[q] = ns[q] = NAN;
			memset(&res, 0, sizeof res);
			if (make_sampler(R, row, sweep_spp[q], &S, &res) == 0) {
				t0 = report_now_ns();
				if (render_row(R, row, sweep_spp[q], &S, &res) == 0) {
					ns[q] = (report_now_ns() - t0) / ((double)R->sc.w * R->sc.h);
					measure_error(R->est, R->ref, R->sc.w, R->sc.h, NULL, &res.st);
					y[q] = res.st.rms;
					continue;
				}
			}
			snprintf(notes + strlen(notes), sizeof notes - strlen(notes),
				 "\n    %u spp: %s", sweep_spp[q], res.why);
		}
		slope = measure_loglog_slope(x, y, N_OF(sweep_spp));
		printf("%-18s", row->tech.name);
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
		fprintf(stderr, "zoneplate: cannot write %s\n", path);
		return 1;
	}
	return 0;
}

static int usage(void)
{
	fprintf(stderr,
		"usage: zoneplate [--size N] [--nyq K] [--spp N] [--seed S] [--reps R]\n"
		"                 [--out DIR] [--no-images] [--no-timing] [--rows A,B,...]\n"
		"                 [--freq FILE] [--sweep FILE] [--points ROW]\n"
		"  --points ROW prints the samples ROW puts in pixel (0, 0) at --spp and\n"
		"  --seed, one 'x y' line each, and exits (the pattern plots).\n");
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
	uint32_t size = 256, seed32 = 1, px, py;
	double nyq = 1.0, base_rms = 0.0;
	pixel_sampler S0;
	int images = 1, i, status = 0;
	size_t npix, t, k;
	const char *outdir = "build/experiments", *rows = NULL, *freq_path = NULL,
		   *sweep_path = NULL, *points = NULL;
	struct result *res;
	zp_check chk;
	char path[1200];

	tool_begin("zoneplate"); /* a write error on stdout: one line, exit 1 */
	memset(&R, 0, sizeof R);
	R.spp = 16;
	R.reps = 5;
	R.timing = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		int bad = 0;
		if (!strcmp(a, "--size")) bad = report_parse_u32(a, v, 1, 4096, &size), i++;
		else if (!strcmp(a, "--nyq")) bad = report_parse_double(a, v, 0.01, 64.0, &nyq), i++;
		else if (!strcmp(a, "--spp")) bad = report_parse_u32(a, v, 1, PIXEL_MAX_SPP, &R.spp), i++;
		else if (!strcmp(a, "--seed")) bad = report_parse_u32(a, v, 0, UINT32_MAX, &seed32), i++;
		else if (!strcmp(a, "--reps")) bad = report_parse_u32(a, v, 1, 100, &R.reps), i++;
		else if (!strcmp(a, "--out") && v) outdir = v, i++;
		else if (!strcmp(a, "--rows") && v) rows = v, i++;
		else if (!strcmp(a, "--freq") && v) freq_path = v, i++;
		else if (!strcmp(a, "--sweep") && v) sweep_path = v, i++;
		else if (!strcmp(a, "--points") && v) points = v, i++;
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
				fprintf(stderr, "zoneplate: --rows: empty or overlong name\n");
				return 2;
			}
			memcpy(name, rows + t, n);
			name[n] = '\0';
			if (!table_find(zp_rows, zp_nrows, name)) {
				fprintf(stderr, "zoneplate: --rows: no row '%s'\n", name);
				return 2;
			}
			t += n + 1;
		}
	R.seed = seed32;
	if (points) {
		const table_row *row = table_find(zp_rows, zp_nrows, points);
		struct result pr;
		pixel_sampler S;
		double *xy = malloc((size_t)R.spp * 2 * sizeof *xy);
		uint32_t s;
		int r;
		if (!row) {
			fprintf(stderr, "zoneplate: --points: no row '%s'\n", points);
			return 2;
		}
		R.sc.dims = ZP_DIMS;
		R.scratch_bytes = pixel_sampler_scratch_size(&row->tech, R.spp);
		R.scratch = malloc(R.scratch_bytes ? R.scratch_bytes : 1);
		if (!xy || !R.scratch) {
			fprintf(stderr, "zoneplate: out of memory\n");
			return 1;
		}
		memset(&pr, 0, sizeof pr);
		if (make_sampler(&R, row, R.spp, &S, &pr) != 0) {
			fprintf(stderr, "zoneplate: %s %s\n", points, pr.why);
			return 1;
		}
		r = pixel_sampler_fill(&S, 0, 0, xy);
		if (r != 0) {
			fprintf(stderr, "zoneplate: %s: %s\n", points, qrt_strerror(r));
			return 1;
		}
		for (s = 0; s < R.spp; s++)
			printf("%.17g %.17g\n", xy[2 * s], xy[2 * s + 1]);
		free(xy);
		free(R.scratch);
		return 0;
	}
	if (zp_scene_init(&R.sc, size, size, nyq) != 0) {
		fprintf(stderr, "zoneplate: bad scene size\n");
		return 2;
	}
	npix = (size_t)size * size;
	R.ref = malloc(npix * sizeof *R.ref);
	R.mean2 = malloc(npix * sizeof *R.mean2);
	R.sigma = malloc(npix * sizeof *R.sigma);
	R.est = malloc(npix * sizeof *R.est);
	R.err = malloc(npix * sizeof *R.err);
	R.img = malloc(npix * sizeof *R.img);
	R.pts = malloc((size_t)PIXEL_MAX_SPP * PIXEL_MAX_DIMS * sizeof *R.pts);
	res = calloc(zp_nrows, sizeof *res);
	for (t = 0; t < zp_nrows; t++) {
		uint32_t spps[N_OF(sweep_spp) + 1];
		size_t q;
		memcpy(spps, sweep_spp, sizeof sweep_spp);
		spps[N_OF(sweep_spp)] = R.spp;
		for (q = 0; q <= N_OF(sweep_spp); q++) {
			size_t b = pixel_sampler_scratch_size(&zp_rows[t].tech, spps[q]);
			if (b > R.scratch_bytes)
				R.scratch_bytes = b;
		}
	}
	R.scratch = malloc(R.scratch_bytes ? R.scratch_bytes : 1);
	if (!R.ref || !R.mean2 || !R.sigma || !R.est || !R.err || !R.img || !R.pts || !res ||
	    !R.scratch) {
		fprintf(stderr, "zoneplate: out of memory\n");
		return 1;
	}
	if (images && report_mkdir_p(outdir) != 0)
		return 1;

	/* The reference: the Fresnel product on every pixel, checked against
	 * composite Gauss-Legendre; no table when the two disagree. */
	if (zp_reference_image(&R.sc, R.ref, R.mean2, ZP_CHECK_BUDGET, &chk) != 0) {
		fprintf(stderr, "zoneplate: the pixel references disagree by %.2e at this scale "
				"(GL16 on %ux%u squares against the Fresnel product, %zu pixels): "
				"no reference, no table\n",
			fmax(chk.d_mean, chk.d_mean2), chk.sub, chk.sub, chk.checked);
		return 1;
	}
	for (k = 0; k < npix; k++) {
		zp_moments m;
		m.mean = R.ref[k];
		m.mean2 = R.mean2[k];
		R.sigma[k] = zp_sigma(m, R.spp);
		if (!(R.sigma[k] > 0.0)) {
			fprintf(stderr, "zoneplate: pixel %zu has sigma 0\n", k);
			return 1;
		}
	}

	printf("zone plate sin(x^2+y^2): %ux%u pixels over [-%.4f, %.4f]^2, pixel %.6f;\n"
	       "frequency %.2f x Nyquist at the edge midpoints, %.2f x in the corners\n",
	       size, size, R.sc.R, R.sc.R, R.sc.pix, nyq, nyq * sqrt(2.0));
	{
		size_t nfar = 0;
		for (py = 0; py < size; py++)
			for (px = 0; px < size; px++)
				nfar += zp_local_freq(&R.sc, px, py) >= nyq;
		printf("%.1f%% of pixels have r >= R (local frequency >= %.2f x Nyquist)\n",
		       100.0 * nfar / npix, nyq);
	}
	printf("sampled dimensions: %u (pixel x, pixel y; no time/lens/light)\n", R.sc.dims);
	printf("%u samples per pixel, seed %u; ", R.spp, seed32);
	if (R.timing)
		printf("timing: best of %u runs, each paired with random sampling\n", R.reps);
	else
		printf("no timing\n");
	printf("reference: the Fresnel product per pixel; checked on %zu pixels against GL%u on "
	       "%ux%u squares per pixel: max |GL - Fresnel| = %.2e (mean), %.2e (mean of f^2)\n",
	       chk.checked, ZP_CHECK_GL, chk.sub, chk.sub, chk.d_mean, chk.d_mean2);
	printf("blur k: RMS of the k x k block means of the error (uncorrelated errors give "
	       "RMS/k); lf8 = (8 blur8 / RMS)^2, 1 for uncorrelated errors\n\n");
	if (images) {
		snprintf(path, sizeof path, "%s/zoneplate_ref.pgm", outdir);
		if (report_write_pgm(path, R.ref, size, size, -1.0, 1.0) != 0)
			return 1;
	}

	if (pixel_sampler_init(&S0, &zp_rows[0].tech, R.sc.dims, R.spp, R.seed, NULL, NULL, 0) !=
	    0)
		return 1;
	printf("%-18s %7s %6s %7s %6s %6s %6s | %7s %7s %7s %5s | %6s %6s | %8s %6s %8s %6s\n",
	       "pattern", "RMSerr", "maxerr", "RMSe/sg", "r<R", "r>=R", "/rand", "blur2", "blur4",
	       "blur8", "lf8", "talk", "/rand", "gen_ns/s", "/rand", "ns/pixel", "/rand");
	for (t = 0; t < zp_nrows; t++) {
		const table_row *row = &zp_rows[t];
		struct result *q = &res[t];
		if (!row_selected(rows, row->tech.name))
			continue;
		run_row(&R, row, &S0, q);
		if (!q->ran) {
			printf("%-18s %s\n", row->tech.name, q->why);
			continue;
		}
		if (row->tech.kind == TECH_TABLE)
			printf("  (%s: qrt_optimized_pattern(%u), edge discrepancy %.4f, star %.4f, "
			       "optimizer seed %llu)\n", row->tech.name, R.spp, q->info.edge,
			       q->info.star, (unsigned long long)q->info.seed);
		if (t == 0)
			base_rms = q->st.rms;
		printf("%-18s %7.4f %6.3f %7.4f %6.3f %6.3f %6.3f | %7.4f %7.4f %7.4f %5.2f | ",
		       row->tech.name, q->st.rms, q->st.max, q->es, q->es_lo, q->es_hi,
		       base_rms > 0 ? q->st.rms / base_rms : NAN, q->st.block[1], q->st.block[2],
		       q->st.block[3], measure_lowfreq(&q->st, 3));
		if (row->talk)
			printf("%6.3f %6.3f | ", row->talk_rms, row->talk_rms / zp_rows[0].talk_rms);
		else
			printf("%6s %6s | ", "-", "-");
		if (R.timing)
			printf("%8.2f %6.2f %8.1f %6.2f\n", q->ns_gen, q->gen_ratio, q->ns_pix,
			       q->pix_ratio);
		else
			printf("%8s %6s %8s %6s\n", "-", "-", "-", "-");
		if (q->retries)
			printf("  (%s: %llu dart-throwing run(s) stopped short of the count "
			       "and were rerun with a new seed)\n",
			       row->tech.name, (unsigned long long)q->retries);
		if (images) {
			snprintf(path, sizeof path, "%s/zoneplate_%s_err.pgm", outdir, row->tech.name);
			if (report_write_pgm(path, R.img, size, size, -2.0, 2.0) != 0)
				return 1;
			snprintf(path, sizeof path, "%s/zoneplate_%s.pgm", outdir, row->tech.name);
			if (report_write_pgm(path, R.est, size, size, -1.0, 1.0) != 0)
				return 1;
		}
		if (freq_path) {
			/* keep the error image for the frequency bins below */
			double *keep = malloc(npix * sizeof *keep);
			if (!keep) {
				fprintf(stderr, "zoneplate: out of memory\n");
				return 1;
			}
			memcpy(keep, R.err, npix * sizeof *keep);
			q->kept_err = keep;
		}
	}

	/* the talk's rows beside the randomized qrt rows */
	if (res[0].ran && zp_rows[0].talk) {
		printf("\nbeside the talk (slides 25, 34): the talk's rows against qrt's "
		       "randomized ones; variants below\n");
		report_beside_header("Random");
		for (t = 0; t < zp_nrows; t++)
			if (zp_rows[t].talk && zp_rows[t].beside && res[t].ran)
				report_beside_row(zp_rows[t].talk, zp_rows[t].talk_rms, zp_rows[0].talk_rms,
						  zp_rows[t].tech.name, res[t].st.rms, res[0].st.rms);
		for (t = 0; t < zp_nrows; t++)
			if (zp_rows[t].talk && !zp_rows[t].beside && res[t].ran)
				report_beside_row(zp_rows[t].talk, zp_rows[t].talk_rms, zp_rows[0].talk_rms,
						  zp_rows[t].tech.name, res[t].st.rms, res[0].st.rms);
		for (t = 0; t < zp_nrows; t++)
			if (zp_rows[t].talk && !res[t].ran && row_selected(rows, zp_rows[t].tech.name))
				printf("%-14s %8.4f          | %-20s %s\n", zp_rows[t].talk,
				       zp_rows[t].talk_rms, zp_rows[t].tech.name, res[t].why);
	}

	if (freq_path) {
		/* RMS error in bins of local frequency, 0.1 x Nyquist wide */
		FILE *f = fopen(freq_path, "w");
		size_t nb = (size_t)ceil(nyq * sqrt(2.0) / 0.1) + 1, b;
		double *se = calloc(nb * zp_nrows, sizeof *se);
		size_t *cnt = calloc(nb, sizeof *cnt);
		if (!f || !se || !cnt) {
			fprintf(stderr, "zoneplate: cannot write %s\n", freq_path);
			return 1;
		}
		for (k = 0; k < npix; k++) {
			b = (size_t)(zp_local_freq(&R.sc, (uint32_t)(k % size), (uint32_t)(k / size)) /
				     0.1);
			if (b >= nb)
				b = nb - 1;
			cnt[b]++;
			for (t = 0; t < zp_nrows; t++)
				if (res[t].kept_err)
					se[b * zp_nrows + t] += res[t].kept_err[k] * res[t].kept_err[k];
		}
		fprintf(f, "freq npix");
		for (t = 0; t < zp_nrows; t++)
			if (res[t].kept_err)
				fprintf(f, " %s", zp_rows[t].tech.name);
		fprintf(f, "\n");
		for (b = 0; b < nb; b++) {
			if (!cnt[b])
				continue;
			fprintf(f, "%.3f %zu", 0.1 * (b + 0.5), cnt[b]);
			for (t = 0; t < zp_nrows; t++)
				if (res[t].kept_err)
					fprintf(f, " %.6g", sqrt(se[b * zp_nrows + t] / cnt[b]));
			fprintf(f, "\n");
		}
		if (fclose(f) != 0) {
			fprintf(stderr, "zoneplate: cannot write %s\n", freq_path);
			return 1;
		}
		free(se);
		free(cnt);
	}

	if (R.timing && !rows) {
		/* what this scene saves by not sampling time: samplers made for
		 * the 2 dimensions it asks for against the same made for 3 */
		static const pixel_tech extra[] = {
			{ "jittered", TECH_SAMPLER, 0, RAND_FIXED, QRT_TECH_STRATIFIED, 0 },
			{ "qs-hilbert", TECH_SAMPLER, 0, RAND_FIXED, QRT_TECH_QS_HILBERT, 0 },
		};
		double sink = 0.0;
		size_t e;
		printf("\nan unneeded time dimension would cost (generation, ns/sample):\n");
		for (e = 0; e < N_OF(extra); e++) {
			pixel_sampler S2, S3;
			double ns2, ns3;
			int r = pixel_sampler_init(&S2, &extra[e], 2, R.spp, R.seed, NULL, NULL, 0);
			if (r != 0)
				continue; /* qs needs a power of 4 */
			r |= pixel_sampler_init(&S3, &extra[e], 3, R.spp, R.seed, NULL, NULL, 0);
			if (r != 0)
				return 1;
			REPORT_PAIRED_NS(R.reps, r |= render_samples_only(&S2, size, size, R.pts, &sink),
					 r |= render_samples_only(&S3, size, size, R.pts, &sink), ns2,
					 ns3);
			if (r != 0)
				return 1;
			printf("  %-11s x,y: %6.1f   x,y,t: %6.1f   (%.2fx)\n", extra[e].name,
			       ns2 / ((double)npix * R.spp), ns3 / ((double)npix * R.spp), ns3 / ns2);
		}
		timing_sink += sink;
	}
	if (sweep_path && sweep(&R, sweep_path) != 0)
		status = 1;
	for (t = 0; t < zp_nrows; t++)
		free(res[t].kept_err);
	free(res);
	free(R.ref);
	free(R.mean2);
	free(R.sigma);
	free(R.est);
	free(R.err);
	free(R.img);
	free(R.pts);
	free(R.scratch);
	return status;
}
