/* SPDX-License-Identifier: MIT */
/* Shared helpers for the qrt command-line tool's subcommands. */
#ifndef QRT_CLI_H
#define QRT_CLI_H

#include <stdint.h>
#include <stdio.h>

#include "common/tool.h"

/* Exit codes of every qrt tool. */
#define CLI_OK 0
#define CLI_FAIL 1  /* the work failed (a source, a file) */
#define CLI_USAGE 2 /* malformed arguments */

/* One subcommand: argv[0] is the subcommand's name. */
struct cli_command {
	const char *name;
	int (*run)(int argc, char **argv);
	const char *summary;
};

/* Prints "qrt: " + message to stderr and returns CLI_USAGE. */
int cli_usage_error(const char *fmt, ...)
#ifdef __GNUC__
	__attribute__((format(printf, 1, 2)))
#endif
	;

/* Parses a whole unsigned decimal number (digits only: no whitespace, no
 * sign, no octal; see common/tool.h); 0 on success. */
int cli_parse_u64(const char *s, uint64_t *out);
int cli_parse_u32(const char *s, uint32_t *out);
/* Seeds are bit patterns: decimal, or hex after 0x (qrt(1) says so). */
int cli_parse_seed64(const char *s, uint64_t *out);
int cli_parse_seed32(const char *s, uint32_t *out);
/* Parses a finite double (no leading whitespace); 0 on success. */
int cli_parse_double(const char *s, double *out);

/* The value of option argv[*i] ("--opt VALUE" or "--opt=VALUE"); advances *i.
 * Returns NULL (after printing an error) when the value is missing. */
const char *cli_optarg(int argc, char **argv, int *i, const char *opt);
/* 1 when argv[i] is opt or starts with opt followed by '='. */
int cli_is_opt(const char *arg, const char *opt);

/* Writes all of buf to stdout: 0, TOOL_CLOSED when the reader closed the
 * pipe, or -1 after reporting the write error (common/tool.h). */
int cli_write_all(const void *buf, size_t n);

#endif
