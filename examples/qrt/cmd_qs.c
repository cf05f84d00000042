/* SPDX-License-Identifier: MIT */
/* qrt qs: print one pixel's quasi-spectral samples. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "cli.h"

int cli_map_from_name(const char *s);

static const char usage[] =
	"usage: qrt qs --map MAP --spp N --dims D --pixel X,Y [--seed S]\n"
	"              [--scramble none|permute|owen]\n"
	"Prints the N samples (N a power of 4) of pixel (X, Y), D values each:\n"
	"x, y in the pixel, then the radical inverses in bases 2, 3, 5, ...\n";

int cmd_qs(int argc, char **argv)
{
	int map = -1, scramble = QRT_SCRAMBLE_NONE, i, rc;
	uint32_t spp = 0, dims = 0, px = 0, py = 0, s;
	uint64_t seed = 0;
	int have_pixel = 0;
	qrt_qs q;
	double *out;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(a, "--map")) {
			if (!(v = cli_optarg(argc, argv, &i, "--map")))
				return CLI_USAGE;
			if ((map = cli_map_from_name(v)) < 0)
				return cli_usage_error("--map wants hilbert, morton, gray or xor, got '%s'", v);
		} else if (cli_is_opt(a, "--spp")) {
			if (!(v = cli_optarg(argc, argv, &i, "--spp")))
				return CLI_USAGE;
			if (cli_parse_u32(v, &spp) || spp == 0)
				return cli_usage_error("--spp wants a power of 4, got '%s'", v);
		} else if (cli_is_opt(a, "--dims")) {
			if (!(v = cli_optarg(argc, argv, &i, "--dims")))
				return CLI_USAGE;
			if (cli_parse_u32(v, &dims) || dims < 2 || dims > QRT_QS_MAX_DIMS)
				return cli_usage_error("--dims wants 2..%u, got '%s'", QRT_QS_MAX_DIMS, v);
		} else if (cli_is_opt(a, "--pixel")) {
			char buf[64], *comma;
			if (!(v = cli_optarg(argc, argv, &i, "--pixel")))
				return CLI_USAGE;
			if (strlen(v) >= sizeof buf || !(comma = strchr(strcpy(buf, v), ',')))
				return cli_usage_error("--pixel wants X,Y, got '%s'", v);
			*comma = '\0';
			if (cli_parse_u32(buf, &px) || cli_parse_u32(comma + 1, &py))
				return cli_usage_error("--pixel wants two 32-bit numbers X,Y, got '%s'", v);
			have_pixel = 1;
		} else if (cli_is_opt(a, "--seed")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed")))
				return CLI_USAGE;
			if (cli_parse_seed64(v, &seed))
				return cli_usage_error("--seed wants a 64-bit number, got '%s'", v);
		} else if (cli_is_opt(a, "--scramble")) {
			if (!(v = cli_optarg(argc, argv, &i, "--scramble")))
				return CLI_USAGE;
			if (!strcmp(v, "none"))
				scramble = QRT_SCRAMBLE_NONE;
			else if (!strcmp(v, "permute"))
				scramble = QRT_SCRAMBLE_PERMUTE;
			else if (!strcmp(v, "owen"))
				scramble = QRT_SCRAMBLE_OWEN;
			else
				return cli_usage_error("--scramble wants none, permute or owen, got '%s'", v);
		} else {
			return cli_usage_error("qs: unknown argument '%s' (try 'qrt qs --help')", a);
		}
	}
	if (map < 0 || !spp || !dims || !have_pixel)
		return cli_usage_error("qs: give --map, --spp, --dims and --pixel");
	if ((rc = qrt_qs_init(&q, map, spp, dims, scramble, seed)) != 0)
		return cli_usage_error("qs: --spp %u is not a power of 4 up to 4^15", spp);
	out = malloc(dims * sizeof *out);
	if (!out)
		return CLI_FAIL;
	for (s = 0; s < spp; s++) {
		uint32_t d;
		qrt_qs_point(&q, px, py, s, out);
		for (d = 0; d < dims; d++)
			if (printf(d + 1 < dims ? "%.17g " : "%.17g\n", out[d]) < 0) {
				free(out);
				return tool_stdout_failed();
			}
	}
	free(out);
	return fflush(stdout) ? tool_stdout_failed() : CLI_OK;
}
