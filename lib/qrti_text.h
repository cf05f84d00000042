/* SPDX-License-Identifier: MIT */
/* Private: reason-text builders for the core (no stdio in lib/). */
#ifndef QRTI_TEXT_H
#define QRTI_TEXT_H

#include <stddef.h>
#include <stdint.h>

/* Appends the NUL-terminated s to buf (capacity cap), truncating; buf stays
 * NUL-terminated. cap 0 is a no-op. */
void qrti_text_cat(char *buf, size_t cap, const char *s);
/* Appends v in decimal. */
void qrti_text_u64(char *buf, size_t cap, uint64_t v);
/* Appends v as 0x followed by two hex digits per byte of width bytes. */
void qrti_text_hex(char *buf, size_t cap, uint64_t v, unsigned width);
/* buf = "" then appends s. */
void qrti_text_set(char *buf, size_t cap, const char *s);

#endif
