/* SPDX-License-Identifier: MIT */
/* qrt entropy: list the entropy sources and write their output. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "cli.h"

static const char usage[] =
	"usage: qrt entropy --list\n"
	"       qrt entropy --source NAME [--raw] [--bytes N]\n"
	"--list shows each source this build has: 'available' or why not.\n"
	"--source writes N bytes (default 32) to stdout: SHA-256 conditioned\n"
	"output crediting only the source's claimed min-entropy, or with --raw\n"
	"the health-tested raw samples (little-endian, 1/2/4/8 bytes each).\n"
	"NAME: rdrand rdseed hwrng fwh jitter jitter-busy usb hid os pool\n"
	"(pool: every healthy source together; conditioned only).\n"
	"A source that is absent or fails: one line on stderr, exit 1, no output.\n";

static const char *const names[] = {
	"rdrand", "rdseed", "hwrng", "fwh", "jitter", "jitter-busy", "usb", "hid", "os",
};
#define NNAMES (sizeof names / sizeof names[0])

/* Output up to this size is produced completely before anything is
 * written, so a failure writes nothing; larger requests go out in blocks
 * of this size (a failure then stops at a block boundary, exit 1). */
#define ATOMIC_LIMIT ((size_t)16 << 20)

static int known(const char *name)
{
	size_t i;
	for (i = 0; i < NNAMES; i++)
		if (!strcmp(name, names[i]))
			return 1;
	return !strcmp(name, "pool");
}

static int list(void)
{
	size_t i;
	unsigned avail = 0;
	for (i = 0; i < NNAMES; i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		char why[QRT_SOURCE_REASON_MAX];
		int rc;
		if (!b) {
			printf("%-12s not in this build\n", names[i]);
			continue;
		}
		why[0] = '\0';
		rc = qrt_source_probe(b, NULL, why, sizeof why);
		if (rc == 0) {
			avail++;
			printf("%-12s available%s%s\n", names[i], why[0] ? ": " : "", why);
		} else {
			printf("%-12s %s: %s\n", names[i], qrt_error_name(rc), why);
		}
	}
	if (avail)
		printf("%-12s available: %u sources\n", "pool", avail);
	else
		printf("%-12s QRT_ENODEV: no source available\n", "pool");
	return CLI_OK;
}

struct opened {
	qrt_source src;
	void *mem;
};

static int open_one(struct opened *o, const qrt_source_backend *b)
{
	size_t n = qrt_source_ctx_size(b);
	int rc;
	o->mem = calloc(1, n ? n : 1);
	if (!o->mem) {
		fprintf(stderr, "qrt: entropy: out of memory\n");
		return QRT_ENOSPC;
	}
	rc = qrt_source_open(&o->src, b, NULL, o->mem, n, 0);
	if (rc) {
		qrt_source_close(&o->src);
		free(o->mem);
		o->mem = NULL;
	}
	return rc;
}

static void close_one(struct opened *o)
{
	if (o->mem) {
		qrt_source_close(&o->src);
		free(o->mem);
		o->mem = NULL;
	}
}

/* Fills buf with n bytes from one source (raw or conditioned). */
static int produce(qrt_source *s, int raw, unsigned char *buf, size_t n)
{
	enum { CHUNK = 512 };
	uint64_t samples[CHUNK];
	unsigned char packed[CHUNK * 8];
	unsigned w = qrt_source_sample_bytes(s->info.sample_bits);
	size_t done = 0;
	int rc = 0;
	if (!raw)
		return qrt_source_read(s, buf, n);
	while (done < n && rc == 0) {
		size_t want = (n - done + w - 1) / w, k;
		if (want > CHUNK)
			want = CHUNK;
		rc = qrt_source_read_raw(s, samples, want);
		if (rc)
			break;
		qrt_source_pack(samples, want, s->info.sample_bits, packed, sizeof packed);
		k = want * w;
		if (k > n - done)
			k = n - done;
		memcpy(buf + done, packed, k);
		done += k;
	}
	qrt_wipe(samples, sizeof samples);
	qrt_wipe(packed, sizeof packed);
	return rc;
}

static int emit(int (*fill)(void *, unsigned char *, size_t), void *arg,
		uint64_t bytes, const char *name, const char *(*why)(void *))
{
	size_t block = bytes < ATOMIC_LIMIT ? (size_t)bytes : ATOMIC_LIMIT;
	unsigned char *buf = malloc(block ? block : 1);
	int status = CLI_OK;
	if (!buf) {
		fprintf(stderr, "qrt: entropy: out of memory\n");
		return CLI_FAIL;
	}
	while (bytes) {
		size_t n = bytes < block ? (size_t)bytes : block;
		int rc = fill(arg, buf, n);
		if (rc) {
			fprintf(stderr, "qrt: entropy: %s: %s (%s)\n", name, why(arg),
				qrt_error_name(rc));
			status = CLI_FAIL;
			break;
		}
		if ((rc = cli_write_all(buf, n)) != 0) { /* reader closed the pipe: done */
			if (rc != TOOL_CLOSED)
				status = CLI_FAIL;
			break;
		}
		bytes -= n;
	}
	qrt_wipe(buf, block);
	free(buf);
	return status;
}

struct one_arg {
	qrt_source *s;
	int raw;
};

static int fill_one(void *a, unsigned char *buf, size_t n)
{
	struct one_arg *o = (struct one_arg *)a;
	return produce(o->s, o->raw, buf, n);
}

static const char *why_one(void *a)
{
	return qrt_source_reason(((struct one_arg *)a)->s);
}

static int fill_pool(void *a, unsigned char *buf, size_t n)
{
	return qrt_pool_read((qrt_pool *)a, buf, n);
}

static const char *why_pool(void *a)
{
	(void)a;
	return "no source delivered";
}

static int run_pool(uint64_t bytes)
{
	static struct opened o[NNAMES];
	qrt_pool pool;
	char used[256] = "", skipped[1024] = "";
	size_t i;
	int status;
	qrt_pool_init(&pool);
	for (i = 0; i < NNAMES; i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		char why[QRT_SOURCE_REASON_MAX];
		if (!b || qrt_source_probe(b, NULL, why, sizeof why))
			continue;
		if (open_one(&o[i], b)) {
			snprintf(skipped + strlen(skipped), sizeof skipped - strlen(skipped),
				 "; %s failed to open", names[i]);
			continue;
		}
		qrt_pool_add(&pool, &o[i].src);
		snprintf(used + strlen(used), sizeof used - strlen(used), " %s", names[i]);
	}
	if (pool.n == 0) {
		fprintf(stderr, "qrt: entropy: pool: no healthy source%s\n", skipped);
		return CLI_FAIL;
	}
	fprintf(stderr, "qrt: entropy: pool of %u:%s%s\n", (unsigned)pool.n, used, skipped);
	status = emit(fill_pool, &pool, bytes, "pool", why_pool);
	for (i = 0; i < NNAMES; i++)
		close_one(&o[i]);
	return status;
}

int cmd_entropy(int argc, char **argv)
{
	const char *name = NULL, *v;
	uint64_t bytes = 32;
	int raw = 0, do_list = 0, i, status, rc;
	const qrt_source_backend *b;
	struct opened o;
	struct one_arg arg;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (!strcmp(a, "--list")) {
			do_list = 1;
		} else if (cli_is_opt(a, "--source")) {
			if (!(name = cli_optarg(argc, argv, &i, "--source")))
				return CLI_USAGE;
		} else if (cli_is_opt(a, "--bytes")) {
			if (!(v = cli_optarg(argc, argv, &i, "--bytes")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &bytes))
				return cli_usage_error("--bytes wants a number, got '%s'", v);
		} else if (!strcmp(a, "--raw")) {
			raw = 1;
		} else {
			return cli_usage_error("entropy: unknown argument '%s' (try 'qrt entropy --help')", a);
		}
	}
	if (do_list) {
		if (name)
			return cli_usage_error("entropy: give --list or --source, not both");
		return list();
	}
	if (!name)
		return cli_usage_error("entropy: give --list or --source NAME");
	if (!known(name))
		return cli_usage_error("entropy: unknown source '%s' (try 'qrt entropy --list')", name);
	if (!strcmp(name, "pool")) {
		if (raw)
			return cli_usage_error("entropy: --raw is per source; pool output is conditioned");
		return run_pool(bytes);
	}
	b = qrt_platform_find(name);
	if (!b) {
		fprintf(stderr, "qrt: entropy: %s: not in this build\n", name);
		return CLI_FAIL;
	}
	memset(&o, 0, sizeof o);
	rc = open_one(&o, b);
	if (rc) {
		fprintf(stderr, "qrt: entropy: %s (%s)\n", qrt_source_reason(&o.src),
			qrt_error_name(rc));
		return CLI_FAIL;
	}
	arg.s = &o.src;
	arg.raw = raw;
	status = emit(fill_one, &arg, bytes, name, why_one);
	close_one(&o);
	return status;
}
