/* SPDX-License-Identifier: MIT */
/* qrt-selftest: the table and the JSON report (schema in qrt-selftest(1)). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "qrt/qrt.h"
#include "selftest.h"

void json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (; s && *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			fprintf(f, "\\%c", c);
		else if (c < 0x20)
			fprintf(f, "\\u%04x", c);
		else
			fputc(c, f);
	}
	fputc('"', f);
}

static void json_num(FILE *f, double v)
{
	if (v != v || v == HUGE_VAL || v == -HUGE_VAL)
		fputs("null", f);
	else
		fprintf(f, "%.6g", v);
}

static void json_row(FILE *f, const struct row *r)
{
	const struct assessment *a = r->a;
	int e, i;
	static const char *const fips_keys[QRT_FIPS_NTESTS] = {
		"monobit", "poker", "runs", "long_run", "continuous"
	};

	fprintf(f, "    {\"name\": ");
	json_string(f, r->name);
	fprintf(f, ", \"status\": \"%s\", \"reason\": ", r->status);
	json_string(f, r->reason);
	fprintf(f, ", \"startup\": \"%s\", \"sample_bits\": %u, \"claimed_h\": ",
		r->startup, r->sample_bits);
	if (r->claimed < 0)
		fputs("null", f);
	else
		json_num(f, r->claimed);
	fprintf(f, ", \"estimated_h\": ");
	if (a && a->h_min_est >= 0)
		json_num(f, a->h_min);
	else
		fputs("null", f);
	fprintf(f, ", \"estimator\": ");
	if (a && a->h_min_est >= 0)
		json_string(f, qrt_sp90b_name(a->h_min_est));
	else
		fputs("null", f);
	fprintf(f, ", \"health_failures\": %llu, \"samples\": %llu, \"seconds\": ",
		r->health_failures, r->samples);
	json_num(f, r->seconds);
	fprintf(f, ", \"bytes_per_second\": ");
	json_num(f, r->bytes_per_second);
	if (a) {
		fprintf(f, ",\n     \"estimators\": {");
		for (e = 0; e < QRT_SP90B_NEST; e++) {
			fprintf(f, "%s\"%s\": ", e ? ", " : "", qrt_sp90b_name(e));
			if (a->est_rc[e] == 0)
				json_num(f, a->est_h[e]);
			else
				fputs("null", f);
		}
		fprintf(f, "}, \"est_samples\": %zu, \"est_bits\": %u,\n     \"fips\": {\"blocks\": %llu, \"successes\": %llu, \"failures\": %llu",
			a->est_samples, a->est_bits,
			(unsigned long long)a->fips.blocks,
			(unsigned long long)a->fips.successes,
			(unsigned long long)a->fips.failures);
		for (i = 0; i < QRT_FIPS_NTESTS; i++)
			fprintf(f, ", \"%s\": %llu", fips_keys[i],
				(unsigned long long)a->fips.fail[i]);
		fprintf(f, ", \"ok\": %s},\n     \"ent\": ", a->fips_ok ? "true" : "false");
		if (a->ent_rc == 0) {
			fprintf(f, "{\"bytes\": %llu, \"entropy\": ",
				(unsigned long long)a->ent.samples);
			json_num(f, a->ent.entropy);
			fprintf(f, ", \"chisq\": ");
			json_num(f, a->ent.chisq);
			fprintf(f, ", \"chisq_p\": ");
			json_num(f, a->ent.chisq_p);
			fprintf(f, ", \"mean\": ");
			json_num(f, a->ent.mean);
			fprintf(f, ", \"pi\": ");
			json_num(f, a->ent.pi);
			fprintf(f, ", \"scc\": ");
			if (a->ent.scc_defined)
				json_num(f, a->ent.scc);
			else
				fputs("null", f);
			fputc('}', f);
		} else {
			fputs("null", f);
		}
		fprintf(f, ",\n     \"iid\": ");
		if (a->iid_run) {
			fprintf(f, "{\"chisq_fit_p\": ");
			if (a->iid_fit_rc == 0)
				json_num(f, a->iid_fit_p);
			else
				fputs("null", f);
			fprintf(f, ", \"chisq_independence_p\": ");
			if (a->iid_indep_rc == 0)
				json_num(f, a->iid_indep_p);
			else
				fputs("null", f);
			fprintf(f, ", \"permutation_samples\": %zu, \"permutation_rejected\": ",
				a->iid_samples);
			if (a->iid_perm_rc == 0)
				fputs(a->iid_perm.rejected ? "true" : "false", f);
			else
				fputs("null", f);
			fputc('}', f);
		} else {
			fputs("null", f);
		}
	}
	fprintf(f, ",\n     \"verdict\": \"%s\"}", r->verdict);
}

static void details(FILE *f, const struct row *r)
{
	const struct assessment *a = r->a;
	int e, i;
	if (!a)
		return;
	fprintf(f, "\n%s:\n", r->name);
	if (a->ent_rc == 0)
		fprintf(f, "  ent:     %llu bytes, entropy %f bits/byte, chi-square %1.2f (p %1.2f%%), mean %1.4f,\n"
			   "           pi %1.9f (error %1.2f%%), serial correlation %s%1.6f\n",
			(unsigned long long)a->ent.samples, a->ent.entropy, a->ent.chisq,
			a->ent.chisq_p * 100, a->ent.mean, a->ent.pi, a->ent.pi_error,
			a->ent.scc_defined ? "" : "undefined ", a->ent.scc);
	fprintf(f, "  rngtest: %llu blocks, %llu passed, %llu failed (",
		(unsigned long long)a->fips.blocks, (unsigned long long)a->fips.successes,
		(unsigned long long)a->fips.failures);
	for (i = 0; i < QRT_FIPS_NTESTS; i++)
		fprintf(f, "%s%s %llu", i ? ", " : "", qrt_fips_test_name(i),
			(unsigned long long)a->fips.fail[i]);
	fprintf(f, ")%s\n", a->fips_ok ? "" : "  <- too many");
	fprintf(f, "  SP 800-90B, %zu samples of %u bits, min-entropy per sample:\n   ",
		a->est_samples, a->est_bits);
	for (e = 0; e < QRT_SP90B_NEST; e++) {
		if (a->est_rc[e] == 0)
			fprintf(f, " %s %.4f", qrt_sp90b_name(e), a->est_h[e]);
		else if (a->est_rc[e] < 0)
			fprintf(f, " %s (%s)", qrt_sp90b_name(e), qrt_error_name(a->est_rc[e]));
		if (e == 4)
			fprintf(f, "\n   ");
	}
	fprintf(f, "\n");
	if (a->iid_run) {
		fprintf(f, "  IID (SP 800-90B 5, informational): chi-square fit ");
		if (a->iid_fit_rc == 0)
			fprintf(f, "p %.4g", a->iid_fit_p);
		else
			fprintf(f, "(%s)", qrt_error_name(a->iid_fit_rc));
		fprintf(f, ", independence ");
		if (a->iid_indep_rc == 0)
			fprintf(f, "p %.4g", a->iid_indep_p);
		else
			fprintf(f, "(%s)", qrt_error_name(a->iid_indep_rc));
		if (a->iid_perm_rc == 0) {
			int j, first = 1;
			fprintf(f, ";\n    permutation tests on %zu samples: %s", a->iid_samples,
				a->iid_perm.rejected ? "IID rejected by" : "not rejected");
			for (j = 0; j < QRT_IID_NSTAT && a->iid_perm.rejected; j++) {
				uint32_t c0 = a->iid_perm.c0[j], c1 = a->iid_perm.c1[j];
				uint32_t P = a->iid_perm.permutations, tail = P / 2000;
				if (c0 + c1 <= tail || c0 >= P - tail) {
					fprintf(f, "%s %s", first ? "" : ",", qrt_iid_stat_name(j));
					first = 0;
				}
			}
		}
		fprintf(f, "\n");
	}
}

int report(const struct selftest_opts *o, struct row *rows, int n)
{
	int i, fail = 0, w = 12;
	for (i = 0; i < n; i++)
		if (!strcmp(rows[i].verdict, "FAIL"))
			fail = 1;
	/* too little data to assess: its own status, below a failure */
	for (i = 0; i < n && !fail; i++)
		if (!strcmp(rows[i].verdict, "SHORT"))
			fail = SELFTEST_EXIT_SHORT;
	if (o->json) {
		printf("{\"tool\": \"qrt-selftest\", \"version\": \"%s\", \"mode\": \"%s\",\n  \"sources\": [\n",
		       qrt_version(), o->file ? "file" : "sources");
		for (i = 0; i < n; i++) {
			json_row(stdout, &rows[i]);
			printf("%s\n", i + 1 < n ? "," : "");
		}
		printf("  ],\n  \"exit\": %d}\n", fail);
		return fail;
	}
	if (o->quiet)
		return fail;
	for (i = 0; i < n; i++)
		if ((int)strlen(rows[i].name) > w)
			w = (int)strlen(rows[i].name);
	printf("%-*s %-7s %-8s %9s %9s %-11s %7s %12s  %s\n", w, "source", "status",
	       "startup", "claimed", "estimated", "(by)", "health", "throughput",
	       "verdict");
	for (i = 0; i < n; i++) {
		const struct row *r = &rows[i];
		char cl[32] = "-", es[32] = "-", tp[32] = "-";
		const char *by = "";
		if (r->claimed >= 0)
			snprintf(cl, sizeof cl, "%.4f", r->claimed);
		if (r->a && r->a->h_min_est >= 0) {
			snprintf(es, sizeof es, "%.4f", r->a->h_min);
			by = qrt_sp90b_name(r->a->h_min_est);
		}
		if (r->bytes_per_second > 0) {
			double b = r->bytes_per_second;
			if (b >= 1e6)
				snprintf(tp, sizeof tp, "%.1f MB/s", b / 1e6);
			else if (b >= 1e3)
				snprintf(tp, sizeof tp, "%.1f kB/s", b / 1e3);
			else
				snprintf(tp, sizeof tp, "%.0f B/s", b);
		}
		printf("%-*s %-7s %-8s %9s %9s %-11s %7llu %12s  %s\n", w, r->name,
		       r->status, r->startup, cl, es, by, r->health_failures, tp,
		       r->verdict);
		if (r->reason[0])
			printf("  %s\n", r->reason);
	}
	printf("(min-entropy in bits per sample; claimed = the source's claim, estimated = the\n"
	       " lowest SP 800-90B estimate; health = health-test alarms while collecting)\n");
	for (i = 0; i < n; i++)
		details(stdout, &rows[i]);
	return fail;
}
