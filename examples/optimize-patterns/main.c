/* SPDX-License-Identifier: MIT */
/*
 * optimize-patterns: regenerates lib/sampling/optimized_tables.c and
 * measures what the optimized patterns cost and win.
 *
 *   optimize-patterns tables OUT.c [SCALE [KEEP]]
 *       patterns for N = 4, 8, 16, 64, 256, 1024, 4096: qrt_optimize_local
 *       with restarts from the best of several Owen-scrambled Sobol',
 *       PMJ02 and CMJ sets (and, for N <= 16, Nelder-Mead from a jittered
 *       start too); the lower edge discrepancy ships. SCALE multiplies the
 *       time budgets. KEEP, a comma-separated list of sizes ("4,8,16,64"),
 *       keeps those tables as the library has them now (make
 *       optimized-tables keeps the talk's Nelder-Mead patterns at N <= 64:
 *       docs/discrepancy.md says why). A markdown summary goes to stdout.
 *   optimize-patterns cost DATA [SCALE]
 *       edge discrepancy reached against optimizer time for N = 256, 1024,
 *       4096 (one run each from the tables' start), as a markdown table on
 *       stdout and gnuplot data in DATA (seconds, discrepancy, and its
 *       ratio to the best of the other patterns: 100 seeds each of
 *       Sobol'-Owen, PMJ02, CMJ and jittered, and Hammersley), which the
 *       make target plots.
 *   optimize-patterns baseline N [SEEDS]
 *       the best and mean edge discrepancy over SEEDS seeds (default 100)
 *       of Sobol'-Owen, PMJ02, CMJ and jittered sets, and Hammersley's.
 *
 * Budgets are CPU seconds of this process (CLOCK_PROCESS_CPUTIME_ID): on a
 * machine shared with other jobs they say how much work went in.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common/tool.h"
#include "qrt/qrt.h"
#include "qrt/discrepancy.h"
#include "qrt/optimize.h"
#include "qrt/patterns.h"
#include "qrt/sequences.h"

static double cpu_seconds(void *ctx)
{
	struct timespec ts;
	(void)ctx;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void die(const char *what, int rc)
{
	fprintf(stderr, "optimize-patterns: %s: %s\n", what, qrt_strerror(rc));
	exit(1);
}

static void *xmalloc(size_t n)
{
	void *p = malloc(n);
	if (!p) {
		fprintf(stderr, "optimize-patterns: out of memory (%zu bytes)\n", n);
		exit(1);
	}
	return p;
}

static double edge(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_edge_topo_scratch_size(n);
	void *s = xmalloc(ss);
	double v = -1;
	int rc = qrt_discrepancy_edge_topo(p, n, s, ss, &v);
	free(s);
	if (rc)
		die("edge", rc);
	return v;
}

static double star(const double *p, size_t n)
{
	size_t ss = qrt_discrepancy_star2d_scratch_size(n);
	void *s = xmalloc(ss);
	double v = -1;
	int rc = qrt_discrepancy_star2d(p, n, s, ss, &v);
	free(s);
	if (rc)
		die("star", rc);
	return v;
}

/* ---- the patterns the optimized ones start from and are compared with ---- */

enum kind { K_SOBOL, K_PMJ02, K_CMJ, K_JITTER, K_HAMMERSLEY, NKIND };
static const char *kname[NKIND] = { "Sobol'-Owen", "PMJ02", "CMJ", "jittered", "Hammersley" };

static void grid_of(size_t n, uint32_t *nx, uint32_t *ny)
{
	uint32_t a = (uint32_t)sqrt((double)n);
	while (a > 1 && n % a)
		a--;
	*nx = a;
	*ny = (uint32_t)(n / a);
}

static void make(enum kind k, double *p, size_t n, uint64_t seed)
{
	uint32_t nx, ny;
	size_t i;
	int rc = 0;
	grid_of(n, &nx, &ny);
	switch (k) {
	case K_SOBOL:
		for (i = 0; i < 2 * n; i++)
			p[i] = qrt_sobol(i / 2, (unsigned)(i % 2), QRT_SCRAMBLE_OWEN, seed);
		break;
	case K_PMJ02: {
		size_t ss = qrt_pmj02_scratch_size(n);
		void *s = xmalloc(ss);
		rc = qrt_pmj02(p, n, seed, s, ss);
		free(s);
		break;
	}
	case K_CMJ:
		rc = qrt_pattern_cmj(p, nx, ny, seed);
		break;
	case K_JITTER:
		rc = qrt_pattern_jitter(p, nx, ny, seed);
		break;
	default:
		for (i = 0; i < n && !rc; i++)
			rc = qrt_hammersley(i, n, 2, QRT_SCRAMBLE_NONE, 0, p + 2 * i);
		break;
	}
	if (rc)
		die(kname[k], rc);
}

/* The best of `seeds` seeds (1000, 1001, ...) of kind k: into p, seed and
 * value out. */
static double best_of(enum kind k, size_t n, unsigned seeds, double *p, uint64_t *seed,
		      double *mean)
{
	double *q = xmalloc(2 * n * sizeof *q), best = HUGE_VAL, sum = 0;
	unsigned s, ns = k == K_HAMMERSLEY ? 1 : seeds;
	for (s = 0; s < ns; s++) {
		double v;
		make(k, q, n, 1000 + s);
		v = edge(q, n);
		sum += v;
		if (v < best) {
			best = v;
			*seed = 1000 + s;
			memcpy(p, q, 2 * n * sizeof *q);
		}
	}
	free(q);
	if (mean)
		*mean = sum / ns;
	return best;
}

/* ---- one optimization run ---------------------------------------------------- */

#define NCHK 12
static const double chk[NCHK] = { 0.1, 0.3, 1, 3, 10, 30, 60, 100, 300, 600, 1000, 3000 };

struct trace {
	double at[NCHK]; /* best at each checkpoint */
	FILE *data;      /* (seconds, best, ratio) lines */
	double last;
};

static void local(const double *start, size_t n, double seconds, uint64_t seed, double *out,
		  struct qrt_opt_local_status *st)
{
	struct qrt_opt_local_params p;
	size_t ss = qrt_optimize_local_scratch_size(n, 0);
	void *s = xmalloc(ss);
	int rc;
	memset(&p, 0, sizeof p);
	p.n = n;
	p.start = start;
	p.max_seconds = seconds;
	p.clock = cpu_seconds;
	p.seed = seed;
	p.step = 0.5;
	rc = qrt_optimize_local(&p, out, s, ss, st);
	free(s);
	if (rc)
		die("qrt_optimize_local", rc);
}

static void nelder_mead(size_t n, double seconds, uint64_t seed, double *out,
			struct qrt_opt_status *st)
{
	struct qrt_opt_params p;
	double *start = xmalloc(2 * n * sizeof *start);
	size_t ss = qrt_optimize_scratch_size(n, QRT_OPT_EDGE);
	void *s = xmalloc(ss);
	int rc;
	make(K_JITTER, start, n, seed);
	memset(&p, 0, sizeof p);
	p.n = n;
	p.metric = QRT_OPT_EDGE;
	p.max_seconds = seconds;
	p.clock = cpu_seconds;
	p.seed = seed;
	p.start = start;
	rc = qrt_optimize(&p, out, s, ss, st);
	free(s);
	free(start);
	if (rc)
		die("qrt_optimize", rc);
}

/* ---- tables ----------------------------------------------------------------------- */

#define NT 7
static const size_t sizes[NT] = { 4, 8, 16, 64, 256, 1024, 4096 };
/* CPU seconds per restart, restarts, Nelder-Mead seconds (0: none): about
 * 32 minutes in all */
static const double secs[NT] = { 3, 5, 10, 30, 60, 150, 600 };
static const unsigned restarts[NT] = { 3, 3, 3, 2, 2, 2, 2 };
static const double nm_secs[NT] = { 10, 20, 30, 0, 0, 0, 0 };

static unsigned start_seeds(size_t n)
{
	return n <= 1024 ? 16 : 8;
}

struct result {
	double *pts;
	double edge, star, l2, seconds, start_value;
	uint64_t evals, seed, kept, sweeps;
	const char *method, *start;
	uint64_t start_seed;
};

/* The starts, best first: the best of several seeds of each of Sobol'-Owen,
 * PMJ02 and CMJ. */
static void starts(size_t n, double *p[3], double v[3], uint64_t s[3], enum kind k[3])
{
	enum kind order[3] = { K_SOBOL, K_PMJ02, K_CMJ };
	int i, j;
	for (i = 0; i < 3; i++) {
		k[i] = order[i];
		v[i] = best_of(order[i], n, start_seeds(n), p[i], &s[i], NULL);
	}
	for (i = 0; i < 3; i++) /* sort by value */
		for (j = i + 1; j < 3; j++)
			if (v[j] < v[i]) {
				double tv = v[i], *tp = p[i];
				uint64_t ts = s[i];
				enum kind tk = k[i];
				v[i] = v[j];
				p[i] = p[j];
				s[i] = s[j];
				k[i] = k[j];
				v[j] = tv;
				p[j] = tp;
				s[j] = ts;
				k[j] = tk;
			}
}

static void optimize_size(int t, double scale, struct result *r)
{
	size_t n = sizes[t];
	double *sp[3], sv[3], *out = xmalloc(2 * n * sizeof *out);
	uint64_t ss[3];
	enum kind sk[3];
	unsigned k;
	for (k = 0; k < 3; k++)
		sp[k] = xmalloc(2 * n * sizeof *sp[k]);
	starts(n, sp, sv, ss, sk);
	r->pts = xmalloc(2 * n * sizeof *r->pts);
	r->edge = HUGE_VAL;
	r->seconds = 0;
	for (k = 0; k < restarts[t]; k++) {
		struct qrt_opt_local_status st;
		unsigned from = k % 3;
		local(sp[from], n, secs[t] * scale, k + 1, out, &st);
		r->seconds += st.seconds;
		fprintf(stderr, "N=%zu restart %u from %s seed %llu (%.6f): %.6f after %.0f s, "
				"%llu moves, %llu kept, %llu sweeps\n",
			n, k, kname[sk[from]], (unsigned long long)ss[from], sv[from], st.best,
			st.seconds, (unsigned long long)st.moves, (unsigned long long)st.accepted,
			(unsigned long long)st.sweeps);
		if (st.best < r->edge) {
			r->edge = st.best;
			memcpy(r->pts, out, 2 * n * sizeof *out);
			r->evals = st.moves;
			r->kept = st.accepted;
			r->sweeps = st.sweeps;
			r->seed = k + 1;
			r->method = "local moves";
			r->start = kname[sk[from]];
			r->start_seed = ss[from];
			r->start_value = sv[from];
		}
	}
	if (nm_secs[t] > 0) {
		struct qrt_opt_status st;
		nelder_mead(n, nm_secs[t] * scale, 1, out, &st);
		r->seconds += st.seconds;
		fprintf(stderr, "N=%zu Nelder-Mead: %.6f after %.0f s\n", n, st.best, st.seconds);
		if (st.best < r->edge) {
			r->edge = st.best;
			memcpy(r->pts, out, 2 * n * sizeof *out);
			r->evals = st.evals;
			r->kept = st.restarts;
			r->sweeps = 0;
			r->seed = 1;
			r->method = "Nelder-Mead";
			r->start = kname[K_JITTER];
			r->start_seed = 1;
			make(K_JITTER, out, n, 1);
			r->start_value = edge(out, n);
		}
	}
	/* what ships is measured again by the library's own code */
	r->edge = edge(r->pts, n);
	r->star = star(r->pts, n);
	qrt_discrepancy_l2(QRT_L2_STAR, r->pts, n, 2, &r->l2, NULL);
	for (k = 0; k < 3; k++)
		free(sp[k]);
	free(out);
}

/* The library's current table for size t, as it is. */
static void keep_size(int t, struct result *r)
{
	size_t n = sizes[t];
	const double *p;
	struct qrt_optimized_info info;
	if (qrt_optimized_pattern(n, &p, &info))
		die("no current table to keep", QRT_EINVAL);
	r->pts = xmalloc(2 * n * sizeof *r->pts);
	memcpy(r->pts, p, 2 * n * sizeof *p);
	r->edge = edge(r->pts, n);
	r->star = star(r->pts, n);
	qrt_discrepancy_l2(QRT_L2_STAR, r->pts, n, 2, &r->l2, NULL);
	r->seconds = info.seconds;
	r->evals = info.evals;
	r->seed = info.seed;
	r->kept = r->sweeps = 0;
	r->method = "kept";
	r->start = "the current table";
	r->start_seed = info.seed;
	r->start_value = r->edge;
}

static int kept(const char *keep, size_t n)
{
	const char *c = keep;
	while (c && *c) {
		char *end;
		unsigned long v = strtoul(c, &end, 10);
		if (end == c)
			break;
		if (v == n)
			return 1;
		c = *end == ',' ? end + 1 : end;
	}
	return 0;
}

static int tables(const char *path, double scale, const char *keep)
{
	static struct result r[NT];
	size_t k, i;
	FILE *f;
	for (k = 0; k < NT; k++) {
		if (kept(keep, sizes[k]))
			keep_size((int)k, &r[k]);
		else
			optimize_size((int)k, scale, &r[k]);
	}
	f = fopen(path, "w");
	if (!f) {
		perror(path);
		return 1;
	}
	fprintf(f, "/* SPDX-License-Identifier: MIT */\n"
		   "/* Generated by `make optimized-tables` (examples/optimize-patterns/main.c);\n"
		   " * do not edit. Edge-discrepancy-optimized patterns: see qrt/optimized.h. */\n"
		   "#include \"qrt/optimized.h\"\n\n");
	for (k = 0; k < NT; k++) {
		fprintf(f, "static const double pts%zu[%zu] = {\n", sizes[k], 2 * sizes[k]);
		for (i = 0; i < sizes[k]; i++)
			fprintf(f, "\t%.17g, %.17g,\n", r[k].pts[2 * i], r[k].pts[2 * i + 1]);
		fprintf(f, "};\n\n");
	}
	fprintf(f, "static const struct {\n\tconst double *pts;\n\tstruct qrt_optimized_info info;\n"
		   "} table[] = {\n");
	for (k = 0; k < NT; k++)
		fprintf(f, "\t{ pts%zu, { %zu, %.17g, %.17g, %.1f, %llu, %llu } },\n", sizes[k],
			sizes[k], r[k].edge, r[k].star, r[k].seconds, (unsigned long long)r[k].evals,
			(unsigned long long)r[k].seed);
	fprintf(f, "};\n\n"
		   "#define NTABLES (sizeof table / sizeof table[0])\n\n"
		   "int qrt_optimized_pattern(size_t n, const double **pts,\n"
		   "\t\t\t  struct qrt_optimized_info *info)\n{\n"
		   "\tsize_t i;\n"
		   "\tif (!pts)\n\t\treturn QRT_EINVAL;\n"
		   "\tfor (i = 0; i < NTABLES; i++)\n"
		   "\t\tif (table[i].info.n == n) {\n"
		   "\t\t\t*pts = table[i].pts;\n"
		   "\t\t\tif (info)\n\t\t\t\t*info = table[i].info;\n"
		   "\t\t\treturn 0;\n\t\t}\n"
		   "\treturn QRT_EINVAL;\n}\n\n"
		   "size_t qrt_optimized_sizes(size_t *sizes, size_t max)\n{\n"
		   "\tsize_t i;\n"
		   "\tfor (i = 0; sizes && i < max && i < NTABLES; i++)\n"
		   "\t\tsizes[i] = table[i].info.n;\n"
		   "\treturn NTABLES;\n}\n");
	if (fclose(f))
		return 1;
	printf("| N | edge | star | L2-star | method | start (edge) | optimizer CPU time (s) | "
	       "moves or evaluations | kept moves | exact sweeps |\n"
	       "|---|---|---|---|---|---|---|---|---|---|\n");
	for (k = 0; k < NT; k++)
		printf("| %zu | %.6f | %.6f | %.6f | %s | %s seed %llu (%.6f) | %.0f | %llu | %llu | "
		       "%llu |\n",
		       sizes[k], r[k].edge, r[k].star, r[k].l2, r[k].method, r[k].start,
		       (unsigned long long)r[k].start_seed, r[k].start_value, r[k].seconds,
		       (unsigned long long)r[k].evals, (unsigned long long)r[k].kept,
		       (unsigned long long)r[k].sweeps);
	return 0;
}

/* ---- cost: discrepancy reached against time ---------------------------------------- */

static double best_other(size_t n, const char **which)
{
	double *p = xmalloc(2 * n * sizeof *p), best = HUGE_VAL;
	int k;
	for (k = 0; k < NKIND; k++) {
		uint64_t seed;
		double v = best_of((enum kind)k, n, 100, p, &seed, NULL);
		if (v < best) {
			best = v;
			*which = kname[k];
		}
	}
	free(p);
	return best;
}

struct trace_ratio {
	struct trace tr;
	double ref;
};

static void record_ratio(void *ctx, const struct qrt_opt_local_status *st)
{
	/* The tracked value after a kept move, not st->best: that is updated
	 * only at the exact sweeps, which with every line tracked (N up to
	 * about 1100) come every 4096 kept moves, so it drew steps. The
	 * tracked value is exact after each kept move (the untracked lines lie
	 * below it; tests/test_optimize_local.c checks it against the sweep)
	 * and never rises. */
	struct trace_ratio *t = ctx;
	double v = st->current;
	int k;
	for (k = 0; k < NCHK; k++)
		if (st->seconds <= chk[k] && v < t->tr.at[k])
			t->tr.at[k] = v;
	if (v < t->tr.last) {
		fprintf(t->tr.data, "%.4f %.9f %.6f\n", st->seconds, v, v / t->ref);
		t->tr.last = v;
	}
}

static int cost(const char *data, double scale)
{
	static const size_t cn[3] = { 256, 1024, 4096 };
	static const double cs[3] = { 60, 150, 600 };
	struct trace_ratio tr[3];
	double start_v[3];
	const char *which[3];
	FILE *f = fopen(data, "w");
	int t, k;
	if (!f) {
		perror(data);
		return 1;
	}
	for (t = 0; t < 3; t++) {
		size_t n = cn[t];
		double *sp[3], sv[3], *out = xmalloc(2 * n * sizeof *out);
		uint64_t ss[3];
		enum kind sk[3];
		struct qrt_opt_local_params p;
		struct qrt_opt_local_status st;
		size_t scr = qrt_optimize_local_scratch_size(n, 0);
		void *s = xmalloc(scr);
		int rc;
		for (k = 0; k < 3; k++)
			sp[k] = xmalloc(2 * n * sizeof *sp[k]);
		tr[t].ref = best_other(n, &which[t]);
		starts(n, sp, sv, ss, sk);
		start_v[t] = sv[0];
		for (k = 0; k < NCHK; k++)
			tr[t].tr.at[k] = HUGE_VAL;
		tr[t].tr.data = f;
		tr[t].tr.last = sv[0];
		fprintf(f, "# N = %zu from %s seed %llu; best other pattern %s %.9f\n", n,
			kname[sk[0]], (unsigned long long)ss[0], which[t], tr[t].ref);
		fprintf(f, "0.01 %.9f %.6f\n", sv[0], sv[0] / tr[t].ref);
		memset(&p, 0, sizeof p);
		p.n = n;
		p.start = sp[0];
		p.max_seconds = cs[t] * scale;
		p.clock = cpu_seconds;
		p.seed = 1;
		p.step = 0.5;
		p.progress = record_ratio;
		p.progress_ctx = &tr[t];
		if ((rc = qrt_optimize_local(&p, out, s, scr, &st)))
			die("qrt_optimize_local", rc);
		fprintf(f, "%.4f %.9f %.6f\n\n\n", st.seconds, st.best, st.best / tr[t].ref);
		fprintf(stderr, "cost N=%zu: %.6f -> %.6f in %.0f s (best other %s %.6f)\n", n, sv[0],
			st.best, st.seconds, which[t], tr[t].ref);
		for (k = 1; k < NCHK; k++) /* a checkpoint with no gain keeps the best before */
			if (tr[t].tr.at[k] > tr[t].tr.at[k - 1])
				tr[t].tr.at[k] = tr[t].tr.at[k - 1];
		for (k = 0; k < 3; k++)
			free(sp[k]);
		free(out);
		free(s);
	}
	if (fclose(f))
		return 1;
	printf("| optimizer CPU time (s) | N = 256 | N = 1024 | N = 4096 |\n|---|---|---|---|\n");
	printf("| best other pattern | %.6f (%s) | %.6f (%s) | %.6f (%s) |\n", tr[0].ref, which[0],
	       tr[1].ref, which[1], tr[2].ref, which[2]);
	printf("| 0 (start) | %.6f | %.6f | %.6f |\n", start_v[0], start_v[1], start_v[2]);
	for (k = 0; k < NCHK; k++) {
		if (chk[k] > cs[2] * scale)
			break;
		printf("| %g |", chk[k]);
		for (t = 0; t < 3; t++) {
			if (chk[k] > cs[t] * scale || tr[t].tr.at[k] == HUGE_VAL)
				printf(" |");
			else
				printf(" %.6f (%+.1f%%) |", tr[t].tr.at[k],
				       100 * (tr[t].tr.at[k] / tr[t].ref - 1));
		}
		printf("\n");
	}
	return 0;
}

/* ---- baseline ------------------------------------------------------------------------- */

static int baseline(size_t n, unsigned seeds)
{
	double *p = xmalloc(2 * n * sizeof *p), mean;
	int k;
	printf("| N | pattern | best edge (over %u seeds) | mean | seed of the best |\n"
	       "|---|---|---|---|---|\n",
	       seeds);
	for (k = 0; k < NKIND; k++) {
		uint64_t seed = 0;
		double b = best_of((enum kind)k, n, seeds, p, &seed, &mean);
		printf("| %zu | %s | %.6f | %.6f | %llu |\n", n, kname[k], b, mean,
		       (unsigned long long)seed);
		fflush(stdout);
	}
	free(p);
	return 0;
}

int main(int argc, char **argv)
{
	double scale = 1.0;
	uint64_t n = 0, seeds = 100;
	tool_begin("optimize-patterns");
	if (argc >= 3 && argc <= 5 && !strcmp(argv[1], "tables") &&
	    (argc <= 3 || (!tool_parse_double(argv[3], &scale) && scale > 0)))
		return tables(argv[2], scale, argc == 5 ? argv[4] : NULL);
	if (argc >= 3 && !strcmp(argv[1], "cost") &&
	    (argc <= 3 || (!tool_parse_double(argv[3], &scale) && scale > 0)))
		return cost(argv[2], scale);
	if (argc >= 3 && !strcmp(argv[1], "baseline") && !tool_parse_u64(argv[2], TOOL_DEC, &n) &&
	    n >= 2 && n <= QRT_PMJ02_MAX_POINTS &&
	    (argc <= 3 || (!tool_parse_u64(argv[3], TOOL_DEC, &seeds) && seeds >= 1 &&
			   seeds <= 100000)))
		return baseline((size_t)n, (unsigned)seeds);
	fprintf(stderr, "usage: optimize-patterns tables OUT.c [SCALE [KEEP]] | cost DATA [SCALE] | "
			"baseline N [SEEDS]\n");
	return 2;
}
