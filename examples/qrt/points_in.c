/* SPDX-License-Identifier: MIT */
/* Point-set input and output for the qrt tool: see points_in.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "points_in.h"

static int bad(const char *name, size_t line, const char *what, const char *tok)
{
	fprintf(stderr, "qrt: %s:%zu: %s '%s'\n", name, line, what, tok);
	return -1;
}

/* getline() is POSIX, not C99, and MinGW lacks it: read one whole line
 * (any length) into *line with fgets. Returns its length, or -1 at EOF. */
static long read_line(char **line, size_t *cap, FILE *f)
{
	size_t len = 0;
	if (!*line || *cap < 256) {
		char *nl = realloc(*line, 256);
		if (!nl)
			return -1;
		*line = nl;
		*cap = 256;
	}
	(*line)[0] = '\0';
	while (fgets(*line + len, (int)(*cap - len), f)) {
		len += strlen(*line + len);
		if (len > 0 && (*line)[len - 1] == '\n')
			return (long)len;
		if (len + 1 == *cap) {
			char *nl = realloc(*line, 2 * *cap);
			if (!nl)
				return -1;
			*line = nl;
			*cap *= 2;
		}
	}
	return len ? (long)len : -1;
}

int points_read(const char *file, struct points *p)
{
	FILE *f = stdin;
	const char *name = "<stdin>";
	char *line = NULL;
	size_t cap = 0, lineno = 0, have = 0, room = 0;
	long len;
	int rc = 0;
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
	while (rc == 0 && (len = read_line(&line, &cap, f)) >= 0) {
		char *s = line, *tok;
		unsigned cnt = 0;
		lineno++;
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s == '#' || *s == '\n' || *s == '\r' || *s == '\0')
			continue;
		for (tok = strtok(s, " \t\r\n"); tok; tok = strtok(NULL, " \t\r\n")) {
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
