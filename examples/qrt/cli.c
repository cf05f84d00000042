/* SPDX-License-Identifier: MIT */
/* Shared helpers for the qrt subcommands: see cli.h. */
#include "cli.h"

#include <stdarg.h>
#include <string.h>

int cli_usage_error(const char *fmt, ...)
{
	va_list ap;
	fputs("qrt: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	return CLI_USAGE;
}

int cli_parse_u64(const char *s, uint64_t *out)
{
	return tool_parse_u64(s, TOOL_DEC, out);
}

int cli_parse_u32(const char *s, uint32_t *out)
{
	uint64_t v;
	if (cli_parse_u64(s, &v) || v > UINT32_MAX)
		return -1;
	*out = (uint32_t)v;
	return 0;
}

int cli_parse_seed64(const char *s, uint64_t *out)
{
	return tool_parse_u64(s, TOOL_HEX, out);
}

int cli_parse_seed32(const char *s, uint32_t *out)
{
	uint64_t v;
	if (cli_parse_seed64(s, &v) || v > UINT32_MAX)
		return -1;
	*out = (uint32_t)v;
	return 0;
}

int cli_parse_double(const char *s, double *out)
{
	return tool_parse_double(s, out);
}

int cli_is_opt(const char *arg, const char *opt)
{
	size_t n = strlen(opt);
	return strncmp(arg, opt, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

const char *cli_optarg(int argc, char **argv, int *i, const char *opt)
{
	const char *a = argv[*i];
	size_t n = strlen(opt);
	if (a[n] == '=')
		return a + n + 1;
	if (*i + 1 >= argc) {
		cli_usage_error("option %s needs a value", opt);
		return NULL;
	}
	*i += 1;
	return argv[*i];
}

int cli_write_all(const void *buf, size_t n)
{
	return tool_write_fd(1, buf, n, "standard output");
}
