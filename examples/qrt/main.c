/* SPDX-License-Identifier: MIT */
/* qrt: the command-line tool. Each subcommand lives in its own cmd_*.c. */
#include <stdio.h>
#include <string.h>

#include "qrt/qrt.h"
#include "cli.h"

int cmd_mwc(int argc, char **argv);
int cmd_entropy(int argc, char **argv);
int cmd_sample(int argc, char **argv);
int cmd_index(int argc, char **argv);
int cmd_qs(int argc, char **argv);
int cmd_sampler(int argc, char **argv);
int cmd_discrepancy(int argc, char **argv);
int cmd_optimize(int argc, char **argv);

static const struct cli_command commands[] = {
	{ "mwc", cmd_mwc, "multiply-with-carry outputs (decimal or --raw)" },
	{ "entropy", cmd_entropy, "hardware entropy sources: --list, --source NAME" },
	{ "sample", cmd_sample, "point sets and sequences (halton, sobol, poisson, ...)" },
	{ "index", cmd_index, "spatial maps i -> (j, k): hilbert, morton, gray, xor" },
	{ "qs", cmd_qs, "one pixel's quasi-spectral samples" },
	{ "sampler", cmd_sampler, "one pixel's samples from the renderer sampler (qrt/sampler.h)" },
	{ "discrepancy", cmd_discrepancy, "star, edge and L2 discrepancies of a point set" },
	{ "optimize", cmd_optimize, "discrepancy-optimized N-point pattern (Nelder-Mead)" },
};

#define NCOMMANDS (sizeof commands / sizeof commands[0])

static void help(FILE *f)
{
	size_t i;
	fprintf(f, "usage: qrt COMMAND [OPTIONS]\n"
		   "       qrt --help | --version\n\ncommands:\n");
	for (i = 0; i < NCOMMANDS; i++)
		fprintf(f, "  %-14s %s\n", commands[i].name, commands[i].summary);
	fprintf(f, "\n'qrt COMMAND --help' describes one command; see qrt(1).\n");
}

int main(int argc, char **argv)
{
	size_t i;
	tool_begin("qrt");
	if (argc < 2) {
		help(stderr);
		return CLI_USAGE;
	}
	if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		help(stdout);
		return CLI_OK;
	}
	if (!strcmp(argv[1], "--version")) {
		printf("qrt %s\n", qrt_version());
		return CLI_OK;
	}
	for (i = 0; i < NCOMMANDS; i++)
		if (!strcmp(argv[1], commands[i].name))
			return commands[i].run(argc - 1, argv + 1);
	return cli_usage_error("unknown command '%s' (try 'qrt --help')", argv[1]);
}
