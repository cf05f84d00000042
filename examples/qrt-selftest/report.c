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
	fprintf(f, ", \"claim\": ");
	if (r->has_info && r->info.assessed_by >= 0) {
		fprintf(f, "{\"measured_at_open\": true, \"startup_h\": ");
		json_num(f, r->info.assessed_millibits / 1000.0);
		fprintf(f, ", \"startup_samples\": %u, \"startup_estimator\": ",
			(unsigned)r->info.assessed_samples);
		json_string(f, qrt_sp90b_name(r->info.assessed_by & 15));
		fprintf(f, ", \"startup_on_bits\": %s, \"fraction\": ",
			r->info.assessed_by >= 16 ? "true" : "false");
		json_num(f, (double)QRT_JITTER_CLAIM_NUM / QRT_JITTER_CLAIM_DEN);
		fprintf(f, ", \"ceiling\": ");
		json_num(f, r->info.ceiling_millibits / 1000.0);
		fprintf(f, ", \"h\": ");
		json_num(f, r->info.h_millibits / 1000.0);
		fputc('}', f);
	} else if (r->has_info) {
		fprintf(f, "{\"measured_at_open\": false, \"h\": ");
		json_num(f, r->info.h_millibits / 1000.0);
		fputc('}', f);
	} else {
		fputs("null", f);
	}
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
	fprintf(f, ", \"estimator_on_bits\": %s",
		a && a->h_min_est >= 0 && a->h_min_bits ? "true" : "false");
	fprintf(f, ", \"health_failures\": %llu, \"samples\": %llu, \"seconds\": ",
		r->health_failures, r->samples);
	json_num(f, r->seconds);
	fprintf(f, ", \"bytes_per_second\": ");
	json_num(f, r->bytes_per_second);
	if (a) {
		int k;
		for (k = 0; k < 2; k++) {
			fprintf(f, ",\n     \"%s\": {", k ? "estimators_bitstring" : "estimators");
			for (e = 0; e < QRT_SP90B_NEST; e++) {
				fprintf(f, "%s\"%s\": ", e ? ", " : "", qrt_sp90b_name(e));
				if (a->est_run && a->sp.rc[k][e] == 0)
					json_num(f, a->sp.h[k][e]);
				else
					fputs("null", f);
			}
			fputc('}', f);
		}
		fprintf(f, ",\n     \"est_samples\": %zu, \"est_bits\": %u, \"short\": %s, "
			   "\"alphabet\": %u, \"h_original\": ",
			a->est_samples, a->est_bits,
			a->est_samples < SELFTEST_FULL_SAMPLES ? "true" : "false",
			a->est_run ? a->sp.alphabet : 0u);
		if (a->est_run)
			json_num(f, a->sp.h_original);
		else
			fputs("null", f);
		fprintf(f, ", \"h_bitstring\": ");
		if (a->est_run && a->sp.bitstring)
			json_num(f, a->sp.h_bitstring);
		else
			fputs("null", f);
		fprintf(f, ",\n     \"fips\": {\"blocks\": %llu, \"successes\": %llu, \"failures\": %llu",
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
	if (r->has_info && r->info.assessed_by >= 0)
		fprintf(f, "  claim:   %.3f bits per sample, measured at open: %u/%u of the start-up\n"
			   "           assessment %.3f (%s%s, %u samples), at most the ceiling %.3f\n",
			r->info.h_millibits / 1000.0, QRT_JITTER_CLAIM_NUM, QRT_JITTER_CLAIM_DEN,
			r->info.assessed_millibits / 1000.0, qrt_sp90b_name(r->info.assessed_by & 15),
			r->info.assessed_by >= 16 ? " on the bits" : "",
			(unsigned)r->info.assessed_samples, r->info.ceiling_millibits / 1000.0);
	fprintf(f, "  SP 800-90B, %zu samples of %u bits%s (alphabet %u):\n",
		a->est_samples, a->est_bits,
		a->est_samples < SELFTEST_FULL_SAMPLES ? ", short of the standard's 10^6" : "",
		a->est_run ? a->sp.alphabet : 0u);
	if (a->est_run) {
		int k;
		for (k = 0; k < 2; k++) {
			if (k == 1 && !a->sp.bitstring)
				continue;
			int shown = 0;
			fprintf(f, "    %s:\n     ", k ? "on the bits, per sample (x bits)" :
						   "on the samples, per sample");
			for (e = 0; e < QRT_SP90B_NEST; e++) {
				int rc = a->sp.rc[k][e];
				if (rc > 0)
					continue; /* not run */
				if (shown == 5)
					fprintf(f, "\n     ");
				if (rc == 0)
					fprintf(f, " %s %.4f", qrt_sp90b_name(e),
						a->sp.h[k][e] * (k ? a->est_bits : 1));
				else
					fprintf(f, " %s (%s)", qrt_sp90b_name(e), qrt_error_name(rc));
				shown++;
			}
			fprintf(f, "\n");
		}
		fprintf(f, "    H_original %.4f, H_bitstring %.4f per bit: assessed %.4f per sample\n",
			a->sp.h_original, a->sp.bitstring ? a->sp.h_bitstring : 1.0,
			a->sp.h_assessed);
	}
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
	printf("%-*s %-7s %-8s %9s %9s %-16s %13s %7s %12s  %s\n", w, "source", "status",
	       "startup", "claimed", "estimated", "(by)", "samples", "health",
	       "throughput", "verdict");
	for (i = 0; i < n; i++) {
		const struct row *r = &rows[i];
		char cl[32] = "-", es[32] = "-", tp[32] = "-", by[32] = "", ns[32] = "-";
		if (r->claimed >= 0)
			snprintf(cl, sizeof cl, "%s%.4f",
				 r->has_info && r->info.assessed_by >= 0 ? "*" : "", r->claimed);
		if (r->a && r->a->h_min_est >= 0) {
			snprintf(es, sizeof es, "%.4f", r->a->h_min);
			snprintf(by, sizeof by, "%s%s", qrt_sp90b_name(r->a->h_min_est),
				 r->a->h_min_bits ? "/bits" : "");
		}
		if (r->a && r->a->est_samples)
			snprintf(ns, sizeof ns, "%zu%s", r->a->est_samples,
				 r->a->est_samples < SELFTEST_FULL_SAMPLES ? " short" : "");
		if (r->bytes_per_second > 0) {
			double b = r->bytes_per_second;
			if (b >= 1e6)
				snprintf(tp, sizeof tp, "%.1f MB/s", b / 1e6);
			else if (b >= 1e3)
				snprintf(tp, sizeof tp, "%.1f kB/s", b / 1e3);
			else
				snprintf(tp, sizeof tp, "%.0f B/s", b);
		}
		printf("%-*s %-7s %-8s %9s %9s %-16s %13s %7llu %12s  %s\n", w, r->name,
		       r->status, r->startup, cl, es, by, ns, r->health_failures, tp,
		       r->verdict);
		if (r->reason[0])
			printf("  %s\n", r->reason);
	}
	printf("(min-entropy in bits per sample; claimed = the source's claim, * = measured at open;\n"
	       " estimated = SP 800-90B's min(H_original, bits x H_bitstring), /bits = from the\n"
	       " bitstring; samples = assessed, short = fewer than the standard's 10^6;\n"
	       " health = health-test alarms while collecting)\n");
	for (i = 0; i < n; i++)
		details(stdout, &rows[i]);
	return fail;
}
