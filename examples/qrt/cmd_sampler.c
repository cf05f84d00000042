/* SPDX-License-Identifier: MIT */
/* qrt sampler: one pixel's samples from the renderer sampler (qrt/sampler.h),
 * one line per sample, the plan's dimensions in plan order. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "cli.h"

static const char usage[] =
	"usage: qrt sampler TECHNIQUE --plan PLAN --pixel X Y -n SPP [--seed S]\n"
	"                  [--frame F] [--sample I] [--u32]\n"
	"Prints samples 0 .. SPP-1 (or only sample I) of pixel (X, Y), one line each:\n"
	"the values of the plan's dimensions in plan order (the pixel effect is the\n"
	"offset in the pixel, [0,1)^2), with %.17g, or as the 32-bit integers u of\n"
	"the values u / 2^32 with --u32. The plan is printed on stderr as 'plan: ...'.\n"
	"TECHNIQUE: independent stratified halton sobol pmj02 cmj qs-hilbert\n"
	"           qs-morton qs-gray qs-xor optimized\n"
	"PLAN: effects NAME:SIZE separated by spaces, e.g. \"pixel:2 time:1 lens:2\";\n"
	"      pixel, time, lens, lightK, bsdfK, rrK may omit the size.\n";

static const char *const techniques =
	"independent, stratified, halton, sobol, pmj02, cmj, qs-hilbert, qs-morton, qs-gray, "
	"qs-xor, optimized";

int cmd_sampler(int argc, char **argv)
{
	const char *plan_text = NULL;
	uint64_t spp = 0, seed = 0, only = 0;
	uint32_t px = 0, py = 0, frame = 0;
	int have_pixel = 0, have_only = 0, u32 = 0, t, i, rc;
	qrt_plan plan;
	qrt_sampler s;
	qrt_sampler_params prm;
	char text[QRT_PLAN_TEXT_MAX];
	size_t at = 0, bytes = 0;
	void *scratch = NULL;
	uint64_t k, first, last;
	if (argc < 2)
		return cli_usage_error("sampler: which TECHNIQUE? (try 'qrt sampler --help')");
	if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		fputs(usage, stdout);
		return CLI_OK;
	}
	if ((t = qrt_technique_from_name(argv[1])) < 0)
		return cli_usage_error("sampler: unknown technique '%s' (%s)", argv[1], techniques);
	for (i = 2; i < argc; i++) {
		const char *a = argv[i], *v;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(a, "--plan")) {
			if (!(plan_text = cli_optarg(argc, argv, &i, "--plan")))
				return CLI_USAGE;
		} else if (!strcmp(a, "--pixel")) {
			if (i + 2 >= argc || cli_parse_u32(argv[i + 1], &px) || cli_parse_u32(argv[i + 2], &py))
				return cli_usage_error("--pixel wants two 32-bit numbers X Y");
			i += 2;
			have_pixel = 1;
		} else if (cli_is_opt(a, "-n")) {
			if (!(v = cli_optarg(argc, argv, &i, "-n")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &spp) || spp == 0 || spp > QRT_SAMPLER_MAX_SPP)
				return cli_usage_error("-n wants samples per pixel 1..2^32, got '%s'", v);
		} else if (cli_is_opt(a, "--seed")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &seed))
				return cli_usage_error("--seed wants a 64-bit number, got '%s'", v);
		} else if (cli_is_opt(a, "--frame")) {
			if (!(v = cli_optarg(argc, argv, &i, "--frame")))
				return CLI_USAGE;
			if (cli_parse_u32(v, &frame))
				return cli_usage_error("--frame wants a 32-bit number, got '%s'", v);
		} else if (cli_is_opt(a, "--sample")) {
			if (!(v = cli_optarg(argc, argv, &i, "--sample")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &only) || only > 0xffffffffu)
				return cli_usage_error("--sample wants an index below 2^32, got '%s'", v);
			have_only = 1;
		} else if (!strcmp(a, "--u32")) {
			u32 = 1;
		} else {
			return cli_usage_error("sampler: unknown argument '%s' (try 'qrt sampler --help')", a);
		}
	}
	if (!plan_text || !have_pixel || !spp)
		return cli_usage_error("sampler: give --plan, --pixel X Y and -n SPP");
	if ((rc = qrt_plan_parse(&plan, plan_text, &at)) != 0)
		return cli_usage_error("sampler: --plan: bad effect at column %u of \"%s\" (%s)",
				       (unsigned)at + 1, plan_text,
				       rc == QRT_ENOSPC ? "more than 64 effects" :
				       "a name of [a-z0-9_], at most 15 characters, and size 1 or 2");
	if (qrt_plan_count(&plan) == 0)
		return cli_usage_error("sampler: --plan declares no effect");
	if ((rc = qrt_technique_check_spp(t, spp)) != 0)
		return cli_usage_error("sampler: %s cannot take -n %llu (%s)", argv[1],
				       (unsigned long long)spp,
				       t == QRT_TECH_PMJ02 ? "at most 65536" :
				       t == QRT_TECH_OPTIMIZED ? "4, 8, 16, 64 or 256" :
				       "a power of 4");
	if (have_only && only >= spp)
		return cli_usage_error("sampler: --sample %llu is not below -n %llu",
				       (unsigned long long)only, (unsigned long long)spp);
	memset(&prm, 0, sizeof prm);
	prm.technique = t;
	prm.spp = spp;
	prm.seed = seed;
	prm.frame = frame;
	if ((rc = qrt_sampler_scratch_size(&plan, &prm, &bytes)) != 0) {
		fprintf(stderr, "qrt: sampler: %s\n", qrt_strerror(rc));
		return CLI_FAIL;
	}
	if (bytes && !(scratch = malloc(bytes))) {
		fprintf(stderr, "qrt: sampler: no memory for %zu bytes of tables\n", bytes);
		return CLI_FAIL;
	}
	if ((rc = qrt_sampler_init(&s, &plan, &prm, scratch, bytes)) != 0) {
		fprintf(stderr, "qrt: sampler: %s\n", qrt_strerror(rc));
		free(scratch);
		return CLI_FAIL;
	}
	qrt_plan_format(&plan, text, sizeof text);
	fprintf(stderr, "plan: %s\n", text);
	first = have_only ? only : 0;
	last = have_only ? only : spp - 1;
	for (k = first; k <= last; k++) {
		qrt_sample st;
		unsigned r, n = qrt_plan_count(&plan), d = 0, dims = qrt_plan_dims(&plan);
		qrt_sampler_start(&s, &st, px, py, (uint32_t)k);
		for (r = 0; r < n; r++) {
			int e = qrt_plan_at(&plan, r), c, m;
			uint32_t u[2];
			m = qrt_sampler_get_u32(&st, e, u);
			for (c = 0; c < m; c++, d++) {
				int w = u32 ? printf("%lu", (unsigned long)u[c]) :
					      printf("%.17g", (double)u[c] * 0x1p-32);
				if (w < 0 || putchar(d + 1 < dims ? ' ' : '\n') == EOF) {
					free(scratch);
					return CLI_FAIL;
				}
			}
		}
	}
	free(scratch);
	return fflush(stdout) ? CLI_FAIL : CLI_OK;
}
