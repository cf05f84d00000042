/* SPDX-License-Identifier: MIT */
/* Reading point sets (one point per line) for qrt discrepancy / optimize. */
#ifndef QRT_POINTS_IN_H
#define QRT_POINTS_IN_H

#include <stddef.h>
#include <stdio.h>

struct points {
	double *v;  /* n*d coordinates, row-major */
	size_t n;
	unsigned d; /* coordinates per line, from the first point line */
};

/* Reads FILE ("-" or NULL: stdin). A line ends at LF, CR or CR LF. Blank
 * lines and lines starting with '#' are skipped. A non-numeric token, a
 * ragged line, a NaN or a coordinate outside [0,1], a NUL byte, or no points
 * at all is reported on stderr naming the line; returns -1 then, 0 on
 * success. */
int points_read(const char *file, struct points *p);
void points_free(struct points *p);

/* Writes n points of d coordinates with %.17g, one per line. */
int points_write(FILE *f, const double *v, size_t n, unsigned d);

#endif
