/* SPDX-License-Identifier: MIT */
/*
 * qrt-selftest: finds the entropy sources of this build, runs their
 * start-up health test, collects samples and runs the batteries (FIPS 140-2
 * as rngtest counts it, ent, the SP 800-90B estimators). --file assesses a
 * file's bytes instead. See qrt-selftest(1).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "qrt/qrt.h"
#include "assess.h"
#include "common/tool.h"
#include "selftest.h"

static void usage(FILE *f)
{
	fprintf(f,
		"usage: qrt-selftest [--source NAME]... [--samples N] [--seconds T]\n"
		"                    [--json] [--dump PATH] [--iid] [--quiet]\n"
		"       qrt-selftest --file PATH [--bits N] [--samples N] [--iid] [--json]\n"
		"                    [--ent | --ent-csv | --rngtest]\n"
		"       qrt-selftest --list | --help | --version\n"
		"\n"
		"  --source NAME  test only this source (repeatable; absent is then a failure)\n"
		"  --samples N    samples per source for the estimators (default %u, what\n"
		"                 SP 800-90B asks; fewer is marked short)\n"
		"  --seconds T    stop collecting a source after T seconds (default %g)\n"
		"  --json         machine-readable report on stdout (schema in qrt-selftest(1))\n"
		"  --file PATH    assess a file's bytes as ent and rngtest would, plus estimators\n"
		"  --bits N       with --file: the low N bits (1-8) of each byte are a sample, as\n"
		"                 for NIST's ea_non_iid (default 8)\n"
		"  --ent          with --file: print only ent's report, as ent prints it\n"
		"  --ent-csv      with --file: print only ent -t's CSV, as ent -t prints it\n"
		"  --rngtest      with --file: print only rngtest's counters, as rngtest prints them\n"
		"  --dump PATH    write the raw samples, one per byte (SP 800-90B tool format)\n"
		"  --iid          also run the SP 800-90B section 5 IID tests (informational)\n"
		"  --quiet        no table; the exit status says it all\n"
		"  --list         list the sources this build has and exit\n"
		"exit status: 0 all tested sources passed, 1 some failed, 2 usage error,\n"
		"             3 too little data to assess (--file shorter than one FIPS block)\n",
		SELFTEST_DEFAULT_SAMPLES, SELFTEST_DEFAULT_SECONDS);
}

static int usage_error(const char *msg, const char *arg)
{
	/* one line, as every tool's usage error (the hint on it, as qrt's) */
	fprintf(stderr, "qrt-selftest: %s%s%s (try 'qrt-selftest --help')\n", msg, arg ? " " : "",
		arg ? arg : "");
	return 2;
}

static int parse_size(const char *s, size_t *out)
{
	uint64_t v;
	if (tool_parse_u64(s, TOOL_DEC, &v) || v == 0 || v > (uint64_t)SIZE_MAX / 16)
		return -1;
	*out = (size_t)v;
	return 0;
}

static int parse_seconds(const char *s, double *out)
{
	double v;
	if (tool_parse_double(s, &v) || !(v > 0.0) || v > 86400.0)
		return -1;
	*out = v;
	return 0;
}

/* "--opt VALUE" or "--opt=VALUE" */
static const char *optval(int argc, char **argv, int *i, const char *opt)
{
	size_t l = strlen(opt);
	if (strncmp(argv[*i], opt, l))
		return NULL;
	if (argv[*i][l] == '=')
		return argv[*i] + l + 1;
	if (argv[*i][l] == 0 && *i + 1 < argc)
		return argv[++*i];
	return NULL;
}

static int is_opt(const char *a, const char *opt)
{
	size_t l = strlen(opt);
	return !strncmp(a, opt, l) && (a[l] == 0 || a[l] == '=');
}

int main(int argc, char **argv)
{
	struct selftest_opts o;
	int i;

	tool_begin("qrt-selftest");
	memset(&o, 0, sizeof o);
	o.samples = SELFTEST_DEFAULT_SAMPLES;
	o.seconds = SELFTEST_DEFAULT_SECONDS;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			usage(stdout);
			return 0;
		} else if (!strcmp(a, "--version")) {
			printf("qrt-selftest %s\n", qrt_version());
			return 0;
		} else if (!strcmp(a, "--json")) {
			o.json = 1;
		} else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
			o.quiet = 1;
		} else if (!strcmp(a, "--ent")) {
			o.ent_only = 1;
		} else if (!strcmp(a, "--ent-csv")) {
			o.ent_only = 2;
		} else if (!strcmp(a, "--rngtest")) {
			o.rngtest_only = 1;
		} else if (!strcmp(a, "--iid")) {
			o.iid = 1;
		} else if (!strcmp(a, "--list")) {
			o.list = 1;
		} else if (is_opt(a, "--source")) {
			if (!(v = optval(argc, argv, &i, "--source")) || !*v)
				return usage_error("--source needs a name", NULL);
			if (o.nsources >= SELFTEST_MAX_SOURCES)
				return usage_error("too many --source options", NULL);
			o.sources[o.nsources++] = v;
		} else if (is_opt(a, "--samples")) {
			if (parse_size(optval(argc, argv, &i, "--samples"), &o.samples))
				return usage_error("--samples needs a positive integer", NULL);
		} else if (is_opt(a, "--bits")) {
			size_t nb;
			if (parse_size(optval(argc, argv, &i, "--bits"), &nb) || nb > 8)
				return usage_error("--bits needs a width from 1 to 8", NULL);
			o.bits = (unsigned)nb;
		} else if (is_opt(a, "--seconds")) {
			if (parse_seconds(optval(argc, argv, &i, "--seconds"), &o.seconds))
				return usage_error("--seconds needs a positive number (at most 86400)", NULL);
		} else if (is_opt(a, "--file")) {
			if (!(v = optval(argc, argv, &i, "--file")) || !*v)
				return usage_error("--file needs a path", NULL);
			o.file = v;
		} else if (is_opt(a, "--dump")) {
			if (!(v = optval(argc, argv, &i, "--dump")) || !*v)
				return usage_error("--dump needs a path", NULL);
			o.dump = v;
		} else {
			return usage_error("unknown argument", a);
		}
	}
	if (o.ent_only && o.rngtest_only)
		return usage_error("--ent and --rngtest exclude each other", NULL);
	if ((o.ent_only || o.rngtest_only) && !o.file)
		return usage_error("--ent and --rngtest need --file", NULL);
	if (o.file && (o.nsources || o.dump || o.list))
		return usage_error("--file excludes --source, --dump and --list", NULL);
	if (o.bits && !o.file)
		return usage_error("--bits needs --file (a source's width is its own)", NULL);
	if (o.json && (o.ent_only || o.rngtest_only))
		return usage_error("--json excludes --ent and --rngtest", NULL);
	o.progress = !o.quiet && !o.json && isatty(2);

	if (o.file)
		return selftest_file(&o);
	return selftest_sources(&o);
}
