/* SPDX-License-Identifier: MIT */
/* qrt-trace: the text of a built-in scene (the table is generated from the
 * files in scenes/ by scenes/embed.sh; see trace.h). */
#include <stdlib.h>
#include <string.h>

#include "trace.h"

char *trace_builtin_text(const char *name, size_t *len)
{
	size_t i, n = 0, k;
	char *t;
	for (i = 0; i < trace_nbuiltins; i++)
		if (!strcmp(trace_builtins[i].name, name))
			break;
	if (i == trace_nbuiltins)
		return NULL;
	for (k = 0; trace_builtins[i].lines[k]; k++)
		n += strlen(trace_builtins[i].lines[k]);
	t = malloc(n + 1);
	if (!t)
		return NULL;
	n = 0;
	for (k = 0; trace_builtins[i].lines[k]; k++) {
		size_t m = strlen(trace_builtins[i].lines[k]);
		memcpy(t + n, trace_builtins[i].lines[k], m);
		n += m;
	}
	t[n] = 0;
	*len = n;
	return t;
}
