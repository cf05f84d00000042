/* SPDX-License-Identifier: MIT */
/* SP 800-90B section 6.3 min-entropy estimators: see qrt/stats.h. */
#include <math.h>
#include <string.h>

#include "qrt/stats.h"
#include "qrti_stats.h"

#define Z99 2.576 /* the standard's 99% normal quantile, as printed there */

static const char *const est_names[QRT_SP90B_NEST] = {
	"MCV", "Collision", "Markov", "Compression", "t-Tuple", "LRS",
	"MultiMCW", "Lag", "MultiMMC", "LZ78Y"
};

/* see qrt/stats.h */
const char *qrt_sp90b_name(int est)
{
	return est >= 0 && est < QRT_SP90B_NEST ? est_names[est] : NULL;
}

/* see qrt/stats.h */
int qrt_sp90b_binary_only(int est)
{
	return est == QRT_SP90B_COLLISION || est == QRT_SP90B_MARKOV ||
	       est == QRT_SP90B_COMPRESSION;
}

/* see qrt/stats.h */
int qrt_sp90b_expand_bits(const uint8_t *s, size_t n, unsigned bits, uint8_t *out)
{
	size_t i;
	unsigned b;
	if (bits < 1 || bits > 8 || (n > 0 && (!s || !out)))
		return QRT_EINVAL;
	for (i = 0; i < n; i++)
		for (b = 0; b < bits; b++)
			*out++ = (uint8_t)((s[i] >> (bits - 1 - b)) & 1);
	return QRT_OK;
}

/* min(1, p + 2.576 sqrt(p(1-p)/(n-1))): the upper confidence bound used
 * throughout 6.3. */
static double upper_bound(double p, double n)
{
	double u = p + Z99 * sqrt(p * (1.0 - p) / (n - 1.0));
	return u < 1.0 ? u : 1.0;
}

static double clamp_h(double h, unsigned bits)
{
	if (!(h > 0.0))
		return 0.0; /* also -0 from -log2(1) */
	return h < (double)bits ? h : (double)bits;
}

/* ---- 6.3.1 most common value ------------------------------------------ */
static int est_mcv(const uint8_t *s, size_t n, double *h)
{
	uint64_t cnt[256] = { 0 }, max = 0;
	size_t i;
	for (i = 0; i < n; i++)
		cnt[s[i]]++;
	for (i = 0; i < 256; i++)
		if (cnt[i] > max)
			max = cnt[i];
	*h = -log2(upper_bound((double)max / (double)n, (double)n));
	return QRT_OK;
}

/* ---- 6.3.2 collision (binary) ----------------------------------------- */
/* The expected collision time of the standard's formula, q = 1 - p, with
 * F(q) = Gamma(3, 1/q) q^3 e^(1/q) = q + 2q^2 + 2q^3 written out. */
static double collision_mean(double p)
{
	double q = 1.0 - p, F = q + 2.0 * q * q + 2.0 * q * q * q;
	double d = 0.5 * (1.0 / p - 1.0 / q);
	return p / (q * q) * (1.0 + d) * F - p / q * d;
}

static int est_collision(const uint8_t *s, size_t n, double *h)
{
	double sum = 0.0, sum2 = 0.0, v = 0.0, mean, sd, xp, lo, hi;
	size_t i = 0;
	int it;

	/* binary: a collision needs 2 samples if the first two agree, else 3 */
	while (i + 1 < n) {
		double t;
		if (s[i] == s[i + 1]) {
			t = 2.0;
			i += 2;
		} else if (i + 2 < n) {
			t = 3.0;
			i += 3;
		} else {
			break;
		}
		sum += t;
		sum2 += t * t;
		v += 1.0;
	}
	if (v < 2.0)
		return QRT_ERANGE;
	mean = sum / v;
	sd = sqrt((sum2 - v * mean * mean) / (v - 1.0));
	if (!(sd >= 0.0))
		sd = 0.0;
	xp = mean - Z99 * sd / sqrt(v);
	/* collision_mean decreases from 2.5 at p = 1/2 to 2 at p -> 1 */
	if (xp >= collision_mean(0.5)) {
		*h = 1.0; /* no solution: the maximum, as the standard says */
		return QRT_OK;
	}
	if (xp <= 2.0) {
		*h = 0.0;
		return QRT_OK;
	}
	lo = 0.5;
	hi = 1.0;
	for (it = 0; it < 200 && hi - lo > 1e-15; it++) {
		double mid = 0.5 * (lo + hi);
		if (collision_mean(mid) > xp)
			lo = mid;
		else
			hi = mid;
	}
	*h = -log2(0.5 * (lo + hi));
	return QRT_OK;
}

/* ---- 6.3.3 Markov (binary) -------------------------------------------- */
static int est_markov(const uint8_t *s, size_t n, double *h)
{
	uint64_t c[2][2] = { { 0, 0 }, { 0, 0 } }, ones = 0;
	double p0, p1, t00, t01, t10, t11, lp[6], best;
	size_t i;
	int k;

	for (i = 0; i + 1 < n; i++)
		c[s[i]][s[i + 1]]++;
	for (i = 0; i < n; i++)
		ones += s[i];
	p1 = (double)ones / (double)n;
	p0 = 1.0 - p1;
	t00 = c[0][0] + c[0][1] ? (double)c[0][0] / (double)(c[0][0] + c[0][1]) : 0.0;
	t01 = c[0][0] + c[0][1] ? (double)c[0][1] / (double)(c[0][0] + c[0][1]) : 0.0;
	t10 = c[1][0] + c[1][1] ? (double)c[1][0] / (double)(c[1][0] + c[1][1]) : 0.0;
	t11 = c[1][0] + c[1][1] ? (double)c[1][1] / (double)(c[1][0] + c[1][1]) : 0.0;
	/* log2 of the probabilities of the six most likely 128-bit strings;
	 * log2(0) = -inf keeps impossible strings out of the max */
	lp[0] = log2(p0) + 127 * log2(t00);
	lp[1] = log2(p0) + 64 * log2(t01) + 63 * log2(t10);
	lp[2] = log2(p0) + log2(t01) + 126 * log2(t11);
	lp[3] = log2(p1) + log2(t10) + 126 * log2(t00);
	lp[4] = log2(p1) + 64 * log2(t10) + 63 * log2(t01);
	lp[5] = log2(p1) + 127 * log2(t11);
	best = -HUGE_VAL;
	for (k = 0; k < 6; k++)
		if (lp[k] == lp[k] && lp[k] > best)
			best = lp[k];
	*h = -best / 128.0;
	if (*h > 1.0)
		*h = 1.0;
	return QRT_OK;
}

/* ---- 6.3.4 compression (binary) --------------------------------------- */
#define COMP_B 6
#define COMP_D 1000

/* G(z) of 6.3.4 in O(n): the inner sums over u are shared between t. */
static double comp_G(double z, size_t nb, const double *lg)
{
	double nu = (double)(nb - COMP_D), acc1 = 0.0, acc2 = 0.0, pw = 1.0;
	double omz = 1.0 - z;
	size_t u;
	for (u = 1; u <= nb; u++) {
		/* pw = (1-z)^(u-1) */
		if (u < nb) {
			double mult = (double)(nb - (u > COMP_D ? u : COMP_D));
			acc1 += lg[u] * pw * mult;
		}
		if (u > COMP_D)
			acc2 += lg[u] * pw;
		pw *= omz;
		if (pw < 1e-300)
			break;
	}
	return (z * z * acc1 + z * acc2) / nu;
}

static double comp_expect(double p, size_t nb, const double *lg)
{
	double q = (1.0 - p) / 63.0;
	return comp_G(p, nb, lg) + 63.0 * comp_G(q, nb, lg);
}

static int est_compression(const uint8_t *s, size_t n, double *scratch, double *h)
{
	uint32_t dict[64];
	size_t nb = n / COMP_B, i;
	double sum = 0.0, sum2 = 0.0, nu, mean, sd, xp, lo, hi;
	int it;

	if (nb < COMP_D + 2)
		return QRT_ERANGE;
	for (i = 1; i <= nb; i++)
		scratch[i] = log2((double)i);
	memset(dict, 0, sizeof dict);
	for (i = 1; i <= nb; i++) {
		const uint8_t *b = s + (i - 1) * COMP_B;
		unsigned v = (unsigned)(b[0] << 5 | b[1] << 4 | b[2] << 3 |
					b[3] << 2 | b[4] << 1 | b[5]);
		if (i > COMP_D) {
			double l = scratch[dict[v] ? i - dict[v] : i];
			sum += l;
			sum2 += l * l;
		}
		dict[v] = (uint32_t)i;
	}
	nu = (double)(nb - COMP_D);
	mean = sum / nu;
	sd = 0.5907 * sqrt(sum2 / (nu - 1.0) - mean * mean); /* as 6.3.4 writes it */
	if (!(sd >= 0.0))
		sd = 0.0;
	xp = mean - Z99 * sd / sqrt(nu);
	/* the expectation decreases in p on [2^-6, 1] */
	lo = 1.0 / 64.0;
	hi = 1.0;
	if (xp >= comp_expect(lo, nb, scratch)) {
		*h = 1.0;
		return QRT_OK;
	}
	for (it = 0; it < 100 && hi - lo > 1e-12; it++) {
		double mid = 0.5 * (lo + hi);
		if (comp_expect(mid, nb, scratch) > xp)
			lo = mid;
		else
			hi = mid;
	}
	*h = -log2(0.5 * (lo + hi)) / COMP_B;
	return QRT_OK;
}

/* ---- 6.3.5 t-tuple and 6.3.6 LRS: suffix array -------------------------- */
/* Prefix-doubling suffix array with counting sorts: O(n log n) worst case
 * (constant data), a few rounds for random data. The first round ranks the
 * suffixes by their first K symbols at once, K symbols of `bits` bits packed
 * into at most 16 bits (K = 16 for binary data: 4 doubling rounds saved), as
 * long as the 2^(K bits) (K + 1) keys fit the cnt array (cnt_cap entries).
 * Key = the K symbols, zeros past the end, times K + 1, plus the symbols
 * actually there (min(n - i, K)): a suffix that ends sorts before a longer
 * one with the same start, which is the order a suffix array needs. */
static uint32_t *suffix_array(const uint8_t *s, uint32_t n, unsigned bits,
			      size_t cnt_cap, uint32_t *sa, uint32_t *rk,
			      uint32_t *tmp, uint32_t *cnt)
{
	uint32_t i, k, m = 256, p, r, K = 1;

	while ((K + 1) * bits <= 16 &&
	       ((size_t)1 << ((K + 1) * bits)) * (K + 2) + 1 <= cnt_cap)
		K++;
	if (K == 1) {
		memset(cnt, 0, 257 * sizeof *cnt);
		for (i = 0; i < n; i++)
			cnt[s[i] + 1]++;
		for (i = 1; i <= 256; i++)
			cnt[i] += cnt[i - 1];
		for (i = 0; i < n; i++)
			sa[cnt[s[i]]++] = i;
		for (i = 0; i < n; i++)
			rk[i] = s[i];
	} else {
		uint32_t P = 0, mask = (uint32_t)(((uint64_t)1 << (K * bits)) - 1u);
		m = (uint32_t)(((size_t)1 << (K * bits)) * (K + 1));
		/* P: the K symbols from i, rolled in from the right */
		for (i = 0; i < K; i++)
			P = (P << bits) | (i < n ? s[i] : 0u);
		for (i = 0; i < n; i++) {
			uint32_t have = n - i < K ? n - i : K;
			rk[i] = (P & mask) * (K + 1) + have;
			P = (P << bits) | (i + K < n ? s[i + K] : 0u);
		}
		memset(cnt, 0, (m + 1) * sizeof *cnt);
		for (i = 0; i < n; i++)
			cnt[rk[i] + 1]++;
		for (i = 1; i <= m; i++)
			cnt[i] += cnt[i - 1];
		for (i = 0; i < n; i++)
			sa[cnt[rk[i]]++] = i;
	}
	if (n == 1)
		return rk;
	for (k = K;; k <<= 1) {
		uint32_t *t;
		p = 0;
		for (i = n - (k < n ? k : n); i < n; i++)
			tmp[p++] = i;
		for (i = 0; i < n; i++)
			if (sa[i] >= k)
				tmp[p++] = sa[i] - k;
		memset(cnt, 0, (m + 1) * sizeof *cnt);
		for (i = 0; i < n; i++)
			cnt[rk[i] + 1]++;
		for (i = 1; i <= m; i++)
			cnt[i] += cnt[i - 1];
		for (i = 0; i < n; i++)
			sa[cnt[rk[tmp[i]]]++] = tmp[i];
		tmp[sa[0]] = 0;
		r = 0;
		for (i = 1; i < n; i++) {
			uint32_t a = sa[i - 1], b = sa[i];
			int64_t ra = a + k < n ? (int64_t)rk[a + k] : -1;
			int64_t rb = b + k < n ? (int64_t)rk[b + k] : -1;
			if (rk[a] != rk[b] || ra != rb)
				r++;
			tmp[b] = r;
		}
		t = rk;
		rk = tmp;
		tmp = t;
		m = r + 1;
		if (m == n || k >= n)
			break;
	}
	return rk; /* the final ranks, in whichever buffer the swaps left them */
}

/* Working arrays of the tuple estimators, carved from the caller's scratch. */
struct tuple_work {
	uint64_t *pairs; /* pairs[h]: pairs of positions whose LCP is exactly h */
	uint32_t *best;  /* best[h]: largest group of suffixes sharing a prefix of length h */
	uint32_t maxlcp;
};

static size_t tuple_scratch(size_t n)
{
	return (size_t)8 * (n + 1) + (size_t)4 * (4 * (size_t)n + 260);
}

static int tuple_analyse(const uint8_t *s, size_t n, unsigned bits, void *scratch,
			 struct tuple_work *w)
{
	uint64_t *pairs = scratch;
	uint32_t *A = (uint32_t *)(pairs + n + 1);
	uint32_t *B = A + n, *C = B + n, *cnt = C + n, *best;
	uint32_t *sa = A, *rk, *lcp, *stack, i, h, top, nn = (uint32_t)n;

	rk = suffix_array(s, nn, bits, n + 260, sa, B, C, cnt);
	lcp = rk == B ? C : B;
	/* Kasai: lcp[r] = LCP(sa[r-1], sa[r]) */
	h = 0;
	for (i = 0; i < nn; i++) {
		if (rk[i] > 0) {
			uint32_t j = sa[rk[i] - 1];
			while (i + h < nn && j + h < nn && s[i + h] == s[j + h])
				h++;
			lcp[rk[i]] = h;
			if (h > 0)
				h--;
		} else {
			lcp[0] = 0;
			h = 0;
		}
	}
	/* For each lcp[k] (k = 1..n-1), the intervals in which it is the
	 * rightmost minimum: (k - left) * (right - k) pairs of suffixes with
	 * that LCP; right - left suffixes share its prefix. */
	memset(pairs, 0, (n + 1) * sizeof *pairs);
	best = cnt; /* n + 1 entries */
	memset(best, 0, (n + 1) * sizeof *best);
	stack = sa; /* sa is no longer needed */
	top = 0;
	w->maxlcp = 0;
	for (i = 1; i <= nn; i++) {
		uint32_t v = i < nn ? lcp[i] : 0;
		while (top > 0 && lcp[stack[top - 1]] >= v) {
			uint32_t k = stack[--top];
			uint32_t left = top > 0 ? stack[top - 1] : 0;
			uint32_t hk = lcp[k];
			pairs[hk] += (uint64_t)(k - left) * (uint64_t)(i - k);
			if (i - left > best[hk])
				best[hk] = i - left;
			if (hk > w->maxlcp)
				w->maxlcp = hk;
		}
		if (i < nn)
			stack[top++] = i;
	}
	w->pairs = pairs;
	w->best = best;
	return QRT_OK;
}

/* Most common t-tuple counts Q[t] (t = 1..maxlcp) and pairs with LCP >= t,
 * from the per-h arrays, in place: best[t] becomes Q[t], pairs[t] the
 * suffix sum. */
static void tuple_cumulate(struct tuple_work *w, size_t n)
{
	uint32_t t;
	uint32_t runmax = 1;
	uint64_t acc = 0;
	(void)n;
	for (t = w->maxlcp;; t--) {
		if (w->best[t] > runmax)
			runmax = w->best[t];
		w->best[t] = runmax;
		acc += w->pairs[t];
		w->pairs[t] = acc;
		if (t == 0)
			break;
	}
}

/* t-tuple (lrs == 0) or LRS (lrs == 1) from the cumulated counts. */
static int tuple_eval(const struct tuple_work *w, size_t n, int lrs, double *h)
{
	uint32_t t, tmax;
	double pmax = 0.0;

	/* Q[t] for t > maxlcp is 1 (every tuple unique) */
	if (w->maxlcp < 1 || w->best[1] < 35)
		return QRT_ERANGE;
	for (tmax = 1; tmax + 1 <= w->maxlcp && w->best[tmax + 1] >= 35; tmax++)
		;
	if (!lrs) {
		for (t = 1; t <= tmax; t++) {
			double p = pow((double)w->best[t] / (double)(n - t + 1), 1.0 / t);
			if (p > pmax)
				pmax = p;
		}
	} else {
		uint32_t u = tmax + 1, nu = w->maxlcp;
		if (u > nu)
			return QRT_ERANGE;
		for (t = u; t <= nu; t++) {
			double m = (double)(n - t + 1);
			double p = pow((double)w->pairs[t] / (m * (m - 1.0) / 2.0), 1.0 / t);
			if (p > pmax)
				pmax = p;
		}
	}
	*h = -log2(upper_bound(pmax, (double)n));
	return QRT_OK;
}

static int est_tuple(const uint8_t *s, size_t n, unsigned bits, void *scratch, int lrs,
		     double *h)
{
	struct tuple_work w;
	tuple_analyse(s, n, bits, scratch, &w);
	tuple_cumulate(&w, n);
	return tuple_eval(&w, n, lrs, h);
}

/* ---- predictors: 6.3.7 - 6.3.10 ----------------------------------------- */
/* P(longest run of successes in N trials < r) = 0.99 solved for p, with x
 * from the standard's ten fixed-point iterations. */
static double plocal_f(double p, double N, double r)
{
	double q = 1.0 - p, x = 1.0;
	int j;
	for (j = 0; j < 10; j++)
		x = 1.0 + q * pow(p, r) * pow(x, r + 1.0);
	return (1.0 - p * x) / ((r + 1.0 - r * x) * q) / exp((N + 1.0) * log(x));
}

/* see qrt/stats.h */
double qrt_sp90b_plocal(uint64_t N, uint64_t r)
{
	double lo = 0.0, hi = 1.0, n = (double)N, rr = (double)r;
	int it;
	for (it = 0; it < 100; it++) {
		double mid = 0.5 * (lo + hi);
		double f = plocal_f(mid, n, rr);
		if (f > 0.99)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

struct pred_tally {
	uint64_t N, C, run, longest;
};

static inline void tally(struct pred_tally *t, int hit)
{
	t->N++;
	if (hit) {
		t->C++;
		if (++t->run > t->longest)
			t->longest = t->run;
	} else {
		t->run = 0;
	}
}

/* k: the alphabet size (NIST's alph_size); 1/k is the floor of P. */
static double pred_entropy(const struct pred_tally *t, unsigned k)
{
	double N = (double)t->N, pg, pl, p;
	pg = (double)t->C / N;
	if (t->C == 0)
		pg = 1.0 - pow(0.01, 1.0 / N);
	else
		pg = upper_bound(pg, N);
	pl = qrt_sp90b_plocal(t->N, t->longest + 1);
	p = pg > pl ? pg : pl;
	if (p < 1.0 / (double)k)
		p = 1.0 / (double)k;
	return -log2(p);
}

/* 6.3.7: most common value in windows of 63, 255, 1023, 4095 samples. */
struct mcw_win {
	uint32_t cnt[256];
	uint32_t last[256];
	int mode;
};

static int est_multimcw(const uint8_t *s, size_t n, unsigned bits, unsigned kalph,
			void *scratch, double *h)
{
	static const uint32_t wl[4] = { 63, 255, 1023, 4095 };
	struct mcw_win *W = scratch;
	uint64_t score[4] = { 0, 0, 0, 0 };
	struct pred_tally t = { 0, 0, 0, 0 };
	unsigned k = 1u << bits, v;
	size_t i;
	int j, winner = 0;

	if (n < 64)
		return QRT_ERANGE;
	memset(W, 0, 4 * sizeof *W);
	for (j = 0; j < 4; j++)
		W[j].mode = -1;
	for (i = 1; i < n; i++) {
		int freq[4];
		for (j = 0; j < 4; j++) {
			struct mcw_win *w = &W[j];
			unsigned a = s[i - 1];
			int rem = -1;
			w->cnt[a]++;
			w->last[a] = (uint32_t)(i - 1);
			if (i - 1 >= wl[j]) {
				rem = s[i - 1 - wl[j]];
				w->cnt[rem]--;
			}
			if (rem == w->mode && rem != (int)a) {
				/* the mode lost a count: rescan, ties to the most recent */
				int m = -1;
				for (v = 0; v < k; v++)
					if (w->cnt[v] > 0 &&
					    (m < 0 || w->cnt[v] > w->cnt[m] ||
					     (w->cnt[v] == w->cnt[m] && w->last[v] > w->last[m])))
						m = (int)v;
				w->mode = m;
			} else if (w->mode < 0 || w->cnt[a] >= w->cnt[w->mode]) {
				w->mode = (int)a; /* a is the most recent value */
			}
			freq[j] = i >= wl[j] ? w->mode : -1;
		}
		if (i < wl[0])
			continue;
		tally(&t, freq[winner] == s[i]);
		for (j = 0; j < 4; j++)
			if (freq[j] == s[i]) {
				score[j]++;
				if (score[j] >= score[winner])
					winner = j;
			}
	}
	*h = pred_entropy(&t, kalph);
	return QRT_OK;
}

/* 6.3.8: lags 1..128. */
static int est_lag(const uint8_t *s, size_t n, unsigned kalph, void *scratch, double *h)
{
	uint64_t *score = scratch, wscore = 0;
	struct pred_tally t = { 0, 0, 0, 0 };
	size_t i, d, dmax;
	size_t winner = 1;

	if (n < 64)
		return QRT_ERANGE;
	memset(score, 0, 129 * sizeof *score);
	for (i = 1; i < n; i++) {
		uint8_t x = s[i];
		dmax = i < 128 ? i : 128;
		tally(&t, winner <= i && s[i - winner] == x);
		/* score[d]++ on a hit, and the winner moves to d when its score
		 * reaches the winner's (wscore is the winner's score), written
		 * without branches: the hits of random data are unpredictable */
		for (d = 1; d <= dmax; d++) {
			unsigned hit = s[i - d] == x;
			uint64_t sd = score[d] + hit;
			int take = hit & (sd >= wscore);
			score[d] = sd;
			winner = take ? d : winner;
			wscore = take ? sd : wscore;
		}
	}
	*h = pred_entropy(&t, kalph);
	return QRT_OK;
}

/* Counting tables for MultiMMC and LZ78Y: open addressing over entries that
 * name a context by its position in the data (so keys are exact, never
 * hashes), its length d, and for a count entry the next value y. A context
 * entry keeps the running argmax of its counts (counts only grow, ties go
 * to the larger y). Entries never move, so pointers to them stay valid. */
struct ctab_slot {
	uint32_t pos;    /* first position of the context in s */
	uint32_t cnt;    /* count (pair) or best count (context) */
	uint8_t tag;     /* 0 empty, 1 context, 2 pair */
	uint8_t d;       /* context length */
	uint8_t y;       /* pair: next value; context: argmax */
	uint8_t pad;
	uint32_t hash;
};

struct ctab {
	struct ctab_slot *slot;
	size_t mask, used, limit;
	const uint8_t *s;
};

static int ctab_init(struct ctab *T, const uint8_t *s, void *scratch, size_t size)
{
	size_t cap = 1024;
	if (size < cap * sizeof(struct ctab_slot))
		return QRT_ENOSPC;
	while (cap * 2 * sizeof(struct ctab_slot) <= size)
		cap *= 2;
	T->slot = scratch;
	T->mask = cap - 1;
	T->used = 0;
	T->limit = cap - cap / 8;
	T->s = s;
	memset(T->slot, 0, cap * sizeof *T->slot);
	return QRT_OK;
}

static inline uint32_t fin32(uint64_t x)
{
	x ^= x >> 33;
	x *= UINT64_C(0xFF51AFD7ED558CCD);
	x ^= x >> 33;
	return (uint32_t)x;
}

/* Hashes of the contexts ending at e (inclusive) of lengths 1..dmax. */
static void ctx_hashes(const uint8_t *s, size_t e, unsigned dmax, uint32_t *h)
{
	uint64_t x = UINT64_C(0x9E3779B97F4A7C15);
	unsigned d;
	for (d = 1; d <= dmax; d++) {
		x = (x ^ s[e + 1 - d]) * UINT64_C(0x100000001B3);
		h[d] = fin32(x + d);
	}
}

static inline uint32_t pair_hash(uint32_t ch, unsigned y)
{
	return fin32(((uint64_t)ch << 9) ^ (y + 1) ^ UINT64_C(0xC2B2AE3D27D4EB4F));
}

/* Finds the context of length d at pos (hash hv), or the pair (ctx, y) when
 * tag is 2; inserts it when create. NULL when absent, or when full (*full). */
static struct ctab_slot *ctab_get(struct ctab *T, size_t pos, unsigned d, int tag,
				  unsigned y, uint32_t hv, int create, int *full)
{
	size_t i = hv & T->mask;
	for (;;) {
		struct ctab_slot *e = &T->slot[i];
		if (e->tag == 0) {
			if (!create)
				return NULL;
			if (T->used >= T->limit) {
				*full = 1;
				return NULL;
			}
			e->tag = (uint8_t)tag;
			e->d = (uint8_t)d;
			e->y = (uint8_t)y;
			e->pos = (uint32_t)pos;
			e->cnt = 0;
			e->hash = hv;
			T->used++;
			return e;
		}
		if (e->hash == hv && e->tag == tag && e->d == d &&
		    (tag == 1 || e->y == y) && !memcmp(T->s + e->pos, T->s + pos, d))
			return e;
		i = (i + 1) & T->mask;
	}
}

/* One more count for context c -> y (pair hash ph); keeps c's argmax. */
static void bump(struct ctab_slot *c, struct ctab_slot *p, unsigned y)
{
	p->cnt++;
	if (p->cnt > c->cnt || (p->cnt == c->cnt && y > c->y)) {
		c->cnt = p->cnt;
		c->y = (uint8_t)y;
	}
}

#define MMC_D 16
#define MMC_MAXENTRIES 100000

static size_t mmc_entries(size_t n)
{
	size_t per = n < MMC_MAXENTRIES ? n : MMC_MAXENTRIES;
	return 2 * MMC_D * per; /* contexts and pairs */
}

/* Contexts ending at i-2 (learning at step i) are the ones ending at i-1
 * at step i-1 (prediction): their hashes and entries carry over. */
static int est_multimmc(const uint8_t *s, size_t n, unsigned kalph, void *scratch,
			size_t size, double *h)
{
	struct ctab T;
	uint64_t score[MMC_D + 1], entries[MMC_D + 1];
	uint32_t hprev[MMC_D + 1], hcur[MMC_D + 1];
	struct ctab_slot *cprev[MMC_D + 1], *ccur[MMC_D + 1];
	struct pred_tally t = { 0, 0, 0, 0 };
	size_t i;
	unsigned d, winner = 1;
	int full = 0, rc;

	if (n < 64)
		return QRT_ERANGE;
	rc = ctab_init(&T, s, scratch, size);
	if (rc)
		return rc;
	memset(score, 0, sizeof score);
	memset(entries, 0, sizeof entries);
	/* step i = 1 would predict s[1] from s[0]: only its contexts matter */
	ctx_hashes(s, 0, 1, hprev);
	cprev[1] = NULL;
	for (i = 2; i < n; i++) {
		unsigned y = s[i - 1], dl = i - 1 < MMC_D ? (unsigned)(i - 1) : MMC_D;
		unsigned dp = i < MMC_D ? (unsigned)i : MMC_D;
		int pred[MMC_D + 1];
		/* learn: context s[i-d-1 .. i-2] was followed by s[i-1] (d < i) */
		for (d = 1; d <= dl; d++) {
			size_t pos = i - d - 1;
			uint32_t ph = pair_hash(hprev[d], y);
			struct ctab_slot *c = cprev[d], *p = NULL;
			if (c)
				p = ctab_get(&T, pos, d, 2, y, ph, 0, &full);
			if (!p) {
				if (entries[d] >= MMC_MAXENTRIES)
					continue;
				if (!c)
					c = ctab_get(&T, pos, d, 1, 0, hprev[d], 1, &full);
				if (c)
					p = ctab_get(&T, pos, d, 2, y, ph, 1, &full);
				if (!p)
					return QRT_ENOSPC;
				entries[d]++;
			}
			bump(c, p, y);
		}
		/* predict from s[i-d .. i-1] (d <= i) */
		ctx_hashes(s, i - 1, dp, hcur);
		for (d = 1; d <= dp; d++) {
			ccur[d] = ctab_get(&T, i - d, d, 1, 0, hcur[d], 0, &full);
			pred[d] = ccur[d] ? ccur[d]->y : -1;
		}
		for (; d <= MMC_D; d++)
			pred[d] = -1;
		tally(&t, pred[winner] == s[i]);
		for (d = 1; d <= MMC_D; d++)
			if (pred[d] == s[i]) {
				score[d]++;
				if (score[d] >= score[winner])
					winner = d;
			}
		memcpy(hprev, hcur, sizeof hcur);
		memcpy(cprev, ccur, sizeof ccur);
	}
	*h = pred_entropy(&t, kalph);
	return QRT_OK;
}

#define LZ_B 16
#define LZ_MAXDICT 65536

static size_t lz_entries(size_t n, unsigned bits)
{
	size_t pairs = (size_t)LZ_B * n, lim = (size_t)LZ_MAXDICT << bits;
	return LZ_MAXDICT + (pairs < lim ? pairs : lim);
}

static int est_lz78y(const uint8_t *s, size_t n, unsigned kalph, void *scratch,
		     size_t size, double *h)
{
	struct ctab T;
	struct pred_tally t = { 0, 0, 0, 0 };
	uint32_t hprev[LZ_B + 1], hcur[LZ_B + 1];
	struct ctab_slot *cprev[LZ_B + 1], *ccur[LZ_B + 1];
	size_t i, dict = 0;
	unsigned j;
	int full = 0, rc;

	if (n < 64)
		return QRT_ERANGE;
	rc = ctab_init(&T, s, scratch, size);
	if (rc)
		return rc;
	/* contexts ending at B-1 (learned at the first step, i = B+1) */
	ctx_hashes(s, LZ_B - 1, LZ_B, hprev);
	for (j = 1; j <= LZ_B; j++)
		cprev[j] = NULL;
	/* 0-based: predict s[i] for i = B+1 .. n-1 */
	for (i = LZ_B + 1; i < n; i++) {
		int prediction = -1;
		uint32_t maxcount = 0;
		unsigned y = s[i - 1];
		/* learn: contexts s[i-j-1 .. i-2], next value s[i-1] */
		for (j = LZ_B; j >= 1; j--) {
			size_t pos = i - j - 1;
			struct ctab_slot *c = cprev[j], *p;
			if (!c && dict < LZ_MAXDICT) {
				c = ctab_get(&T, pos, j, 1, 0, hprev[j], 1, &full);
				if (!c)
					return QRT_ENOSPC;
				dict++;
			}
			if (!c)
				continue;
			p = ctab_get(&T, pos, j, 2, y, pair_hash(hprev[j], y), 1, &full);
			if (!p)
				return QRT_ENOSPC;
			bump(c, p, y);
		}
		/* predict: the longest... every context s[i-j .. i-1] in D, the
		 * strictly larger count wins, longer contexts first */
		ctx_hashes(s, i - 1, LZ_B, hcur);
		for (j = LZ_B; j >= 1; j--) {
			struct ctab_slot *c = ctab_get(&T, i - j, j, 1, 0, hcur[j], 0, &full);
			ccur[j] = c;
			if (c && c->cnt > maxcount) {
				prediction = c->y;
				maxcount = c->cnt;
			}
		}
		tally(&t, prediction == s[i]);
		memcpy(hprev, hcur, sizeof hcur);
		memcpy(cprev, ccur, sizeof ccur);
	}
	*h = pred_entropy(&t, kalph);
	return QRT_OK;
}

/* ---- MultiMMC and LZ78Y on binary data: direct-indexed tables --------- */
/* For bits == 1 a context of length d (<= 16) is a d-bit number, so the
 * counts of every context and next bit fit a direct table: cnt[base(d) +
 * 2 ctx + y], base(d) = 2^(d+1) - 4, 2^18 - 4 entries in all. A context
 * exists when one of its two counts is non-zero (the hashed tables create a
 * context only together with a count), and its prediction is the larger
 * count, ties to 1, which is what the hashed tables' running argmax gives:
 * the same numbers, at a fraction of the time (qrt_sp90b_estimate() takes
 * this path when the scratch holds BIN_TABLE_BYTES). */
#define BIN_BASE(d) (((size_t)1 << ((d) + 1)) - 4u)
#define BIN_TABLE_BYTES (BIN_BASE(17) * sizeof(uint32_t))

static int est_multimmc_bin(const uint8_t *s, size_t n, void *scratch, double *h)
{
	uint32_t *cnt = scratch, H = 0;
	uint64_t score[MMC_D + 1], wscore = 0;
	uint32_t entries[MMC_D + 1];
	struct pred_tally t = { 0, 0, 0, 0 };
	size_t i;
	unsigned d, winner = 1;

	if (n < 64)
		return QRT_ERANGE;
	memset(cnt, 0, BIN_TABLE_BYTES);
	memset(score, 0, sizeof score);
	memset(entries, 0, sizeof entries);
	H = s[0];
	for (i = 2; i < n; i++) {
		unsigned y = s[i - 1], dl = i - 1 < MMC_D ? (unsigned)(i - 1) : MMC_D;
		unsigned dp = i < MMC_D ? (unsigned)i : MMC_D;
		int pred[MMC_D + 1];
		/* H: s[i-2] in bit 0, s[i-3] in bit 1, ...: learn the contexts
		 * ending at i-2 followed by y = s[i-1] */
		for (d = 1; d <= dl; d++) {
			uint32_t *c = cnt + BIN_BASE(d) + 2u * (H & ((1u << d) - 1u)) + y;
			if (*c == 0) {
				if (entries[d] >= MMC_MAXENTRIES)
					continue;
				entries[d]++;
			}
			++*c;
		}
		H = (H << 1) | y; /* now ends at i-1: predict s[i] */
		for (d = 1; d <= dp; d++) {
			const uint32_t *c = cnt + BIN_BASE(d) + 2u * (H & ((1u << d) - 1u));
			pred[d] = (c[0] | c[1]) ? (c[1] >= c[0]) : -1;
		}
		for (; d <= MMC_D; d++)
			pred[d] = -1;
		tally(&t, pred[winner] == s[i]);
		for (d = 1; d <= MMC_D; d++) {
			int take = pred[d] == s[i];
			score[d] += (unsigned)take;
			take &= score[d] >= wscore;
			winner = take ? d : winner;
			wscore = take ? score[d] : wscore;
		}
	}
	*h = pred_entropy(&t, 2);
	return QRT_OK;
}

static int est_lz78y_bin(const uint8_t *s, size_t n, void *scratch, double *h)
{
	uint32_t *cnt = scratch, H = 0;
	struct pred_tally t = { 0, 0, 0, 0 };
	size_t i, dict = 0;
	unsigned j;

	if (n < 64)
		return QRT_ERANGE;
	memset(cnt, 0, BIN_TABLE_BYTES);
	for (i = 0; i < LZ_B; i++)
		H = (H << 1) | s[i]; /* ends at B-1 */
	for (i = LZ_B + 1; i < n; i++) {
		int prediction = -1;
		uint32_t maxcount = 0;
		unsigned y = s[i - 1];
		/* learn: contexts ending at i-2 (H), next value s[i-1] */
		for (j = LZ_B; j >= 1; j--) {
			uint32_t *c = cnt + BIN_BASE(j) + 2u * (H & ((1u << j) - 1u));
			if ((c[0] | c[1]) == 0) {
				if (dict >= LZ_MAXDICT)
					continue;
				dict++;
			}
			c[y]++;
		}
		H = (H << 1) | y;
		/* predict: the strictly larger count wins, longer contexts first */
		for (j = LZ_B; j >= 1; j--) {
			const uint32_t *c = cnt + BIN_BASE(j) + 2u * (H & ((1u << j) - 1u));
			uint32_t m = c[1] >= c[0] ? c[1] : c[0];
			if (m > maxcount) {
				maxcount = m;
				prediction = c[1] >= c[0];
			}
		}
		tally(&t, prediction == s[i]);
	}
	*h = pred_entropy(&t, 2);
	return QRT_OK;
}

/* ---- dispatch ---------------------------------------------------------- */
static size_t ctab_bytes(size_t entries)
{
	size_t cap = 1024;
	while (cap - cap / 8 < entries + 1)
		cap <<= 1;
	return cap * sizeof(struct ctab_slot);
}

/* see qrt/stats.h */
size_t qrt_sp90b_scratch_size(int est, size_t n, unsigned bits)
{
	if (bits < 1 || bits > 8 || n > UINT32_MAX - 1024)
		return 0;
	switch (est) {
	case QRT_SP90B_COMPRESSION:
		return (n / COMP_B + 1) * sizeof(double);
	case QRT_SP90B_TTUPLE:
	case QRT_SP90B_LRS:
		return tuple_scratch(n);
	case QRT_SP90B_MULTI_MCW:
		return 4 * sizeof(struct mcw_win);
	case QRT_SP90B_LAG:
		return 129 * sizeof(uint64_t);
	case QRT_SP90B_MULTI_MMC:
		return bits == 1 ? BIN_TABLE_BYTES : ctab_bytes(mmc_entries(n));
	case QRT_SP90B_LZ78Y:
		return bits == 1 ? BIN_TABLE_BYTES : ctab_bytes(lz_entries(n, bits));
	default:
		return 0;
	}
}

/* see qrti_stats.h */
int qrti_sp90b_tuples(const uint8_t *s, size_t n, unsigned bits, void *scratch,
		      double *h_tuple, int *rc_tuple, double *h_lrs, int *rc_lrs)
{
	struct tuple_work w;
	if (n < 2 || n > UINT32_MAX - 1024) {
		*rc_tuple = *rc_lrs = QRT_ERANGE;
		return QRT_OK;
	}
	tuple_analyse(s, n, bits, scratch, &w);
	tuple_cumulate(&w, n);
	*rc_tuple = tuple_eval(&w, n, 0, h_tuple);
	*rc_lrs = tuple_eval(&w, n, 1, h_lrs);
	if (*rc_tuple == QRT_OK)
		*h_tuple = clamp_h(*h_tuple, bits);
	if (*rc_lrs == QRT_OK)
		*h_lrs = clamp_h(*h_lrs, bits);
	return QRT_OK;
}

/* see qrti_stats.h */
int qrti_sp90b_estimate(int est, const uint8_t *s, size_t n, unsigned bits,
			unsigned kalph, void *scratch, size_t scratch_size, double *h)
{
	size_t need, i;
	int rc;
	unsigned lim;

	if (est < 0 || est >= QRT_SP90B_NEST || bits < 1 || bits > 8 || !h ||
	    (n > 0 && !s))
		return QRT_EINVAL;
	if (qrt_sp90b_binary_only(est) && bits != 1)
		return QRT_EINVAL;
	lim = 1u << bits;
	if (kalph < 2 || kalph > lim)
		return QRT_EINVAL;
	for (i = 0; i < n; i++)
		if (s[i] >= lim)
			return QRT_EINVAL;
	if (n < 2 || n > UINT32_MAX - 1024)
		return QRT_ERANGE;
	need = qrt_sp90b_scratch_size(est, n, bits);
	if (est == QRT_SP90B_MULTI_MMC || est == QRT_SP90B_LZ78Y)
		need = scratch_size < need ? scratch_size : need; /* may suffice */
	if (need > 0 && (!scratch || scratch_size < need))
		return QRT_ENOSPC;
	if (need > 0 && ((uintptr_t)scratch & 7u)) /* stated in qrt/stats.h */
		return QRT_EINVAL;
	switch (est) {
	case QRT_SP90B_MCV: rc = est_mcv(s, n, h); break;
	case QRT_SP90B_COLLISION: rc = est_collision(s, n, h); break;
	case QRT_SP90B_MARKOV: rc = est_markov(s, n, h); break;
	case QRT_SP90B_COMPRESSION: rc = est_compression(s, n, scratch, h); break;
	case QRT_SP90B_TTUPLE: rc = est_tuple(s, n, bits, scratch, 0, h); break;
	case QRT_SP90B_LRS: rc = est_tuple(s, n, bits, scratch, 1, h); break;
	case QRT_SP90B_MULTI_MCW: rc = est_multimcw(s, n, bits, kalph, scratch, h); break;
	case QRT_SP90B_LAG: rc = est_lag(s, n, kalph, scratch, h); break;
	case QRT_SP90B_MULTI_MMC:
		rc = bits == 1 && need >= BIN_TABLE_BYTES
			     ? est_multimmc_bin(s, n, scratch, h)
			     : est_multimmc(s, n, kalph, scratch, need, h);
		break;
	default:
		rc = bits == 1 && need >= BIN_TABLE_BYTES
			     ? est_lz78y_bin(s, n, scratch, h)
			     : est_lz78y(s, n, kalph, scratch, need, h);
		break;
	}
	if (rc == QRT_OK)
		*h = clamp_h(*h, bits);
	return rc;
}

/* see qrt/stats.h */
int qrt_sp90b_estimate(int est, const uint8_t *s, size_t n, unsigned bits,
		       void *scratch, size_t scratch_size, double *h)
{
	return qrti_sp90b_estimate(est, s, n, bits, bits >= 1 && bits <= 8 ? 1u << bits : 0u,
				   scratch, scratch_size, h);
}
