/* SPDX-License-Identifier: MIT */
/*
 * qrt-trace: a distribution ray tracer on qrt's renderer sampler.
 *
 *   qrt-trace SCENE [--size WxH] [--spp N] [--sampler TECHNIQUE]
 *             [--plan scene|all] [-j N] [-o FILE.png|FILE.pfm] [--seed S]
 *             [--ref REF.pfm] [--se FILE.pfm] [--stats]
 *   qrt-trace --list | --help
 *
 * SCENE is a built-in name (aa, soft, dof, motion, glossy, all) or a scene
 * file. On stderr: the plan ("plan: pixel:2 ..."), a progress bar when
 * stderr is a terminal; with --stats "time: ...", "draws: ..." and "se: ..." lines, with
 * --ref an "rms: ..." line.
 * Exit 0; 1 when rendering or writing fails; 2 for bad arguments or a bad
 * scene (one line on stderr). See docs/tracer.md.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "image.h"
#include "trace.h"

#define EXIT_BAD 2
#define MAX_SCENE_BYTES (64L << 20)

static int usage_error(const char *fmt, const char *a, const char *b)
{
	fprintf(stderr, "qrt-trace: ");
	fprintf(stderr, fmt, a, b);
	fputc('\n', stderr);
	return EXIT_BAD;
}

static void help(FILE *f)
{
	size_t i;
	fprintf(f,
		"usage: qrt-trace SCENE [--size WxH] [--spp N] [--sampler TECHNIQUE]\n"
		"                 [--plan scene|all] [-j N] [-o FILE.png|FILE.pfm] [--seed S]\n"
		"                 [--ref REF.pfm] [--se FILE.pfm] [--stats]\n"
		"       qrt-trace --list | --help\n\n"
		"SCENE: a built-in scene or a scene file (docs/tracer.md). Built-in:");
	for (i = 0; i < trace_nbuiltins; i++)
		fprintf(f, " %s", trace_builtins[i].name);
	fprintf(f, "\nTECHNIQUE:");
	for (i = 0; i < QRT_TECH_COUNT; i++)
		fprintf(f, " %s", qrt_technique_name((int)i));
	fprintf(f, "\n\n"
		   "  --size WxH     image size (default: the scene's 'size', else 128x128)\n"
		   "  --spp N        samples per pixel (default 16)\n"
		   "  --sampler T    sampling technique (default sobol)\n"
		   "  --plan P       scene: only the effects the scene needs (default);\n"
		   "                 all: every effect declared and drawn\n"
		   "  -j N           threads (default 1); the image is the same for every N\n"
		   "  -o FILE        write the image: FILE.pfm as linear float PFM, any other\n"
		   "                 name as 8-bit sRGB PNG\n"
		   "  --seed S       the sampler's seed (default 1)\n"
		   "  --ref REF.pfm  print the RMS difference from REF (\"rms: ...\")\n"
		   "  --se FILE.pfm  write each pixel's standard error (needs spp >= 2)\n"
		   "  --stats        print the render time (\"time: ...\"), the sampler dimensions\n"
		   "                 drawn per sample (\"draws: ...\") and the RMS standard\n"
		   "                 error of the pixels (\"se: ...\")\n");
}

static int parse_uint(const char *s, unsigned long long max, unsigned long long *out)
{
	char *end;
	unsigned long long v;
	if (!s || !*s || *s == '-' || *s == '+' || *s == ' ')
		return -1;
	errno = 0;
	v = strtoull(s, &end, 10);
	if (errno || *end || end == s || v > max)
		return -1;
	*out = v;
	return 0;
}

/* "--opt VALUE" or "--opt=VALUE" (and "-j N", "-jN"); NULL if argv[*i] is
 * not opt; *missing set when the value is absent. */
static const char *optval(int argc, char **argv, int *i, const char *opt, int *missing)
{
	size_t n = strlen(opt);
	const char *a = argv[*i];
	if (strncmp(a, opt, n) != 0)
		return NULL;
	if (a[n] == '=' || (a[n] && opt[1] != '-'))
		return a + n + (a[n] == '=');
	if (a[n])
		return NULL;
	if (*i + 1 >= argc) {
		*missing = 1;
		return NULL;
	}
	return argv[++*i];
}

static int ends_with(const char *s, const char *suf)
{
	size_t n = strlen(s), m = strlen(suf);
	return n >= m && !strcmp(s + n - m, suf);
}

static char *read_file(const char *path, size_t *len, char *err, size_t errlen)
{
	FILE *f = fopen(path, "rb");
	char *buf = NULL;
	size_t n = 0, cap = 0;
	if (!f) {
		snprintf(err, errlen, "%s: no such built-in scene, and cannot open it as a file: %s",
			 path, strerror(errno));
		return NULL;
	}
	for (;;) {
		size_t k;
		if (n == cap) {
			char *q;
			if (cap >= (size_t)MAX_SCENE_BYTES) {
				snprintf(err, errlen, "%s: larger than %ld bytes", path, MAX_SCENE_BYTES);
				goto fail;
			}
			cap = cap ? cap * 2 : 65536;
			q = realloc(buf, cap + 1);
			if (!q) {
				snprintf(err, errlen, "%s: out of memory", path);
				goto fail;
			}
			buf = q;
		}
		k = fread(buf + n, 1, cap - n, f);
		n += k;
		if (k == 0)
			break;
	}
	if (ferror(f)) {
		snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
		goto fail;
	}
	fclose(f);
	*len = n;
	return buf;
fail:
	free(buf);
	fclose(f);
	return NULL;
}

static double now_wall(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
	const char *scene_arg = NULL, *out = NULL, *technique = "sobol", *ref = NULL,
		   *se_out = NULL;
	unsigned long long spp = 16, threads = 1, seed = 1, w = 0, h = 0;
	int all = 0, i, rc = 0, tech, stats = 0;
	char err[512], plan_text[QRT_PLAN_TEXT_MAX];
	trace_scene sc;
	trace_plan pl;
	trace_render R;
	char *text;
	size_t len = 0;
	float *refimg = NULL;
	double t0, t1, c0, c1;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v;
		int missing = 0;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			help(stdout);
			return 0;
		}
		if (!strcmp(a, "--list")) {
			size_t k;
			printf("scenes:");
			for (k = 0; k < trace_nbuiltins; k++)
				printf(" %s", trace_builtins[k].name);
			printf("\ntechniques:");
			for (k = 0; k < QRT_TECH_COUNT; k++)
				printf(" %s", qrt_technique_name((int)k));
			printf("\n");
			return fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
		}
		if (!strcmp(a, "--stats")) {
			stats = 1;
		} else if ((v = optval(argc, argv, &i, "--size", &missing))) {
			char *x = strchr(v, 'x');
			char wb[32];
			if (!x || (size_t)(x - v) >= sizeof wb)
				return usage_error("--size '%s': want WIDTHxHEIGHT%s", v, "");
			memcpy(wb, v, (size_t)(x - v));
			wb[x - v] = 0;
			if (parse_uint(wb, TRACE_MAX_SIZE, &w) || parse_uint(x + 1, TRACE_MAX_SIZE, &h) ||
			    w == 0 || h == 0 || w * h > (unsigned long long)TRACE_MAX_PIXELS)
				return usage_error("--size '%s': want WIDTHxHEIGHT, each 1..16384, "
						   "at most 2^26 pixels%s", v, "");
		} else if ((v = optval(argc, argv, &i, "--spp", &missing))) {
			if (parse_uint(v, 1u << 24, &spp) || spp == 0)
				return usage_error("--spp '%s': want 1..16777216%s", v, "");
		} else if ((v = optval(argc, argv, &i, "--sampler", &missing))) {
			technique = v;
		} else if ((v = optval(argc, argv, &i, "--plan", &missing))) {
			if (!strcmp(v, "scene"))
				all = 0;
			else if (!strcmp(v, "all"))
				all = 1;
			else
				return usage_error("--plan '%s': want scene or all%s", v, "");
		} else if ((v = optval(argc, argv, &i, "-j", &missing))) {
			if (parse_uint(v, 256, &threads) || threads == 0)
				return usage_error("-j '%s': want 1..256 threads%s", v, "");
		} else if ((v = optval(argc, argv, &i, "-o", &missing))) {
			if (!*v)
				return usage_error("-o needs a file name%s%s", "", "");
			out = v;
		} else if ((v = optval(argc, argv, &i, "--seed", &missing))) {
			if (parse_uint(v, ~0ULL, &seed))
				return usage_error("--seed '%s': want a whole number%s", v, "");
		} else if ((v = optval(argc, argv, &i, "--ref", &missing))) {
			ref = v;
		} else if ((v = optval(argc, argv, &i, "--se", &missing))) {
			if (!ends_with(v, ".pfm"))
				return usage_error("--se '%s': the name must end in .pfm%s", v, "");
			se_out = v;
		} else if (missing) {
			return usage_error("%s needs a value%s", a, "");
		} else if (a[0] == '-' && a[1]) {
			return usage_error("unknown option '%s' (try --help)%s", a, "");
		} else if (scene_arg) {
			return usage_error("one scene only ('%s', then '%s')", scene_arg, a);
		} else {
			scene_arg = a;
		}
		if (missing)
			return usage_error("%s needs a value%s", a, "");
	}
	if (!scene_arg)
		return usage_error("no scene (a built-in name or a file; try --help)%s%s", "", "");
	if (se_out && spp < 2)
		return usage_error("--se needs --spp 2 or more%s%s", "", "");
	if ((tech = qrt_technique_from_name(technique)) < 0)
		return usage_error("unknown technique '%s' (qrt-trace --list names them)%s",
				   technique, "");
	if (qrt_technique_check_spp(tech, spp) != 0) {
		char sb[32];
		snprintf(sb, sizeof sb, "%llu", spp);
		return usage_error("--spp %s is not a sample count %s can do (qs-*: a power of 4; "
				   "optimized: 4, 8, 16, 64, 256; pmj02: at most 65536)", sb,
				   technique);
	}

	text = trace_builtin_text(scene_arg, &len);
	if (!text && !(text = read_file(scene_arg, &len, err, sizeof err))) {
		fprintf(stderr, "qrt-trace: %s\n", err);
		return EXIT_BAD;
	}
	if (trace_scene_parse(&sc, scene_arg, text, len, err, sizeof err) != 0) {
		free(text);
		fprintf(stderr, "qrt-trace: %s\n", err);
		return EXIT_BAD;
	}
	free(text);
	if ((i = trace_plan_build(&pl, &sc, all)) != 0) {
		fprintf(stderr, "qrt-trace: %s: the plan: %s\n", scene_arg, qrt_strerror(i));
		trace_scene_free(&sc);
		return EXIT_BAD;
	}
	fprintf(stderr, "plan: %s\n", trace_plan_describe(&pl, plan_text, sizeof plan_text));

	memset(&R, 0, sizeof R);
	R.sc = &sc;
	R.pl = &pl;
	R.width = w ? (int)w : sc.width;
	R.height = h ? (int)h : sc.height;
	R.spp = (uint32_t)spp;
	R.threads = (int)threads;
	R.technique = tech;
	R.seed = seed;
	R.progress = isatty(2);

	if (ref) {
		int rw, rh;
		if (trace_read_pfm(ref, &refimg, &rw, &rh, err, sizeof err) != 0) {
			fprintf(stderr, "qrt-trace: %s\n", err);
			rc = EXIT_BAD;
			goto done;
		}
		if (rw != R.width || rh != R.height) {
			fprintf(stderr, "qrt-trace: %s is %dx%d, the render %dx%d\n", ref, rw, rh,
				R.width, R.height);
			rc = EXIT_BAD;
			goto done;
		}
	}
	R.rgb = malloc((size_t)R.width * (size_t)R.height * 3 * sizeof(float));
	R.se = malloc((size_t)R.width * (size_t)R.height * 3 * sizeof(float));
	if (!R.rgb || !R.se) {
		fprintf(stderr, "qrt-trace: out of memory for a %dx%d image\n", R.width, R.height);
		rc = 1;
		goto done;
	}
	t0 = now_wall();
	c0 = (double)clock() / CLOCKS_PER_SEC;
	if (trace_render_run(&R, err, sizeof err) != 0) {
		fprintf(stderr, "qrt-trace: %s\n", err);
		rc = 1;
		goto done;
	}
	c1 = (double)clock() / CLOCKS_PER_SEC;
	t1 = now_wall();
	{
		double px = (double)R.width * R.height, sesum = 0;
		size_t k, n = (size_t)R.width * (size_t)R.height * 3;
		for (k = 0; k < n; k++)
			sesum += (double)R.se[k] * R.se[k];
		if (stats)
			fprintf(stderr,
			"time: %s %dx%d spp %u %s plan %s -j %d: cpu %.6f s, wall %.6f s, "
			"cpu %.1f ns/pixel, %.2f ns/sample\n",
			scene_arg, R.width, R.height, R.spp, technique, all ? "all" : "scene",
			R.threads, c1 - c0, t1 - t0, 1e9 * (c1 - c0) / px,
			1e9 * (c1 - c0) / (px * R.spp));
		if (stats)
			fprintf(stderr, "draws: %.4f sampler dimensions per sample\n",
				(double)R.draws / (px * R.spp));
		if (stats && R.spp >= 2)
			fprintf(stderr, "se: %.6g (RMS of the pixels' standard errors)\n",
				sqrt(sesum / (double)n));
		if (refimg) {
			double s = 0;
			for (k = 0; k < n; k++) {
				double d = (double)R.rgb[k] - refimg[k];
				s += d * d;
			}
			fprintf(stderr, "rms: %.6g\n", sqrt(s / (double)n));
		}
	}
	if (out) {
		int r = ends_with(out, ".pfm")
				? trace_write_pfm(out, R.rgb, R.width, R.height, err, sizeof err)
				: trace_write_png(out, R.rgb, R.width, R.height, err, sizeof err);
		if (r != 0) {
			fprintf(stderr, "qrt-trace: %s\n", err);
			rc = 1;
			goto done;
		}
	}
	if (se_out && trace_write_pfm(se_out, R.se, R.width, R.height, err, sizeof err) != 0) {
		fprintf(stderr, "qrt-trace: %s\n", err);
		rc = 1;
	}
done:
	free(R.rgb);
	free(R.se);
	free(refimg);
	trace_scene_free(&sc);
	return rc;
}
