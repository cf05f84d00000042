/* SPDX-License-Identifier: MIT */
/* qrt index: print a spatial map i -> (j, k) for every cell. */
#include <stdio.h>
#include <string.h>

#include "qrt/spatial.h"
#include "cli.h"

static const char usage[] =
	"usage: qrt index MAP --bits m\n"
	"MAP: hilbert morton gray xor. Prints 'i j k' for every cell of the\n"
	"2^m x 2^m grid in index order (m = 0..16).\n";

int cli_map_from_name(const char *s)
{
	int m;
	for (m = 0; m < QRT_MAP_COUNT; m++)
		if (!strcmp(s, qrt_map_name(m)))
			return m;
	return -1;
}

int cmd_index(int argc, char **argv)
{
	uint32_t bits = 0;
	int have_bits = 0, map, i;
	uint64_t n, c;
	if (argc < 2)
		return cli_usage_error("index: which MAP? (hilbert, morton, gray, xor)");
	if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		fputs(usage, stdout);
		return CLI_OK;
	}
	if ((map = cli_map_from_name(argv[1])) < 0)
		return cli_usage_error("index: unknown map '%s' (hilbert, morton, gray, xor)", argv[1]);
	for (i = 2; i < argc; i++) {
		const char *a = argv[i], *v;
		if (cli_is_opt(a, "--bits")) {
			if (!(v = cli_optarg(argc, argv, &i, "--bits")))
				return CLI_USAGE;
			if (cli_parse_u32(v, &bits) || bits > 16)
				return cli_usage_error("--bits wants 0..16, got '%s'", v);
			have_bits = 1;
		} else {
			return cli_usage_error("index: unknown argument '%s'", a);
		}
	}
	if (!have_bits)
		return cli_usage_error("index: give --bits m");
	n = UINT64_C(1) << (2 * bits);
	for (c = 0; c < n; c++) {
		uint32_t j, k;
		if (qrt_map_cell(map, bits, c, &j, &k))
			return CLI_FAIL;
		if (printf("%llu %u %u\n", (unsigned long long)c, (unsigned)j, (unsigned)k) < 0)
			return tool_stdout_failed();
	}
	return fflush(stdout) ? tool_stdout_failed() : CLI_OK;
}
