/* SPDX-License-Identifier: MIT */
/*
 * common/tool.h - what every program in examples/ shares (compiled into each
 * of them): strict number parsing, and one check of every output, so that a
 * write error anywhere is one line on stderr and a non-zero exit.
 *
 * Write errors. tool_begin() registers, once, a check that runs at exit: it
 * flushes and closes stdout and, if stdout could not be written (or any
 * tool_write_error() was reported), prints "PROG: standard output: write
 * error: REASON" and ends the process with status 1 instead of the status
 * the program returned. A closed pipe (EPIPE, when SIGPIPE is ignored; by
 * default SIGPIPE ends the process silently) is never reported and leaves
 * the status alone: `qrt mwc --raw | head -c 10` is a normal way to stop.
 * stdio discards a failed buffer and forgets the errno, so code that sees a
 * write fail (printf < 0) returns tool_stdout_failed() at once, which keeps
 * the errno for the message.
 */
#ifndef QRT_EXAMPLES_TOOL_H
#define QRT_EXAMPLES_TOOL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* The program name for messages; registers the exit check (idempotent). */
void tool_begin(const char *prog);
const char *tool_prog(void);

/* Records the errno of a failed write to stdout (call it right after the
 * failing printf/fwrite/fputs) and returns the exit status: 1, or 0 when the
 * reader closed the pipe (EPIPE), which ends the output normally. */
int tool_stdout_failed(void);

/* Reports a write error on NAME (a file name, or "standard output"):
 * "PROG: NAME: write error: strerror(err)" on stderr, unless err is EPIPE,
 * and makes the exit status 1. Returns 1. */
int tool_write_error(const char *name, int err);

/* write(2) of all of buf to fd (binary mode on Windows): 0 when written,
 * TOOL_CLOSED when the reader closed the pipe (quiet), -1 after reporting
 * any other error through tool_write_error(name, errno). */
#define TOOL_CLOSED 1
int tool_write_fd(int fd, const void *buf, size_t n, const char *name);

/* Closes a file the program wrote, checking what fclose alone misses (a
 * failed write earlier, whose buffer stdio dropped): 0, or -1 after
 * tool_write_error(name, ...). err is the errno of an earlier failed write
 * that the caller saw, or 0. */
int tool_fclose(FILE *f, const char *name, int err);

/* Numbers on the command line: digits only. No leading whitespace, no sign,
 * no octal ("010" is ten); with TOOL_HEX also 0x / 0X followed by hex
 * digits. Overflow is an error. 0 on success, -1 otherwise. */
#define TOOL_DEC 0
#define TOOL_HEX 1
int tool_parse_u64(const char *s, int flags, uint64_t *out);
/* A finite double in strtod's syntax, without leading whitespace. */
int tool_parse_double(const char *s, double *out);

#endif
