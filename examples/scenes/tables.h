/* SPDX-License-Identifier: MIT */
/*
 * scenes/tables.h - the rows of both experiments' tables: each technique
 * as the programs and the tests run it, and the talk's row it stands beside
 * (slides 25 and 34 for the zone plate, slide 41 for the fan). A row with
 * `beside` set is the randomized qrt row compared with the talk's row of
 * that name; the others are variants (the unrandomized sets, the controls,
 * techniques the talk does not have). The code is in tables.c.
 */
#ifndef SCENES_TABLES_H
#define SCENES_TABLES_H

#include <stddef.h>

#include "scenes/pixel_samples.h"

typedef struct table_row {
	pixel_tech tech;
	const char *talk;  /* the talk's row this one is compared with, or NULL */
	double talk_rms;   /* that row's RMS error */
	double talk_max;   /* its max error (slide 41 only; 0 otherwise) */
	int beside;        /* 1: the qrt row put beside the talk's in the table */
	const char *what;  /* what the row is, in a few words */
} table_row;

/* The zone plate: ratios are to "random"; the fan: to "random-time". */
extern const table_row zp_rows[];
extern const size_t zp_nrows;
extern const table_row fan_rows[];
extern const size_t fan_nrows;

/** The row called name, or NULL. */
const table_row *table_find(const table_row *rows, size_t n, const char *name);

#endif /* SCENES_TABLES_H */
