/* SPDX-License-Identifier: MIT */
/* Shared helpers for the qrt command-line tool's subcommands. */
#ifndef QRT_CLI_H
#define QRT_CLI_H

#include <stdint.h>
#include <stdio.h>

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

/* Parses a whole decimal (or 0x hex) unsigned number; 0 on success. */
int cli_parse_u64(const char *s, uint64_t *out);
int cli_parse_u32(const char *s, uint32_t *out);
/* Parses a finite double; 0 on success. */
int cli_parse_double(const char *s, double *out);

/* The value of option argv[*i] ("--opt VALUE" or "--opt=VALUE"); advances *i.
 * Returns NULL (after printing an error) when the value is missing. */
const char *cli_optarg(int argc, char **argv, int *i, const char *opt);
/* 1 when argv[i] is opt or starts with opt followed by '='. */
int cli_is_opt(const char *arg, const char *opt);

/* Writes all of buf to stdout; returns 0, or -1 when stdout closed. */
int cli_write_all(const void *buf, size_t n);

#endif
