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
	"       qrt entropy --source pool [--min-sources K] [--bytes N]\n"
	"--list opens each source this build has and shows the min-entropy it\n"
	"claims (the jitter sources measure theirs at open), or why it is not\n"
	"available, and what the pool guarantees.\n"
	"--source writes N bytes (default 32) to stdout: SHA-256 conditioned\n"
	"output crediting only the source's claimed min-entropy, or with --raw\n"
	"the health-tested raw samples (little-endian, 1/2/4/8 bytes each).\n"
	"NAME: rdrand rdseed hwrng fwh jitter jitter-busy usb hid os pool\n"
	"(pool: every healthy source together; conditioned only; each block\n"
	"needs K sources, default 1; a source that leaves or returns is named on\n"
	"stderr).\n"
	"A source that is absent or fails: one line on stderr, exit 1, no output.\n";

/* What the pool guarantees (also qrt.1 and qrt/pool.h). */
#define POOL_GUARANTEE \
	"each 32-byte block hashes a full-entropy block from every source that\n" \
	"             passed its health tests for it, at least %u of them (--min-sources);\n" \
	"             a source that fails is left out, named on stderr, never replaced\n"

struct opened_ {
	qrt_source src;
	void *mem;
};

static int open_one(struct opened_ *o, const qrt_source_backend *b);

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

/* The claim of an opened source, for --list and the pool's stderr line. */
static void describe_claim(const qrt_source *s, char *buf, size_t len)
{
	const qrt_source_info *i = &s->info;
	int k = snprintf(buf, len, "claims %.3f bits per %u-bit sample", i->h_millibits / 1000.0,
			 (unsigned)i->sample_bits);
	if (k > 0 && (size_t)k < len && i->assessed_by >= 0)
		snprintf(buf + k, len - (size_t)k,
			 ", measured at open: %u/%u of the start-up assessment %.3f (%s%s, %u samples), "
			 "at most %.3f",
			 QRT_JITTER_CLAIM_NUM, QRT_JITTER_CLAIM_DEN, i->assessed_millibits / 1000.0,
			 qrt_sp90b_name(i->assessed_by & 15), i->assessed_by >= 16 ? " on the bits" : "",
			 (unsigned)i->assessed_samples, i->ceiling_millibits / 1000.0);
}

static int list(void)
{
	size_t i;
	unsigned avail = 0;
	for (i = 0; i < NNAMES; i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		char why[QRT_SOURCE_REASON_MAX], claim[256];
		struct opened_ o;
		int rc;
		if (!b) {
			printf("%-12s not in this build\n", names[i]);
			continue;
		}
		why[0] = '\0';
		rc = qrt_source_probe(b, NULL, why, sizeof why);
		if (rc) {
			printf("%-12s %s: %s\n", names[i], qrt_error_name(rc), why);
			continue;
		}
		/* available means it opens and passes its start-up test; the
		 * claim is the one it settled on */
		memset(&o, 0, sizeof o);
		rc = open_one(&o, b);
		if (rc) {
			printf("%-12s %s: %s\n", names[i], qrt_error_name(rc), qrt_source_reason(&o.src));
			continue;
		}
		describe_claim(&o.src, claim, sizeof claim);
		avail++;
		printf("%-12s available%s%s; %s\n", names[i], why[0] ? ": " : "", why, claim);
		qrt_source_close(&o.src);
		free(o.mem);
	}
	if (avail)
		printf("%-12s available: %u sources; " POOL_GUARANTEE, "pool", avail, 1u);
	else
		printf("%-12s QRT_ENODEV: no source available\n", "pool");
	return CLI_OK;
}

static int open_one(struct opened_ *o, const qrt_source_backend *b)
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

static void close_one(struct opened_ *o)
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

/* Reports each source that left or came back since the last call: one line
 * each, both in one line for a source that did both within one read. */
static void report_changes(qrt_pool *p)
{
	uint32_t left, back, i;
	qrt_pool_changes(p, &left, &back);
	for (i = 0; i < p->n; i++) {
		int l = left >> i & 1u, b = back >> i & 1u, now = p->contributed_mask >> i & 1u;
		const char *name = p->src[i]->backend->name;
		if (!l && !b)
			continue;
		fprintf(stderr, "qrt: entropy: pool: %s ", name);
		if (l)
			fprintf(stderr, "left: %s (%s)%s", qrt_source_reason(p->src[i]),
				qrt_error_name(p->left_status[i]),
				b ? (now ? ", and is back" : ", came back and is out again") : "");
		else
			fprintf(stderr, "is back");
		fprintf(stderr, "; %u of %u sources deliver (at least %u needed)\n",
			qrt_pool_contributors(p), (unsigned)p->n, (unsigned)p->min_sources);
	}
}

/* In 4 KiB steps, so that a source that leaves is named when it leaves. */
static int fill_pool(void *a, unsigned char *buf, size_t n)
{
	qrt_pool *p = (qrt_pool *)a;
	size_t done = 0;
	int rc = 0;
	while (done < n && rc == 0) {
		size_t k = n - done < 4096 ? n - done : 4096;
		rc = qrt_pool_read(p, buf + done, k);
		report_changes(p);
		done += k;
	}
	if (rc)
		qrt_wipe(buf, n);
	return rc;
}

static const char *why_pool(void *a)
{
	static char why[96];
	qrt_pool *p = (qrt_pool *)a;
	snprintf(why, sizeof why, "%u of %u sources delivered, at least %u needed",
		 qrt_pool_contributors(p), (unsigned)p->n, (unsigned)p->min_sources);
	return why;
}

static int run_pool(uint64_t bytes, uint32_t min_sources)
{
	static struct opened_ o[NNAMES];
	qrt_pool pool;
	char used[256] = "", skipped[2048] = "";
	size_t i;
	unsigned present = 0;
	int status;
	qrt_pool_init(&pool);
	qrt_pool_set_min(&pool, min_sources);
	for (i = 0; i < NNAMES; i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		char why[QRT_SOURCE_REASON_MAX];
		present += b && !qrt_source_probe(b, NULL, why, sizeof why);
	}
	if (present < min_sources) {
		/* no need to open (and measure) sources that cannot be enough */
		fprintf(stderr, "qrt: entropy: pool: %u source%s present, at least %u needed\n",
			present, present == 1 ? "" : "s", (unsigned)min_sources);
		return CLI_FAIL;
	}
	for (i = 0; i < NNAMES; i++) {
		const qrt_source_backend *b = qrt_platform_find(names[i]);
		char why[QRT_SOURCE_REASON_MAX];
		if (!b || qrt_source_probe(b, NULL, why, sizeof why))
			continue;
		if (open_one(&o[i], b)) {
			/* the reason names the source ("jitter-busy: start-up ...") */
			const char *r = qrt_source_reason(&o[i].src);
			snprintf(skipped + strlen(skipped), sizeof skipped - strlen(skipped),
				 "; %s failed to open (%s)", names[i], r[0] ? r : "no reason recorded");
			continue;
		}
		qrt_pool_add(&pool, &o[i].src);
		snprintf(used + strlen(used), sizeof used - strlen(used), " %s", names[i]);
	}
	if (pool.n < min_sources) {
		fprintf(stderr, "qrt: entropy: pool: %u healthy source%s, at least %u needed%s\n",
			(unsigned)pool.n, pool.n == 1 ? "" : "s", (unsigned)min_sources, skipped);
		for (i = 0; i < NNAMES; i++)
			close_one(&o[i]);
		return CLI_FAIL;
	}
	fprintf(stderr, "qrt: entropy: pool of %u (at least %u per block):%s%s\n",
		(unsigned)pool.n, (unsigned)min_sources, used, skipped);
	status = emit(fill_pool, &pool, bytes, "pool", why_pool);
	for (i = 0; i < NNAMES; i++)
		close_one(&o[i]);
	return status;
}

int cmd_entropy(int argc, char **argv)
{
	const char *name = NULL, *v;
	uint64_t bytes = 32, min_sources = 1;
	int raw = 0, do_list = 0, min_given = 0, i, status, rc;
	const qrt_source_backend *b;
	struct opened_ o;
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
		} else if (cli_is_opt(a, "--min-sources")) {
			if (!(v = cli_optarg(argc, argv, &i, "--min-sources")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &min_sources) || min_sources < 1 ||
			    min_sources > QRT_POOL_MAX)
				return cli_usage_error("--min-sources wants 1 to %u, got '%s'",
						       (unsigned)QRT_POOL_MAX, v);
			min_given = 1;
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
		return run_pool(bytes, (uint32_t)min_sources);
	}
	if (min_given)
		return cli_usage_error("entropy: --min-sources is for --source pool");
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
