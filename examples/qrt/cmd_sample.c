/* SPDX-License-Identifier: MIT */
/* qrt sample: print a point set or sequence, one point per line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qrt/qrt.h"
#include "cli.h"

static const char usage[] =
	"usage: qrt sample METHOD -n N [-d D] [--seed S] [--scramble none|permute|owen]\n"
	"       qrt sample poisson [--radius R] [-n N] [--method grid|dart|boundary] [--toroidal]\n"
	"       qrt sample bestcandidate -n N [--candidates K] [--toroidal]\n"
	"METHOD: random jitter nrooks cmj poisson bestcandidate hammersley halton\n"
	"        sobol pmj02 optimized. Prints N points, one per line, coordinates\n"
	"        with %.17g. optimized: the shipped edge-discrepancy-optimized\n"
	"        tables (qrt/optimized.h), for the N they exist for.\n"
	"jitter and cmj use an nx x ny grid with nx*ny = N (nx the largest divisor\n"
	"of N not above sqrt(N)); nrooks with -d above 2 is a Latin hypercube.\n";

enum method { M_RANDOM, M_JITTER, M_NROOKS, M_CMJ, M_POISSON, M_BEST, M_HAMMERSLEY,
	      M_HALTON, M_SOBOL, M_PMJ02, M_OPTIMIZED, M_COUNT };
static const char *const names[M_COUNT] = { "random", "jitter", "nrooks", "cmj", "poisson",
					    "bestcandidate", "hammersley", "halton", "sobol",
					    "pmj02", "optimized" };
/* most dimensions per method */
static const unsigned maxdim[M_COUNT] = { 1024, 2, 64, 2, 2, 2, QRT_HAMMERSLEY_MAX_DIM,
					  QRT_HALTON_MAX_DIM, QRT_SOBOL_MAX_DIM, 2, 2 };

static int print_points(const double *p, size_t n, unsigned d)
{
	size_t i;
	unsigned t;
	for (i = 0; i < n; i++)
		for (t = 0; t < d; t++)
			if (printf(t + 1 < d ? "%.17g " : "%.17g\n", p[i * d + t]) < 0)
				return tool_stdout_failed();
	return fflush(stdout) ? tool_stdout_failed() : CLI_OK;
}

static int fail(const char *what, int rc)
{
	fprintf(stderr, "qrt: %s: %s\n", what, qrt_strerror(rc));
	return CLI_FAIL;
}

/* The sequences (random, halton, hammersley, sobol) are computed point by
 * point, so they stream: at most STREAM_DOUBLES coordinates are held at a
 * time, and -n is limited only by the sequence's own index range. */
#define STREAM_DOUBLES 8192u

static int streams(int m)
{
	return m == M_RANDOM || m == M_HALTON || m == M_HAMMERSLEY || m == M_SOBOL;
}

static int stream_points(int m, uint64_t n, unsigned d, int scramble, uint64_t seed)
{
	double buf[STREAM_DOUBLES];
	uint64_t per = STREAM_DOUBLES / d, k = 0;
	qrt_mwc g;
	int rc = 0;
	qrt_mwc_seed64(&g, seed);
	while (k < n) {
		uint64_t c = n - k < per ? n - k : per, j;
		unsigned t;
		for (j = 0; j < c && !rc; j++) {
			double *p = buf + j * d;
			switch (m) {
			case M_RANDOM:
				for (t = 0; t < d; t++)
					p[t] = qrt_mwc_double(&g);
				break;
			case M_HALTON:
				rc = qrt_halton(k + j, d, scramble, seed, p);
				break;
			case M_HAMMERSLEY:
				rc = qrt_hammersley(k + j, n, d, scramble, seed, p);
				break;
			default: /* M_SOBOL */
				for (t = 0; t < d; t++)
					p[t] = qrt_sobol(k + j, t, scramble, seed);
				break;
			}
		}
		if (rc)
			return k ? fail(names[m], rc)
				 : cli_usage_error("sample %s: %s for these arguments", names[m],
						   qrt_strerror(rc));
		if ((rc = print_points(buf, (size_t)c, d)) != 0)
			return rc;
		k += c;
	}
	return CLI_OK;
}

static void grid_of(uint64_t n, uint32_t *nx, uint32_t *ny)
{
	uint32_t a = (uint32_t)sqrt((double)n);
	while ((uint64_t)a * a > n)
		a--;
	while (a > 1 && n % a)
		a--;
	*nx = a ? a : 1;
	*ny = (uint32_t)(n / *nx);
}

int cmd_sample(int argc, char **argv)
{
	uint64_t n = 0, seed = 0, dd = 2;
	uint32_t cand = 0;
	double radius = 0.0;
	int have_n = 0, have_d = 0, have_r = 0, scramble = -1, torus = 0, pmethod = -1;
	int i, m, rc = 0;
	double *p = NULL;
	void *scratch = NULL;
	unsigned d;
	if (argc < 2)
		return cli_usage_error("sample: which METHOD? (try 'qrt sample --help')");
	if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		fputs(usage, stdout);
		return CLI_OK;
	}
	for (m = 0; m < M_COUNT; m++)
		if (!strcmp(argv[1], names[m]))
			break;
	if (m == M_COUNT)
		return cli_usage_error("sample: unknown method '%s' (random, jitter, nrooks, cmj, "
				       "poisson, bestcandidate, hammersley, halton, sobol, pmj02, optimized)",
				       argv[1]);
	for (i = 2; i < argc; i++) {
		const char *a = argv[i], *v;
		if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
			fputs(usage, stdout);
			return CLI_OK;
		} else if (cli_is_opt(a, "-n")) {
			if (!(v = cli_optarg(argc, argv, &i, "-n")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &n) || n == 0)
				return cli_usage_error("-n wants a point count of at least 1, got '%s'", v);
			have_n = 1;
		} else if (cli_is_opt(a, "-d")) {
			if (!(v = cli_optarg(argc, argv, &i, "-d")))
				return CLI_USAGE;
			if (cli_parse_u64(v, &dd) || dd == 0)
				return cli_usage_error("-d wants a dimension of at least 1, got '%s'", v);
			have_d = 1;
		} else if (cli_is_opt(a, "--seed")) {
			if (!(v = cli_optarg(argc, argv, &i, "--seed")))
				return CLI_USAGE;
			if (cli_parse_seed64(v, &seed))
				return cli_usage_error("--seed wants a 64-bit number, got '%s'", v);
		} else if (cli_is_opt(a, "--scramble")) {
			if (!(v = cli_optarg(argc, argv, &i, "--scramble")))
				return CLI_USAGE;
			if (!strcmp(v, "none"))
				scramble = QRT_SCRAMBLE_NONE;
			else if (!strcmp(v, "permute"))
				scramble = QRT_SCRAMBLE_PERMUTE;
			else if (!strcmp(v, "owen"))
				scramble = QRT_SCRAMBLE_OWEN;
			else
				return cli_usage_error("--scramble wants none, permute or owen, got '%s'", v);
		} else if (cli_is_opt(a, "--radius")) {
			if (!(v = cli_optarg(argc, argv, &i, "--radius")))
				return CLI_USAGE;
			if (cli_parse_double(v, &radius))
				return cli_usage_error("--radius wants a number, got '%s'", v);
			if (!(radius >= 0x1p-24 && radius <= 0.5))
				return cli_usage_error("--radius must be in [2^-24, 0.5], got '%s'", v);
			have_r = 1;
		} else if (cli_is_opt(a, "--method")) {
			if (!(v = cli_optarg(argc, argv, &i, "--method")))
				return CLI_USAGE;
			if (!strcmp(v, "grid"))
				pmethod = QRT_POISSON_GRID;
			else if (!strcmp(v, "dart"))
				pmethod = QRT_POISSON_DART;
			else if (!strcmp(v, "boundary"))
				pmethod = QRT_POISSON_BOUNDARY;
			else
				return cli_usage_error("--method wants grid, dart or boundary, got '%s'", v);
		} else if (cli_is_opt(a, "--candidates")) {
			if (!(v = cli_optarg(argc, argv, &i, "--candidates")))
				return CLI_USAGE;
			if (cli_parse_u32(v, &cand) || cand == 0)
				return cli_usage_error("--candidates wants a count of at least 1, got '%s'", v);
		} else if (!strcmp(a, "--toroidal")) {
			torus = 1;
		} else {
			return cli_usage_error("sample: unknown argument '%s' (try 'qrt sample --help')", a);
		}
	}
	if (m == M_POISSON ? !have_n && !have_r : !have_n)
		return cli_usage_error(m == M_POISSON ? "sample poisson: give --radius R and/or -n N"
						      : "sample %s: give -n N", names[m]);
	if (have_r && m != M_POISSON)
		return cli_usage_error("--radius is for poisson only");
	if ((torus && m != M_POISSON && m != M_BEST) || (pmethod >= 0 && m != M_POISSON) ||
	    (cand && m != M_BEST))
		return cli_usage_error("--toroidal, --method and --candidates belong to poisson / bestcandidate");
	if (scramble >= 0 && m != M_HALTON && m != M_HAMMERSLEY && m != M_SOBOL)
		return cli_usage_error("--scramble is for halton, hammersley and sobol");
	if (scramble < 0)
		scramble = QRT_SCRAMBLE_NONE;
	if (dd > maxdim[m])
		return cli_usage_error("sample %s: -d %llu is above the maximum %u", names[m],
				       (unsigned long long)dd, maxdim[m]);
	if (maxdim[m] == 2 && have_d && dd != 2)
		return cli_usage_error("sample %s: 2D only (-d 2)", names[m]);
	d = (unsigned)dd;
	if (m == M_POISSON && !have_r) {
		/* dart throwing saturates near 0.70/r^2 points on the unit square:
		 * this radius leaves room for about 1.5 N, so N is reached */
		radius = 0.68 / sqrt((double)n);
		if (radius > 0.5)
			radius = 0.5;
		if (pmethod < 0)
			pmethod = QRT_POISSON_DART;
	}
	if (m == M_POISSON && pmethod < 0)
		pmethod = QRT_POISSON_GRID;
	if (m == M_POISSON && !have_n) {
		/* disks of radius r/2 around the points fit in the square grown by r/2 */
		double cap = 4.0 * (1.0 + radius) * (1.0 + radius) / (3.14159 * radius * radius) + 2;
		n = (uint64_t)cap;
	}
	if (m == M_SOBOL && n - 1 > QRT_SOBOL_MAX_INDEX)
		return cli_usage_error("sample sobol: -n %llu is above the %llu points of the sequence",
				       (unsigned long long)n,
				       (unsigned long long)QRT_SOBOL_MAX_INDEX + 1);
	if (streams(m))
		return stream_points(m, n, d, scramble, seed);
	if (n > (UINT64_C(1) << 30) || n * d > (UINT64_C(1) << 31))
		return cli_usage_error("sample: -n %llu is too many points", (unsigned long long)n);
	p = malloc((size_t)n * d * sizeof *p);
	if (!p)
		return fail("sample", QRT_ENOSPC);
	switch (m) { /* the whole set at once (the sequences streamed above) */
	case M_JITTER:
	case M_CMJ: {
		uint32_t nx, ny;
		if (n > (UINT64_C(1) << 31)) {
			rc = QRT_EINVAL;
			break;
		}
		grid_of(n, &nx, &ny);
		rc = m == M_JITTER ? qrt_pattern_jitter(p, nx, ny, seed) :
				     qrt_pattern_cmj(p, nx, ny, seed);
		break;
	}
	case M_NROOKS:
		rc = d == 2 ? qrt_pattern_nrooks(p, (size_t)n, seed) :
			      qrt_pattern_latin(p, (size_t)n, d, seed);
		break;
	case M_POISSON: {
		qrt_poisson_params pp;
		size_t bytes, got;
		pp.radius = radius;
		pp.method = pmethod;
		pp.toroidal = torus;
		pp.attempts = pmethod == QRT_POISSON_DART && !have_r ? 100000u : 0u;
		pp.seed = seed;
		if ((rc = qrt_poisson_scratch_size(&pp, (size_t)n, &bytes)) != 0)
			break;
		if (!(scratch = malloc(bytes ? bytes : 1))) {
			rc = QRT_ENOSPC;
			break;
		}
		if ((rc = qrt_poisson(&pp, p, (size_t)n, 0, &got, scratch, bytes)) != 0)
			break;
		if (have_n && !have_r && got < n) {
			fprintf(stderr, "qrt: sample poisson: only %zu of %llu points fit\n", got,
				(unsigned long long)n);
			free(scratch);
			free(p);
			return CLI_FAIL;
		}
		n = got;
		break;
	}
	case M_BEST: {
		size_t bytes = qrt_bestcandidate_scratch_size((size_t)n);
		if (!bytes) {
			rc = QRT_EINVAL;
			break;
		}
		if (!(scratch = malloc(bytes))) {
			rc = QRT_ENOSPC;
			break;
		}
		rc = qrt_bestcandidate(p, (size_t)n, cand, torus, seed, scratch, bytes);
		break;
	}
	case M_OPTIMIZED: {
		const double *t;
		size_t have[16], nh = qrt_optimized_sizes(have, 16), k;
		if (qrt_optimized_pattern((size_t)n, &t, NULL)) {
			free(p);
			fprintf(stderr, "qrt: sample optimized: no table for -n %llu; there are",
				(unsigned long long)n);
			for (k = 0; k < nh && k < 16; k++)
				fprintf(stderr, " %zu", have[k]);
			fputc('\n', stderr);
			return CLI_USAGE;
		}
		memcpy(p, t, (size_t)n * 2 * sizeof *p);
		break;
	}
	default: { /* M_PMJ02 */
		size_t bytes = qrt_pmj02_scratch_size((size_t)n);
		if (!bytes) {
			free(p);
			return cli_usage_error("sample pmj02: -n must be 1..%u",
					       (unsigned)QRT_PMJ02_MAX_POINTS);
		}
		if (!(scratch = malloc(bytes))) {
			rc = QRT_ENOSPC;
			break;
		}
		rc = qrt_pmj02(p, (size_t)n, seed, scratch, bytes);
		break;
	}
	}
	free(scratch);
	if (rc) {
		free(p);
		if (rc == QRT_EINVAL || rc == QRT_ERANGE)
			return cli_usage_error("sample %s: %s for these arguments", names[m],
					       qrt_strerror(rc));
		return fail(names[m], rc);
	}
	rc = print_points(p, (size_t)n, d);
	free(p);
	return rc;
}
