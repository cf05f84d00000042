/* SPDX-License-Identifier: MIT */
/* Error messages and version: see qrt/common.h. */
#include "qrt/common.h"

struct errmsg {
	int code;
	const char *name;
	const char *msg;
};

static const struct errmsg table[] = {
	{ QRT_OK, "QRT_OK", "success" },
	{ QRT_EINVAL, "QRT_EINVAL", "invalid argument" },
	{ QRT_ERANGE, "QRT_ERANGE", "value out of range" },
	{ QRT_EDEGENERATE, "QRT_EDEGENERATE", "degenerate generator state" },
	{ QRT_ENOTSUP, "QRT_ENOTSUP", "not supported by this build or CPU" },
	{ QRT_ENOSPC, "QRT_ENOSPC", "buffer or scratch space too small" },
	{ QRT_ENODEV, "QRT_ENODEV", "entropy source absent" },
	{ QRT_EACCES, "QRT_EACCES", "permission denied" },
	{ QRT_EIO, "QRT_EIO", "source I/O error" },
	{ QRT_EAGAIN, "QRT_EAGAIN", "source temporarily not ready" },
	{ QRT_EHEALTH_INTERMITTENT, "QRT_EHEALTH_INTERMITTENT",
	  "health test failure (intermittent)" },
	{ QRT_EHEALTH_PERMANENT, "QRT_EHEALTH_PERMANENT",
	  "health test failure (permanent)" },
	{ QRT_ESTATE, "QRT_ESTATE", "invalid in the current state" },
	{ QRT_ENUMERIC, "QRT_ENUMERIC", "non-finite number" },
	{ QRT_ETIMEDOUT, "QRT_ETIMEDOUT", "budget exhausted" },
};

static const struct errmsg *lookup(int code)
{
	size_t i;
	for (i = 0; i < sizeof table / sizeof table[0]; i++)
		if (table[i].code == code)
			return &table[i];
	return NULL;
}

const char *qrt_strerror(int code)
{
	const struct errmsg *e = lookup(code);
	return e ? e->msg : "unknown error";
}

const char *qrt_error_name(int code)
{
	const struct errmsg *e = lookup(code);
	return e ? e->name : "QRT_E?";
}

const char *qrt_version(void)
{
	return QRT_VERSION_STRING;
}
