/* SPDX-License-Identifier: MIT */
/* The NULL rule of qrt/common.h, function by function: every public function
 * that returns a status gives QRT_EINVAL for a NULL pointer argument (or the
 * documented exception: NULL scratch is "no scratch", QRT_ENOSPC when some is
 * needed; NULL optional outputs are "not wanted"), and (NULL, 0) is an empty
 * buffer where a function takes a pointer and a length. Each call here has
 * every other argument valid, so the NULL is what is refused. */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "common/mock_source.h"

static void rng_null(void **state)
{
	qrt_mwc g, h;
	qrt_mwcx x, y;
	qrt_mwc_lanes L;
	qrt_mwcx_lanes LX;
	uint32_t v = 7;
	(void)state;
	qrt_mwc_seed64(&g, 1);
	qrt_mwcx_seed64(&x, 1);
	assert_int_equal(qrt_mwc_seed(NULL, 1, 2), QRT_EINVAL);
	assert_int_equal(qrt_mwc_bounded(NULL, 10, &v), QRT_EINVAL);
	assert_int_equal(qrt_mwc_bounded(&g, 10, NULL), QRT_EINVAL);
	assert_int_equal(qrt_mwc_stream(NULL, &g, 1), QRT_EINVAL);
	assert_int_equal(qrt_mwc_stream(&h, NULL, 1), QRT_EINVAL);
	assert_int_equal(qrt_mwc_lanes_init(NULL, &g, 0), QRT_EINVAL);
	assert_int_equal(qrt_mwc_lanes_init(&L, NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_mwc_lanes_init(&L, &g, 0), 0);
	assert_int_equal(qrt_mwc_lanes_get(NULL, 0, &h), QRT_EINVAL);
	assert_int_equal(qrt_mwc_lanes_get(&L, 0, NULL), QRT_EINVAL);
	qrt_mwc_lanes_fill(&L, NULL, 0); /* an empty buffer */
	assert_int_equal(qrt_mwcx_seed(NULL, 1, 2), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_bounded(NULL, 10, &v), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_bounded(&x, 10, NULL), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_stream(NULL, &x, 1), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_stream(&y, NULL, 1), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_lanes_init(NULL, &x, 0), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_lanes_init(&LX, NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_lanes_init(&LX, &x, 0), 0);
	assert_int_equal(qrt_mwcx_lanes_get(NULL, 0, &y), QRT_EINVAL);
	assert_int_equal(qrt_mwcx_lanes_get(&LX, 0, NULL), QRT_EINVAL);
	qrt_mwcx_lanes_fill(&LX, NULL, 0);
	assert_int_equal(v, 7);
}

static void stats_null(void **state)
{
	uint8_t s[64] = { 0 }, out[512], scr[64];
	double t[QRT_IID_NSTAT], stat = 0, p = 0, h = 0;
	int df = 0;
	qrt_fips f;
	qrt_ent e;
	qrt_ent_result r;
	qrt_iid_result ir;
	uint32_t *table = malloc(QRT_IID_INDEP_TABLE * sizeof *table);
	qrt_sha256 sh;
	uint8_t dig[QRT_SHA256_SIZE], dig0[QRT_SHA256_SIZE];
	(void)state;
	assert_non_null(table);
	assert_int_equal(qrt_sp90b_expand_bits(NULL, 4, 8, out), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_expand_bits(s, 4, 8, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sp90b_expand_bits(NULL, 0, 8, NULL), 0);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, NULL, 64, 8, NULL, 0, &h),
			 QRT_EINVAL);
	assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_MCV, s, 64, 8, NULL, 0, NULL),
			 QRT_EINVAL);
	{
		/* the assessment: NULL opts is "every estimator", NULL scratch
		 * is "no scratch" (QRT_ENOSPC) */
		qrt_sp90b_assessment as;
		size_t min = 0, worst = qrt_sp90b_assess_scratch_size(64, 8, NULL, &min);
		void *w = malloc(worst);
		assert_non_null(w);
		assert_true(min > 0 && worst >= min);
		assert_int_equal(qrt_sp90b_assess_scratch_size(64, 8, NULL, NULL), worst);
		assert_int_equal(qrt_sp90b_assess(NULL, 64, 8, NULL, w, worst, &as), QRT_EINVAL);
		assert_int_equal(qrt_sp90b_assess(s, 64, 8, NULL, w, worst, NULL), QRT_EINVAL);
		assert_int_equal(qrt_sp90b_assess(s, 64, 8, NULL, NULL, worst, &as), QRT_ENOSPC);
		assert_int_equal(qrt_sp90b_assess(s, 64, 8, NULL, w, worst, &as), 0);
		free(w);
	}
	assert_int_equal(qrt_iid_statistics(NULL, 64, t), QRT_EINVAL);
	assert_int_equal(qrt_iid_statistics(s, 64, NULL), QRT_EINVAL);
	assert_int_equal(qrt_iid_permutation(NULL, 64, 10, 1, scr, &ir), QRT_EINVAL);
	assert_int_equal(qrt_iid_permutation(s, 64, 10, 1, NULL, &ir), QRT_EINVAL);
	assert_int_equal(qrt_iid_permutation(s, 64, 10, 1, scr, NULL), QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_fit(NULL, 64, 8, &stat, &df, &p), QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_fit(s, 64, 8, NULL, &df, &p), QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_fit(s, 64, 8, &stat, NULL, &p), QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_fit(s, 64, 8, &stat, &df, NULL), QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_independence(NULL, 64, 8, table, &stat, &df, &p),
			 QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_independence(s, 64, 8, NULL, &stat, &df, &p),
			 QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_independence(s, 64, 8, table, NULL, &df, &p),
			 QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_independence(s, 64, 8, table, &stat, NULL, &p),
			 QRT_EINVAL);
	assert_int_equal(qrt_iid_chisq_independence(s, 64, 8, table, &stat, &df, NULL),
			 QRT_EINVAL);
	/* (NULL, 0) is an empty buffer for the streaming updates */
	qrt_fips_init(&f, 0);
	assert_int_equal(qrt_fips_update(&f, NULL, 0), 0);
	assert_int_equal(f.blocks, 0);
	qrt_ent_init(&e);
	qrt_ent_update(&e, NULL, 0);
	assert_int_equal(qrt_ent_final(&e, &r), QRT_ESTATE);
	assert_int_equal(qrt_ent_final(NULL, &r), QRT_EINVAL);
	assert_int_equal(qrt_ent_final(&e, NULL), QRT_EINVAL);
	qrt_sha256_init(&sh);
	qrt_sha256_update(&sh, NULL, 0);
	qrt_sha256_final(&sh, dig);
	qrt_sha256_digest(NULL, 0, dig0);
	assert_memory_equal(dig, dig0, sizeof dig);
	qrt_wipe(NULL, 0);
	free(table);
}

static void sampling_null(void **state)
{
	double xy[64], o[4];
	uint32_t u = 0, j = 0, k = 0;
	uint64_t i64 = 0;
	size_t n = 0, bytes = 0;
	unsigned char scr[1 << 16];
	qrt_poisson_params pp;
	qrt_qs q;
	const double *pts = NULL;
	struct qrt_optimized_info info;
	(void)state;
	assert_int_equal(qrt_halton(1, 2, 0, 0, NULL), QRT_EINVAL);
	assert_int_equal(qrt_hammersley(1, 4, 2, 0, 0, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sobol_u32(1, 0, NULL), QRT_EINVAL);
	assert_int_equal(qrt_pmj02(NULL, 4, 1, scr, sizeof scr), QRT_EINVAL);
	assert_int_equal(qrt_pmj02(xy, 4, 1, NULL, sizeof scr), QRT_ENOSPC);
	assert_int_equal(qrt_pattern_random(NULL, 4, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_jitter(NULL, 2, 2, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_nrooks(NULL, 4, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_latin(NULL, 4, 2, 1), QRT_EINVAL);
	assert_int_equal(qrt_pattern_cmj(NULL, 2, 2, 1), QRT_EINVAL);
	memset(&pp, 0, sizeof pp);
	pp.method = QRT_POISSON_DART;
	pp.radius = 0.2;
	assert_int_equal(qrt_poisson_scratch_size(NULL, 8, &bytes), QRT_EINVAL);
	assert_int_equal(qrt_poisson_scratch_size(&pp, 8, NULL), QRT_EINVAL);
	assert_int_equal(qrt_poisson_scratch_size(&pp, 8, &bytes), 0);
	assert_true(bytes <= sizeof scr);
	assert_int_equal(qrt_poisson(NULL, xy, 8, 0, &n, scr, sizeof scr), QRT_EINVAL);
	assert_int_equal(qrt_poisson(&pp, NULL, 8, 0, &n, scr, sizeof scr), QRT_EINVAL);
	assert_int_equal(qrt_poisson(&pp, xy, 8, 0, NULL, scr, sizeof scr), QRT_EINVAL);
	assert_int_equal(qrt_poisson(&pp, xy, 8, 0, &n, NULL, 0), QRT_ENOSPC);
	assert_int_equal(qrt_bestcandidate(NULL, 4, 0, 0, 1, scr, sizeof scr), QRT_EINVAL);
	assert_int_equal(qrt_bestcandidate(xy, 4, 0, 0, 1, NULL, 0), QRT_ENOSPC);
	assert_int_equal(qrt_qs_init(NULL, 0, 4, 2, 0, 1), QRT_EINVAL);
	assert_int_equal(qrt_qs_init(&q, 0, 4, 2, 0, 1), 0);
	assert_int_equal(qrt_qs_point(NULL, 0, 0, 0, o), QRT_EINVAL);
	assert_int_equal(qrt_qs_point(&q, 0, 0, 0, NULL), QRT_EINVAL);
	assert_int_equal(qrt_map_cell(0, 2, 3, NULL, &k), QRT_EINVAL);
	assert_int_equal(qrt_map_cell(0, 2, 3, &j, NULL), QRT_EINVAL);
	assert_int_equal(qrt_map_index(0, 2, 1, 1, NULL), QRT_EINVAL);
	assert_int_equal(qrt_optimized_pattern(16, NULL, &info), QRT_EINVAL);
	(void)pts;
	(void)u;
	(void)i64;
}

/* qrt/sampler.h: the plan, the techniques and the sampler. A refused call
 * writes nothing: each output starts as a sentinel and is checked after. */
static void sampler_null(void **state)
{
	qrt_plan p, q;
	qrt_sampler s, s2;
	qrt_sampler_params sp;
	qrt_sample st, st0;
	size_t at = 77, bytes = 77;
	uint32_t u[2] = { 5, 6 };
	double d[2] = { 0.5, 0.25 };
	char buf[QRT_PLAN_TEXT_MAX];
	void *scr;
	(void)state;
	assert_int_equal(qrt_plan_init(NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_init(&p), 0);
	assert_int_equal(qrt_plan_add(NULL, "pixel", 2), QRT_EINVAL);
	assert_int_equal(qrt_plan_add(&p, NULL, 2), QRT_EINVAL);
	assert_int_equal(qrt_plan_count(&p), 0);
	assert_int_equal(qrt_plan_add(&p, "pixel", 2), 0);
	assert_int_equal(qrt_plan_add(&p, "time", 1), 1);
	/* parse: NULL p or text is refused before *p or *err_at is touched;
	 * err_at is an optional output */
	q = p;
	assert_int_equal(qrt_plan_parse(NULL, "pixel", &at), QRT_EINVAL);
	assert_int_equal(at, 77);
	assert_int_equal(qrt_plan_parse(&q, NULL, &at), QRT_EINVAL);
	assert_int_equal(at, 77);
	assert_memory_equal(&q, &p, sizeof p);
	assert_int_equal(qrt_plan_parse(&q, "pixel lens", NULL), 0);
	assert_int_equal(qrt_plan_count(&q), 2);
	assert_int_equal(qrt_plan_parse(&q, "pixel lens:7", NULL), QRT_EINVAL);
	/* format: NULL p or buf refused; (NULL, 0) and (buf, 0) are buffers
	 * too small for even "" */
	memset(buf, 'x', sizeof buf);
	assert_int_equal(qrt_plan_format(NULL, buf, sizeof buf), QRT_EINVAL);
	assert_int_equal(qrt_plan_format(&p, NULL, sizeof buf), QRT_EINVAL);
	assert_int_equal(qrt_plan_format(&p, NULL, 0), QRT_ENOSPC);
	assert_int_equal(qrt_plan_format(&p, buf, 0), QRT_ENOSPC);
	assert_int_equal(buf[0], 'x');
	assert_int_equal(qrt_plan_format(&p, buf, sizeof buf), 14);
	assert_string_equal(buf, "pixel:2 time:1");
	assert_int_equal(qrt_plan_find(NULL, "pixel"), QRT_EINVAL);
	assert_int_equal(qrt_plan_find(&p, NULL), QRT_EINVAL);
	assert_int_equal(qrt_plan_at(NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_plan_size(NULL, 0), QRT_EINVAL);
	assert_int_equal(qrt_plan_dim(NULL, 0), QRT_EINVAL);
	/* value-returning, documented for NULL */
	assert_int_equal(qrt_plan_count(NULL), 0);
	assert_int_equal(qrt_plan_dims(NULL), 0);
	assert_null(qrt_plan_name(NULL, 0));
	assert_int_equal(qrt_technique_from_name(NULL), QRT_EINVAL);

	memset(&sp, 0, sizeof sp);
	sp.technique = QRT_TECH_HALTON; /* one that needs scratch */
	sp.spp = 16;
	sp.seed = 1;
	assert_int_equal(qrt_sampler_scratch_size(NULL, &sp, &bytes), QRT_EINVAL);
	assert_int_equal(bytes, 77);
	assert_int_equal(qrt_sampler_scratch_size(&p, NULL, &bytes), QRT_EINVAL);
	assert_int_equal(bytes, 77);
	assert_int_equal(qrt_sampler_scratch_size(&p, &sp, NULL), QRT_EINVAL);
	assert_int_equal(qrt_sampler_scratch_size(&p, &sp, &bytes), 0);
	assert_true(bytes > 0);
	scr = malloc(bytes);
	assert_non_null(scr);
	memset(&s2, 0xa5, sizeof s2);
	s = s2;
	assert_int_equal(qrt_sampler_init(NULL, &p, &sp, scr, bytes), QRT_EINVAL);
	assert_int_equal(qrt_sampler_init(&s, NULL, &sp, scr, bytes), QRT_EINVAL);
	assert_int_equal(qrt_sampler_init(&s, &p, NULL, scr, bytes), QRT_EINVAL);
	assert_memory_equal(&s, &s2, sizeof s);
	assert_int_equal(qrt_sampler_init(&s, &p, &sp, NULL, 0), QRT_ENOSPC); /* no scratch */
	assert_int_equal(qrt_sampler_init(&s, &p, &sp, scr, bytes), 0);
	assert_null(qrt_sampler_plan(NULL));
	memset(&st0, 0x5a, sizeof st0);
	st = st0;
	assert_int_equal(qrt_sampler_start(NULL, &st, 0, 0, 0), QRT_EINVAL);
	assert_memory_equal(&st, &st0, sizeof st);
	assert_int_equal(qrt_sampler_start(&s, NULL, 0, 0, 0), QRT_EINVAL);
	assert_int_equal(qrt_sampler_start(&s, &st, 0, 0, 0), 0);
	assert_int_equal(qrt_sampler_get_u32(NULL, 0, u), QRT_EINVAL);
	assert_int_equal(qrt_sampler_get_u32(&st, 0, NULL), QRT_EINVAL);
	assert_true(u[0] == 5 && u[1] == 6);
	assert_int_equal(qrt_sampler_get2d(NULL, 0, d), QRT_EINVAL);
	assert_true(d[0] == 0.5 && d[1] == 0.25);
	assert_int_equal(qrt_sampler_get2d(&st, 0, NULL), QRT_EINVAL);
	assert_true(isnan(qrt_sampler_get1d(NULL, 1)));
	assert_int_equal(qrt_sampler_get2d(&st, 0, d), 0);
	assert_true(d[0] >= 0 && d[0] < 1 && d[1] >= 0 && d[1] < 1);
	free(scr);
}

static double no_clock(void *ctx)
{
	(void)ctx;
	return 0;
}

static void discrepancy_null(void **state)
{
	double p[4] = { 0.25, 0.5, 0.75, 0.125 }, v = 0;
	unsigned char scr[4096];
	struct qrt_opt_params op;
	size_t need;
	void *s;
	(void)state;
	assert_int_equal(qrt_discrepancy_check(NULL, 2, 2, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_check(p, 2, 2, NULL), 0); /* optional */
	assert_int_equal(qrt_discrepancy_star1d(NULL, 2, scr, sizeof scr, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star1d(p, 2, scr, sizeof scr, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star1d(p, 2, NULL, 0, &v), QRT_ENOSPC);
	assert_int_equal(qrt_discrepancy_star1d_sorted(NULL, 2, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star1d_sorted(p, 2, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star2d(NULL, 2, scr, sizeof scr, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star2d(p, 2, scr, sizeof scr, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_brute(NULL, 2, 2, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_star_brute(p, 2, 2, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_STAR, NULL, 2, 2, &v, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_l2(QRT_L2_STAR, p, 2, 2, NULL, NULL), 0);
	assert_int_equal(qrt_discrepancy_edge(NULL, 2, scr, sizeof scr, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge(p, 2, scr, sizeof scr, NULL), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge_brute(NULL, 2, &v), QRT_EINVAL);
	assert_int_equal(qrt_discrepancy_edge_brute(p, 2, NULL), QRT_EINVAL);
	memset(&op, 0, sizeof op);
	op.n = 2;
	op.metric = QRT_OPT_STAR;
	op.max_evals = 10;
	op.clock = no_clock;
	need = qrt_optimize_scratch_size(2, QRT_OPT_STAR);
	s = malloc(need);
	assert_non_null(s);
	assert_int_equal(qrt_optimize(NULL, p, s, need, NULL), QRT_EINVAL);
	assert_int_equal(qrt_optimize(&op, NULL, s, need, NULL), QRT_EINVAL);
	assert_int_equal(qrt_optimize(&op, p, NULL, 0, NULL), QRT_ENOSPC);
	assert_int_equal(qrt_optimize(&op, p, s, need, NULL), 0); /* status optional */
	free(s);
}

static void entropy_null(void **state)
{
	struct mock_config mc;
	qrt_source src;
	qrt_health h;
	qrt_pool pool;
	qrt_mwc g;
	uint64_t raw[8] = { 0 };
	uint8_t out[64];
	uint32_t cut = 0, polls = 0;
	size_t used = 0;
	char reason[64];
	size_t csz = qrt_source_ctx_size(&mock_backend);
	void *ctx = malloc(csz ? csz : 1); /* malloc aligns for every type */
	struct qrt_fwh_hooks hk;
	(void)state;
	assert_non_null(ctx);
	memset(&mc, 0, sizeof mc);
	mc.sample_bits = 8;
	mc.h_millibits = 4000;
	mc.seed = 3;
	assert_int_equal(qrt_health_rct_cutoff(4000, 20, NULL), QRT_EINVAL);
	assert_int_equal(qrt_health_apt_cutoff(512, 4000, 20, NULL), QRT_EINVAL);
	assert_int_equal(qrt_health_rct_cutoff(4000, 20, &cut), 0);
	assert_int_equal(qrt_health_init(NULL, 8, 4000, 20), QRT_EINVAL);
	assert_int_equal(qrt_health_init(&h, 8, 4000, 20), 0);
	assert_int_equal(qrt_health_feed(NULL, raw, 8, &used), QRT_EINVAL);
	assert_int_equal(qrt_health_feed(&h, NULL, 8, &used), QRT_EINVAL);
	assert_int_equal(qrt_health_feed(&h, NULL, 0, &used), 0);
	assert_int_equal(qrt_health_predict_cutoffs(4000, 20, NULL, &cut), QRT_EINVAL);
	assert_int_equal(qrt_health_predict_cutoffs(4000, 20, &cut, NULL), QRT_EINVAL);
	assert_int_equal(qrt_source_probe(NULL, &mc, reason, sizeof reason), QRT_EINVAL);
	assert_int_equal(qrt_source_open(NULL, &mock_backend, &mc, ctx, csz, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&src, NULL, &mc, ctx, csz, 0), QRT_EINVAL);
	assert_int_equal(qrt_source_open(&src, &mock_backend, &mc, NULL, csz, 0),
			 csz ? QRT_EINVAL : 0);
	assert_int_equal(qrt_source_open(&src, &mock_backend, &mc, ctx, csz, 0), 0);
	assert_int_equal(qrt_source_read_raw(NULL, raw, 8), QRT_EINVAL);
	assert_int_equal(qrt_source_read_raw(&src, NULL, 8), QRT_EINVAL);
	assert_int_equal(qrt_source_read(NULL, out, 8), QRT_EINVAL);
	assert_int_equal(qrt_source_read(&src, NULL, 8), QRT_EINVAL);
	assert_int_equal(qrt_source_read(&src, NULL, 0), 0);
	assert_int_equal(qrt_source_pack(NULL, 8, 8, out, sizeof out), QRT_EINVAL);
	assert_int_equal(qrt_source_pack(raw, 8, 8, NULL, sizeof out), QRT_EINVAL);
	qrt_pool_init(&pool);
	assert_int_equal(qrt_pool_add(NULL, &src), QRT_EINVAL);
	assert_int_equal(qrt_pool_add(&pool, NULL), QRT_EINVAL);
	assert_int_equal(qrt_pool_add(&pool, &src), 0);
	assert_int_equal(qrt_pool_read(NULL, out, 8), QRT_EINVAL);
	assert_int_equal(qrt_pool_read(&pool, NULL, 8), QRT_EINVAL);
	assert_int_equal(qrt_pool_seed_mwc(NULL, &g), QRT_EINVAL);
	assert_int_equal(qrt_pool_seed_mwc(&pool, NULL), QRT_EINVAL);
	assert_int_equal(qrt_pool_set_min(NULL, 1), QRT_EINVAL);
	assert_int_equal(qrt_pool_changes(NULL, NULL, NULL), 0);
	qrt_source_close(&src);
	memset(&hk, 0, sizeof hk);
	assert_int_equal(qrt_fwh_read_bytes(NULL, out, 8, &polls), QRT_EINVAL);
	free(ctx);
}

/* Scratch at every offset 0..7 from an 8-aligned address: the same output
 * (and, under UBSan, no misaligned store). */
static void scratch_any_alignment(void **state)
{
	static uint64_t buf[1 << 14];
	unsigned char *base = (unsigned char *)buf;
	double ref[2 * 64], xy[2 * 64];
	size_t need, n0 = 0, n1 = 0;
	qrt_poisson_params pp;
	unsigned off;
	(void)state;
	need = qrt_pmj02_scratch_size(64);
	assert_true(need > 0 && need + 8 <= sizeof buf);
	assert_int_equal(qrt_pmj02(ref, 64, 5, base, need), 0);
	for (off = 1; off < 8; off++) {
		assert_int_equal(qrt_pmj02(xy, 64, 5, base + off, need), 0);
		assert_memory_equal(xy, ref, sizeof ref);
	}
	need = qrt_bestcandidate_scratch_size(64);
	assert_true(need > 0 && need + 8 <= sizeof buf);
	assert_int_equal(qrt_bestcandidate(ref, 64, 4, 0, 5, base, need), 0);
	for (off = 1; off < 8; off++) {
		assert_int_equal(qrt_bestcandidate(xy, 64, 4, 0, 5, base + off, need), 0);
		assert_memory_equal(xy, ref, sizeof ref);
	}
	memset(&pp, 0, sizeof pp);
	pp.radius = 0.08;
	for (pp.method = QRT_POISSON_DART; pp.method <= QRT_POISSON_BOUNDARY; pp.method++) {
		assert_int_equal(qrt_poisson_scratch_size(&pp, 64, &need), 0);
		assert_true(need + 8 <= sizeof buf);
		assert_int_equal(qrt_poisson(&pp, ref, 64, 0, &n0, base, need), 0);
		for (off = 1; off < 8; off++) {
			assert_int_equal(qrt_poisson(&pp, xy, 64, 0, &n1, base + off, need), 0);
			assert_int_equal(n1, n0);
			assert_memory_equal(xy, ref, 2 * n0 * sizeof *xy);
		}
	}
	/* SP 800-90B states 8-byte alignment and checks it */
	{
		uint8_t s[4096];
		size_t i, sz = qrt_sp90b_scratch_size(QRT_SP90B_TTUPLE, sizeof s, 4);
		double h;
		for (i = 0; i < sizeof s; i++)
			s[i] = (uint8_t)((uint32_t)(i * 2654435761u) >> 28);
		assert_true(sz > 0 && sz + 8 <= sizeof buf);
		assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_TTUPLE, s, sizeof s, 4,
						    base, sz, &h),
				 0);
		assert_int_equal(qrt_sp90b_estimate(QRT_SP90B_TTUPLE, s, sizeof s, 4,
						    base + 4, sz, &h),
				 QRT_EINVAL);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(rng_null),
		cmocka_unit_test(stats_null),
		cmocka_unit_test(sampling_null),
		cmocka_unit_test(sampler_null),
		cmocka_unit_test(discrepancy_null),
		cmocka_unit_test(entropy_null),
		cmocka_unit_test(scratch_any_alignment),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
