/* SPDX-License-Identifier: MIT */
/* Reason-text builders: see qrti_text.h. */
#include "qrti_text.h"

void qrti_text_cat(char *buf, size_t cap, const char *s)
{
	size_t i = 0;
	if (!buf || cap == 0)
		return;
	while (i < cap - 1 && buf[i])
		i++;
	while (i < cap - 1 && s && *s)
		buf[i++] = *s++;
	buf[i] = '\0';
}

void qrti_text_set(char *buf, size_t cap, const char *s)
{
	if (!buf || cap == 0)
		return;
	buf[0] = '\0';
	qrti_text_cat(buf, cap, s);
}

void qrti_text_u64(char *buf, size_t cap, uint64_t v)
{
	char tmp[24];
	int i = 23;
	tmp[i] = '\0';
	do {
		tmp[--i] = (char)('0' + (int)(v % 10));
		v /= 10;
	} while (v);
	qrti_text_cat(buf, cap, tmp + i);
}

void qrti_text_hex(char *buf, size_t cap, uint64_t v, unsigned width)
{
	static const char digits[] = "0123456789abcdef";
	char tmp[20];
	unsigned n = width * 2, i;
	if (n > 16)
		n = 16;
	tmp[0] = '0';
	tmp[1] = 'x';
	for (i = 0; i < n; i++)
		tmp[2 + i] = digits[(v >> (4 * (n - 1 - i))) & 15];
	tmp[2 + n] = '\0';
	qrti_text_cat(buf, cap, tmp);
}
