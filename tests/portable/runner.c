/* SPDX-License-Identifier: MIT */
/*
 * The portable check runner (see prt.h and docs/cross.md). Prints one line
 * per check group, a detail line per failed check (the first few of each
 * group), and last a line "N passed, M failed" counting single checks.
 * Exit status 1 if any check failed.
 */
#include <stdio.h>
#include <string.h>

#include "prt.h"

/* ---- registered modules: one line each, in the order they run ---------- */
#define PRT_MODULES(X) \
	X(mwc) \
	X(mwcx) \
	X(sha256) \
	X(health) \
	X(radical) \
	X(sobol) \
	X(poisson) \
	X(discrepancy) \
	X(sampler)

#define PRT_DECLARE(name) void prt_kat_##name(void);
PRT_MODULES(PRT_DECLARE)

static const struct {
	const char *name;
	void (*fn)(void);
} modules[] = {
#define PRT_ENTRY(name) { #name, prt_kat_##name },
	PRT_MODULES(PRT_ENTRY)
};

/* ---- bookkeeping ------------------------------------------------------ */
/* Printed failures per group; the rest are only counted, so a broken loop
 * cannot flood a semihosting console. */
#define PRT_MAX_REPORTS 8

static unsigned long total_pass, total_fail;
static unsigned long group_pass, group_fail;
static const char *module_name = "";
static char group_name[96];
static int group_open;
static const char *where_label;
static uint64_t where_value;

char *prt_u64(char *buf, uint64_t v)
{
	char tmp[21];
	int n = 0, i = 0;
	do {
		tmp[n++] = (char)('0' + (int)(v % 10));
		v /= 10;
	} while (v);
	while (n)
		buf[i++] = tmp[--n];
	buf[i] = '\0';
	return buf;
}

static void close_group(void)
{
	char p[21], t[21];
	if (!group_open)
		return;
	if (group_fail)
		printf("FAIL %s: %s of %s checks failed\n", group_name, prt_u64(p, group_fail),
		       prt_u64(t, group_pass + group_fail));
	else
		printf("ok   %s: %s checks\n", group_name, prt_u64(p, group_pass));
	group_open = 0;
}

void prt_group(const char *name)
{
	size_t m, n;
	close_group();
	m = strlen(module_name);
	n = strlen(name);
	if (m + 1 + n >= sizeof group_name)
		n = sizeof group_name - m - 2;
	memcpy(group_name, module_name, m);
	group_name[m] = '.';
	memcpy(group_name + m + 1, name, n);
	group_name[m + 1 + n] = '\0';
	group_pass = group_fail = 0;
	group_open = 1;
	where_label = NULL;
}

void prt_where(const char *label, uint64_t value)
{
	where_label = label;
	where_value = value;
}

/* Returns 1 if this failure should be printed. */
static int fail_counted(void)
{
	if (!group_open)
		prt_group("(no group)");
	group_fail++;
	total_fail++;
	return group_fail <= PRT_MAX_REPORTS;
}

static void pass_counted(void)
{
	if (!group_open)
		prt_group("(no group)");
	group_pass++;
	total_pass++;
}

static void report_head(const char *file, int line, const char *expr)
{
	char b[21];
	printf("  failed %s:%d: %s", file, line, expr);
	if (where_label)
		printf(" [%s %s]", where_label, prt_u64(b, where_value));
}

int prt_check_(int ok, const char *file, int line, const char *expr)
{
	if (ok) {
		pass_counted();
		return 1;
	}
	if (fail_counted()) {
		report_head(file, line, expr);
		printf("\n");
	}
	return 0;
}

int prt_eq_(uint64_t got, uint64_t want, const char *file, int line, const char *expr)
{
	char g[21], w[21];
	if (got == want) {
		pass_counted();
		return 1;
	}
	if (fail_counted()) {
		report_head(file, line, expr);
		printf(": got %s, want %s\n", prt_u64(g, got), prt_u64(w, want));
	}
	return 0;
}

static void hex64(char *buf, uint64_t v)
{
	static const char digits[] = "0123456789abcdef";
	int i;
	buf[0] = '0';
	buf[1] = 'x';
	for (i = 0; i < 16; i++)
		buf[2 + i] = digits[(v >> (60 - 4 * i)) & 15];
	buf[18] = '\0';
}

int prt_eq_double_(double got, double want, const char *file, int line, const char *expr)
{
	uint64_t gb, wb;
	char g[19], w[19];
	/* compare the bits: 0.0 == -0.0 and NaN != NaN are not what a
	 * known-answer check means */
	memcpy(&gb, &got, sizeof gb);
	memcpy(&wb, &want, sizeof wb);
	if (gb == wb) {
		pass_counted();
		return 1;
	}
	if (fail_counted()) {
		hex64(g, gb);
		hex64(w, wb);
		report_head(file, line, expr);
		printf(": bits %s, want %s\n", g, w);
	}
	return 0;
}

/* On the firmware the reset handler copies .data and zeroes .bss: check
 * it did, before any module relies on static tables. volatile keeps the
 * compiler from answering from the initializers. */
static volatile uint32_t startup_data = UINT32_C(0x5eed1234);
static volatile uint32_t startup_bss[4];

static void check_startup(void)
{
	unsigned i, nonzero = 0;
	module_name = "runner";
	prt_group("startup");
	PRT_EQ(startup_data, UINT32_C(0x5eed1234));
	for (i = 0; i < PRT_N_OF(startup_bss); i++)
		nonzero += startup_bss[i] != 0;
	PRT_EQ(nonzero, 0);
	close_group();
}

int main(void)
{
	size_t i;
	char p[21], f[21];
	printf("qrt portable checks: %u module(s)\n", (unsigned)PRT_N_OF(modules));
	check_startup();
	for (i = 0; i < PRT_N_OF(modules); i++) {
		unsigned long before = total_pass + total_fail;
		module_name = modules[i].name;
		group_open = 0;
		modules[i].fn();
		/* a registered module that checks nothing is a broken module */
		if (total_pass + total_fail == before) {
			prt_group("(empty)");
			PRT_CHECK(!"module ran no checks");
		}
		close_group();
	}
	printf("%s passed, %s failed\n", prt_u64(p, total_pass), prt_u64(f, total_fail));
	return total_fail ? 1 : 0;
}
