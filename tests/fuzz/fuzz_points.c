/* SPDX-License-Identifier: MIT */
/*
 * The point-file reader (examples/qrt/points_in.c) against a reference
 * parser written here from its documented format (points_in.h): lines end
 * at LF, CR or CR LF; a NUL byte is an error; a line that is blank after
 * spaces and tabs, or starts with '#', is skipped; coordinates are
 * separated by space, tab, VT or FF; each must be a whole C number (the
 * grammar of strtod, checked here by hand) that is finite and in [0, 1];
 * every point line has as many coordinates as the first; no points at all
 * is an error. Both must agree on success, on n, d and every value.
 */
#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../../examples/qrt/points_in.h"

static char path[64];

static int is_sep(int c)
{
	return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

static int digits(const char **s, int hex)
{
	int n = 0;
	while (hex ? isxdigit((unsigned char)**s) : isdigit((unsigned char)**s)) {
		(*s)++;
		n++;
	}
	return n;
}

static int match_ci(const char **s, const char *w)
{
	size_t i;
	for (i = 0; w[i]; i++)
		if (tolower((unsigned char)(*s)[i]) != w[i])
			return 0;
	*s += i;
	return 1;
}

/* strtod's C-locale grammar, the whole token: sign, then a decimal or hex
 * significand with optional exponent, or inf/infinity/nan/nan(chars). */
static int is_number(const char *s)
{
	int hex = 0, n;
	if (*s == '+' || *s == '-')
		s++;
	if (match_ci(&s, "infinity") || match_ci(&s, "inf"))
		return *s == '\0';
	if (match_ci(&s, "nan")) {
		if (*s == '(') {
			s++;
			while (isalnum((unsigned char)*s) || *s == '_')
				s++;
			if (*s != ')')
				return 0;
			s++;
		}
		return *s == '\0';
	}
	if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X') &&
	    (isxdigit((unsigned char)s[2]) || (s[2] == '.' && isxdigit((unsigned char)s[3])))) {
		hex = 1;
		s += 2;
	}
	n = digits(&s, hex);
	if (*s == '.') {
		s++;
		n += digits(&s, hex);
	}
	if (n == 0)
		return 0;
	if ((hex && (*s == 'p' || *s == 'P')) || (!hex && (*s == 'e' || *s == 'E'))) {
		const char *e = s + 1;
		if (*e == '+' || *e == '-')
			e++;
		if (digits(&e, 0) > 0)
			s = e; /* else the exponent is not part of the number */
	}
	return *s == '\0';
}

/* Returns 0 and fills n, d, v (caller frees) or -1. */
static int reference(const uint8_t *data, size_t size, size_t *n, unsigned *d, double **v)
{
	size_t i = 0, have = 0;
	*n = 0;
	*d = 0;
	*v = malloc((size + 1) * sizeof **v); /* at most one number per byte */
	if (!*v)
		abort();
	while (i < size) {
		size_t start = i, end, k;
		unsigned cnt = 0;
		char *line;
		while (i < size && data[i] != '\n' && data[i] != '\r')
			i++;
		end = i;
		if (i < size && data[i] == '\r' && i + 1 < size && data[i + 1] == '\n')
			i += 2;
		else if (i < size)
			i++;
		if (memchr(data + start, 0, end - start))
			return -1;
		line = malloc(end - start + 1);
		if (!line)
			abort();
		memcpy(line, data + start, end - start);
		line[end - start] = '\0';
		k = 0;
		while (line[k] == ' ' || line[k] == '\t')
			k++;
		if (line[k] == '#' || line[k] == '\0') {
			free(line);
			continue;
		}
		while (line[k]) {
			size_t t0;
			double x;
			while (is_sep((unsigned char)line[k]))
				k++;
			if (!line[k])
				break;
			t0 = k;
			while (line[k] && !is_sep((unsigned char)line[k]))
				k++;
			if (line[k])
				line[k++] = '\0';
			if (!is_number(line + t0)) {
				free(line);
				return -1;
			}
			x = strtod(line + t0, NULL);
			if (!(x >= 0 && x <= 1)) { /* NaN, infinities, outside */
				free(line);
				return -1;
			}
			(*v)[have++] = x;
			cnt++;
		}
		free(line);
		if (cnt == 0) /* only VT or FF: blank too */
			continue;
		if (*d == 0)
			*d = cnt;
		else if (cnt != *d)
			return -1;
		(*n)++;
	}
	return *n ? 0 : -1;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	int fd;
	(void)argc;
	(void)argv;
	snprintf(path, sizeof path, "/tmp/qrt-fuzz-points-XXXXXX");
	fd = mkstemp(path);
	if (fd < 0)
		abort();
	close(fd);
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct points p;
	size_t rn = 0, i;
	unsigned rd = 0;
	double *rv = NULL;
	int want, got;
	FILE *f = fopen(path, "wb");
	if (!f || fwrite(data, 1, size, f) != size || fclose(f))
		abort();
	want = reference(data, size, &rn, &rd, &rv);
	got = points_read(path, &p);
	if (got != want) {
		fprintf(stderr, "reader %d, reference %d\n", got, want);
		abort();
	}
	if (got == 0) {
		if (p.n != rn || p.d != rd)
			abort();
		for (i = 0; i < rn * rd; i++)
			if (memcmp(&p.v[i], &rv[i], sizeof rv[i]))
				abort();
		points_free(&p);
	}
	free(rv);
	return 0;
}
