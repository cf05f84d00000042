/* SPDX-License-Identifier: MIT */
/* What the programs in examples/ share: see tool.h. */
#include "tool.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#endif

static const char *prog_name = "qrt";
static int registered;
static int failed;       /* a write error was reported: exit 1 */
static int stdout_errno; /* errno of the first failed write to stdout */

static void check_stdout(void)
{
	int e = errno, bad;
	if (fflush(stdout) == EOF)
		e = errno;
	else if (stdout_errno)
		e = stdout_errno;
	bad = ferror(stdout);
	/* a stdout closed by the caller (>&-) is an error only if written to */
	if (fclose(stdout) == EOF && (bad || errno != EBADF)) {
		if (!bad)
			e = errno;
		bad = 1;
	}
	if (bad && e != EPIPE)
		tool_write_error("standard output", e);
	if (failed)
		_exit(1);
}

void tool_begin(const char *prog)
{
	prog_name = prog;
	if (!registered && atexit(check_stdout) == 0)
		registered = 1;
}

const char *tool_prog(void)
{
	return prog_name;
}

int tool_stdout_failed(void)
{
	if (!stdout_errno)
		stdout_errno = errno;
	return stdout_errno == EPIPE ? 0 : 1;
}

int tool_write_error(const char *name, int err)
{
	if (err == EPIPE)
		return 1;
	fprintf(stderr, "%s: %s: write error: %s\n", prog_name, name,
		err ? strerror(err) : "reason unknown");
	failed = 1;
	return 1;
}

int tool_write_fd(int fd, const void *buf, size_t n, const char *name)
{
	const unsigned char *p = buf;
#ifdef _WIN32
	/* Windows opens stdout in text mode, which turns every 0x0A byte of a
	 * binary stream into 0x0D 0x0A (found by make win). */
	if (_setmode(fd, _O_BINARY) < 0) {
		tool_write_error(name, errno);
		return -1;
	}
#endif
	while (n) {
		ssize_t w = write(fd, p, n);
		if (w < 0) {
			if (errno == EINTR)
				continue;
			if (errno == EPIPE)
				return TOOL_CLOSED;
			tool_write_error(name, errno);
			return -1;
		}
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

int tool_fclose(FILE *f, const char *name, int err)
{
	int bad = err != 0 || ferror(f);
	if (fflush(f) == EOF && !err) {
		err = errno;
		bad = 1;
	}
	if (fclose(f) == EOF) {
		if (!err)
			err = errno;
		bad = 1;
	}
	if (!bad)
		return 0;
	tool_write_error(name, err);
	return -1;
}

int tool_parse_u64(const char *s, int flags, uint64_t *out)
{
	uint64_t v = 0;
	unsigned base = 10, digits = 0;
	if (!s)
		return -1;
	if ((flags & TOOL_HEX) && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
		base = 16;
		s += 2;
	}
	for (; *s; s++, digits++) {
		unsigned d;
		if (*s >= '0' && *s <= '9')
			d = (unsigned)(*s - '0');
		else if (base == 16 && *s >= 'a' && *s <= 'f')
			d = (unsigned)(*s - 'a') + 10;
		else if (base == 16 && *s >= 'A' && *s <= 'F')
			d = (unsigned)(*s - 'A') + 10;
		else
			return -1;
		if (v > (UINT64_MAX - d) / base)
			return -1; /* overflow */
		v = v * base + d;
	}
	if (digits == 0)
		return -1;
	*out = v;
	return 0;
}

int tool_parse_double(const char *s, double *out)
{
	char *end;
	double v;
	/* strtod skips leading whitespace; a number on the command line has none */
	if (!s || !*s || strchr(" \t\n\v\f\r", *s))
		return -1;
	errno = 0;
	v = strtod(s, &end);
	if (errno || *end || !isfinite(v))
		return -1;
	*out = v;
	return 0;
}
