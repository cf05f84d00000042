/* SPDX-License-Identifier: MIT */
/* qrt mwc: print or stream multiply-with-carry outputs. */
#include <stdio.h>
#include <string.h>

#include "qrt/mwc.h"
#include "qrt/mwcx.h"
#include "cli.h"

static const char usage[] =
	"usage: qrt mwc [--mwcx] [--seed X:C | --seed64 S] [--count N]\n"
	"       qrt mwc [--mwcx] [--seed X:C | --seed64 S] --raw [--lanes] [--bytes N]\n"
	"Prints N outputs (default 10) in decimal, one per line, or with --raw\n"
	"writes little-endian 32-bit words until N bytes or until stdout closes.\n"
	"--lanes streams the 32-lane batch fill instead of the single generator\n"
	"(lane l starts 2^56*l steps after the seed; see qrt(1)).\n"
	"--mwcx uses the MWC with output mixing (qrt/mwcx.h, passes Crush)\n"
	"instead of the talk's generator.\n";

/* One of the two generators, chosen by --mwcx. */
struct gen {
	int mix;
	qrt_mwc m;
	qrt_mwcx x;
};

static uint32_t gen_next(struct gen *g)
{
	return g->mix ? qrt_mwcx_next(&g->x) : qrt_mwc_next(&g->m);
}

static int parse_seed(const char *s, struct gen *g)
{
	char buf[64];
	const char *colon = strchr(s, ':');
	uint32_t x, c;
	int rc;
	if (!colon || (size_t)(colon - s) >= sizeof buf)
		return cli_usage_error("--seed wants X:C, got '%s'", s);
	memcpy(buf, s, (size_t)(colon - s));
	buf[colon - s] = '\0';
	if (cli_parse_seed32(buf, &x) || cli_parse_seed32(colon + 1, &c))
		return cli_usage_error("--seed wants two 32-bit numbers X:C, got '%s'", s);
	rc = g->mix ? qrt_mwcx_seed(&g->x, x, c) : qrt_mwc_seed(&g->m, x, c);
	if (rc == QRT_ERANGE)
		return cli_usage_error("--seed: carry C must be below %u, got %u",
				       g->mix ? QRT_MWCX_A : QRT_MWC_A, c);
	if (rc)
		return cli_usage_error("--seed %s: %s (a fixed point of the generator)",
				       s, qrt_strerror(rc));
	return 0;
}

/* Whether uint32_t is stored least significant byte first. Asked of the
 * object representation at run time, so it needs no compiler macros; the
 * compiler folds it to a constant. */
static int host_little_endian(void)
{
	const uint32_t one = 1;
	unsigned char first;
	memcpy(&first, &one, 1);
	return first == 1;
}

/* Rewrites n words in place as little-endian bytes (big-endian hosts). */
static void words_to_le(uint32_t *w, size_t n)
{
	size_t i;
	for (i = 0; i < n; i++) {
		uint32_t v = w[i];
		unsigned char *p = (unsigned char *)&w[i];
		p[0] = (unsigned char)v;
		p[1] = (unsigned char)(v >> 8);
		p[2] = (unsigned char)(v >> 16);
		p[3] = (unsigned char)(v >> 24);
	}
}

static int stream_raw(struct gen *g, int use_lanes, int have_bytes, uint64_t bytes)
{
	/* 64 KiB: the batch fill's output stays in L2 between fill and write */
	enum { WORDS = 16384 };
	static uint32_t words[WORDS];
	qrt_mwc_lanes lanes;
	qrt_mwcx_lanes lanesx;
	int le = host_little_endian(), rc;
	size_t i;
	if (use_lanes && (g->mix ? qrt_mwcx_lanes_init(&lanesx, &g->x, QRT_MWC_KERNEL_AUTO)
				 : qrt_mwc_lanes_init(&lanes, &g->m, QRT_MWC_KERNEL_AUTO)))
		return CLI_FAIL;
	for (;;) {
		size_t n = sizeof words, nw;
		if (have_bytes && bytes < n)
			n = (size_t)bytes;
		if (n == 0)
			return CLI_OK;
		nw = (n + 3) / 4;
		if (use_lanes && g->mix)
			qrt_mwcx_lanes_fill(&lanesx, words, nw);
		else if (use_lanes)
			qrt_mwc_lanes_fill(&lanes, words, nw);
		else if (g->mix)
			for (i = 0; i < nw; i++)
				words[i] = qrt_mwcx_next(&g->x);
		else
			for (i = 0; i < nw; i++)
				words[i] = qrt_mwc_next(&g->m);
		if (!le)
			words_to_le(words, nw);
		/* on a little-endian host the words already are the byte stream;
		 * a short last word contributes its low-order bytes first */
		if ((rc = cli_write_all(words, n)) != 0) /* reader closed the pipe: done */
			return rc == TOOL_CLOSED ? CLI_OK : CLI_FAIL;
		if (have_bytes)
			bytes -= n;
	}
}

int cmd_mwc(int argc, char **argv)
{
	struct gen g;
	const char *seed_arg = NULL;
	uint64_t count = 10, bytes = 0, s = 0;
	int raw = 0, lanes = 0, have_bytes = 0, have_count = 0, seeded = 0, i, rc;
	g.mix = 0;
	/* --mwcx may come after --seed: find it first */
	for (i = 1; i < argc; i++)
		if (!strcmp(argv[i], "--mwcx"))
			g.mix = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(a, "--seed")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed")))
				return CLI_USAGE;
			if (seeded++)
				return cli_usage_error("give one of --seed and --seed64, once");
			seed_arg = v;
		} else if (cli_is_opt(a, "--seed64")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed64")))
				return CLI_USAGE;
			if (seeded++)
				return cli_usage_error("give one of --seed and --seed64, once");
			if (cli_parse_seed64(v, &s))
				return cli_usage_error("--seed64 wants a 64-bit number, got '%s'", v);
		} else if (cli_is_opt(a, "--count")) {
			if (!(v = cli_optarg(argc, argv, &i, "--count")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &count))
				return cli_usage_error("--count wants a number, got '%s'", v);
			have_count = 1;
		} else if (cli_is_opt(a, "--bytes")) {
			if (!(v = cli_optarg(argc, argv, &i, "--bytes")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &bytes))
				return cli_usage_error("--bytes wants a number, got '%s'", v);
			have_bytes = 1;
		} else if (!strcmp(a, "--raw")) {
			raw = 1;
		} else if (!strcmp(a, "--lanes")) {
			lanes = 1;
		} else if (!strcmp(a, "--mwcx")) {
			/* handled above */
		} else {
			return cli_usage_error("mwc: unknown argument '%s' (try 'qrt mwc --help')", a);
		}
	}
	if (raw && have_count)
		return cli_usage_error("--count is for decimal output; use --bytes with --raw");
	if (!raw && have_bytes)
		return cli_usage_error("--bytes needs --raw");
	if (lanes && !raw)
		return cli_usage_error("--lanes needs --raw");
	qrt_mwc_seed64(&g.m, s);
	qrt_mwcx_seed64(&g.x, s);
	if (seed_arg && (rc = parse_seed(seed_arg, &g)))
		return rc;
	if (raw)
		return stream_raw(&g, lanes, have_bytes, bytes);
	while (count--)
		if (printf("%u\n", (unsigned)gen_next(&g)) < 0)
			return tool_stdout_failed();
	return fflush(stdout) ? tool_stdout_failed() : CLI_OK;
}
