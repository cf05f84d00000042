/* SPDX-License-Identifier: MIT */
/* See umockdev_util.h. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "umockdev_util.h"

const char *umockdev_scenario(void)
{
	const char *s = getenv("QRT_UMOCKDEV_SCENARIO");
	if (!s || !getenv("UMOCKDEV_DIR"))
		return NULL;
	return s;
}

void need_scenario(const char *name)
{
	const char *s = umockdev_scenario();
	if (!s) {
		printf("SKIP %s: not under umockdev-run (make entropy-umockdev runs it)\n", name);
		skip();
	}
	if (strcmp(s, name) != 0)
		skip();
}
