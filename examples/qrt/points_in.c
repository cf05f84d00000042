/* SPDX-License-Identifier: MIT */
/* Point-set input and output for the qrt tool: see points_in.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "points_in.h"

/* Separators between coordinates (a line end never reaches them). */
#define SPACE " \t\v\f"

static int bad(const char *name, size_t line, const char *what, const char *tok)
{
	fprintf(stderr, "qrt: %s:%zu: %s '%s'\n", name, line, what, tok);
	return -1;
}

/* One line of a point file: the bytes up to LF, CR or CR LF (so LF, CR-only
 * and LF-CR files all read line by line; CR LF is one line end, LF CR two).
 * Reads with getc, not fgets, so a NUL byte is seen: *nul is set when the
 * line held one. Returns the line's length (without its end), -1 at EOF,
 * -2 out of memory. */
static long read_line(char **line, size_t *cap, FILE *f, int *nul)
{
	size_t len = 0;
	int c, any = 0;
	*nul = 0;
	for (;;) {
		c = getc(f);
		if (c == EOF)
			break;
		any = 1;
		if (c == '\n')
			break;
		if (c == '\r') {
			c = getc(f);
			if (c != '\n' && c != EOF)
				ungetc(c, f);
			break;
		}
		if (c == '\0')
			*nul = 1;
		if (len + 1 >= *cap) {
			size_t nc = *cap ? 2 * *cap : 256;
			char *nl = realloc(*line, nc);
			if (!nl)
				return -2;
			*line = nl;
			*cap = nc;
		}
		(*line)[len++] = (char)c;
	}
	if (!any)
		return -1;
	if (!*line) {
		if (!(*line = malloc(1)))
			return -2;
		*cap = 1;
	}
	(*line)[len] = '\0';
	return (long)len;
}

int points_read(const char *file, struct points *p)
{
	FILE *f = stdin;
	const char *name = "<stdin>";
	char *line = NULL;
	size_t cap = 0, lineno = 0, have = 0, room = 0;
	long len;
	int rc = 0, nul = 0;
	p->v = NULL;
	p->n = 0;
	p->d = 0;
	if (file && strcmp(file, "-")) {
		f = fopen(file, "r");
		name = file;
		if (!f) {
			fprintf(stderr, "qrt: %s: %s\n", file, strerror(errno));
			return -1;
		}
	}
	while (rc == 0 && (len = read_line(&line, &cap, f, &nul)) >= 0) {
		char *s = line, *tok;
		unsigned cnt = 0;
		lineno++;
		if (nul) {
			fprintf(stderr, "qrt: %s:%zu: NUL byte (not a text file?)\n", name, lineno);
			rc = -1;
			break;
		}
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s == '#' || *s == '\0')
			continue;
		for (tok = strtok(s, SPACE); tok; tok = strtok(NULL, SPACE)) {
			char *end;
			double x;
			errno = 0;
			x = strtod(tok, &end);
			if (*end || end == tok) {
				rc = bad(name, lineno, "not a number:", tok);
				break;
			}
			if (!isfinite(x)) {
				rc = bad(name, lineno, "not a finite number:", tok);
				break;
			}
			if (!(x >= 0 && x <= 1)) {
				rc = bad(name, lineno, "coordinate outside [0,1]:", tok);
				break;
			}
			if (have == room) {
				size_t nr = room ? 2 * room : 1024;
				double *nv = realloc(p->v, nr * sizeof *nv);
				if (!nv) {
					fprintf(stderr, "qrt: out of memory\n");
					rc = -1;
					break;
				}
				p->v = nv;
				room = nr;
			}
			p->v[have++] = x;
			cnt++;
		}
		if (rc)
			break;
		if (cnt == 0) /* only VT / FF: blank too (found by tests/fuzz/fuzz_points) */
			continue;
		if (p->d == 0) {
			p->d = cnt;
		} else if (cnt != p->d) {
			fprintf(stderr, "qrt: %s:%zu: %u coordinates, expected %u as on the first point line\n",
				name, lineno, cnt, p->d);
			rc = -1;
			break;
		}
		p->n++;
	}
	if (rc == 0 && len == -2) {
		fprintf(stderr, "qrt: %s:%zu: out of memory\n", name, lineno + 1);
		rc = -1;
	}
	if (rc == 0 && ferror(f)) {
		fprintf(stderr, "qrt: %s: read error: %s\n", name, strerror(errno));
		rc = -1;
	}
	free(line);
	if (f != stdin)
		fclose(f);
	if (rc == 0 && p->n == 0) {
		fprintf(stderr, "qrt: %s: no points\n", name);
		rc = -1;
	}
	if (rc)
		points_free(p);
	return rc;
}

void points_free(struct points *p)
{
	free(p->v);
	p->v = NULL;
	p->n = 0;
}

int points_write(FILE *f, const double *v, size_t n, unsigned d)
{
	size_t i;
	unsigned k;
	for (i = 0; i < n; i++)
		for (k = 0; k < d; k++)
			if (fprintf(f, "%.17g%c", v[i * d + k], k + 1 < d ? ' ' : '\n') < 0)
				return -1;
	return 0;
}
