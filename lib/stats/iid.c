/* SPDX-License-Identifier: MIT */
/* SP 800-90B section 5 IID tests: see qrt/stats.h. */
#include <math.h>
#include <string.h>

#include "qrt/mwc.h"
#include "qrt/stats.h"

static const char *const stat_names[QRT_IID_NSTAT] = {
	"excursion", "directional runs", "directional run length",
	"increases/decreases", "median runs", "median run length",
	"average collision", "maximum collision",
	"periodicity 1", "periodicity 2", "periodicity 8", "periodicity 16",
	"periodicity 32",
	"covariance 1", "covariance 2", "covariance 8", "covariance 16",
	"covariance 32"
};

static const unsigned lags[5] = { 1, 2, 8, 16, 32 };

/* see qrt/stats.h */
const char *qrt_iid_stat_name(int i)
{
	return i >= 0 && i < QRT_IID_NSTAT ? stat_names[i] : NULL;
}

/* Mean and median do not change under shuffling: computed once. */
struct iid_const {
	double mean;
	double median;
};

static void iid_prepare(const uint8_t *s, size_t n, struct iid_const *k)
{
	uint64_t cnt[256] = { 0 }, sum = 0, acc = 0;
	size_t i, lo = (n - 1) / 2, hi = n / 2;
	int v, mlo = -1, mhi = -1;
	for (i = 0; i < n; i++) {
		cnt[s[i]]++;
		sum += s[i];
	}
	k->mean = (double)sum / (double)n;
	/* the median: average of the middle two order statistics */
	for (v = 0; v < 256; v++) {
		acc += cnt[v];
		if (mlo < 0 && acc > lo)
			mlo = v;
		if (mhi < 0 && acc > hi) {
			mhi = v;
			break;
		}
	}
	k->median = 0.5 * (mlo + mhi);
}

static void iid_compute(const uint8_t *s, size_t n, const struct iid_const *k, double *t)
{
	uint32_t stamp[256];
	uint64_t per[5] = { 0 }, cov[5] = { 0 };
	uint64_t sum = 0, nruns = 1, inc = 0, mruns = 1;
	uint64_t run = 1, longest = 1, mrun = 1, mlongest = 1;
	uint64_t ncoll = 0, collsum = 0, collmax = 0;
	double exc = 0.0;
	size_t i, start;
	int dir, prevdir = 0, med, prevmed;
	unsigned j;

	for (i = 0; i < n; i++) {
		double d;
		sum += s[i];
		d = fabs((double)sum - (double)(i + 1) * k->mean);
		if (d > exc)
			exc = d;
	}
	t[QRT_IID_EXCURSION] = exc;

	/* directional: +1 when s[i] <= s[i+1], -1 otherwise */
	for (i = 0; i + 1 < n; i++) {
		dir = s[i] <= s[i + 1] ? 1 : -1;
		inc += dir > 0;
		if (i > 0) {
			if (dir == prevdir) {
				if (++run > longest)
					longest = run;
			} else {
				nruns++;
				run = 1;
			}
		}
		prevdir = dir;
	}
	t[QRT_IID_DIR_RUNS] = (double)nruns;
	t[QRT_IID_DIR_RUN_LEN] = (double)longest;
	t[QRT_IID_INC_DEC] = (double)(inc > n - 1 - inc ? inc : n - 1 - inc);

	/* median: +1 when s[i] >= median, -1 otherwise */
	prevmed = s[0] >= k->median;
	for (i = 1; i < n; i++) {
		med = s[i] >= k->median;
		if (med == prevmed) {
			if (++mrun > mlongest)
				mlongest = mrun;
		} else {
			mruns++;
			mrun = 1;
		}
		prevmed = med;
	}
	t[QRT_IID_MEDIAN_RUNS] = (double)mruns;
	t[QRT_IID_MEDIAN_RUN_LEN] = (double)mlongest;

	/* collisions: lengths of the segments ending at the first repeat */
	memset(stamp, 0, sizeof stamp);
	start = 0;
	for (i = 0; i < n; i++) {
		uint32_t tag = (uint32_t)(ncoll + 1);
		if (stamp[s[i]] == tag) {
			uint64_t len = i - start + 1;
			collsum += len;
			if (len > collmax)
				collmax = len;
			ncoll++;
			start = i + 1;
		} else {
			stamp[s[i]] = tag;
		}
	}
	t[QRT_IID_AVG_COLLISION] = ncoll ? (double)collsum / (double)ncoll : 0.0;
	t[QRT_IID_MAX_COLLISION] = (double)collmax;

	for (j = 0; j < 5; j++) {
		unsigned p = lags[j];
		for (i = 0; i + p < n; i++) {
			per[j] += s[i] == s[i + p];
			cov[j] += (uint64_t)s[i] * s[i + p];
		}
		t[QRT_IID_PERIODICITY_1 + j] = (double)per[j];
		t[QRT_IID_COVARIANCE_1 + j] = (double)cov[j];
	}
}

/* see qrt/stats.h */
int qrt_iid_statistics(const uint8_t *s, size_t n, double *t)
{
	struct iid_const k;
	if (!s || !t)
		return QRT_EINVAL;
	if (n < 2 || n > UINT32_MAX)
		return QRT_ERANGE;
	iid_prepare(s, n, &k);
	iid_compute(s, n, &k, t);
	return QRT_OK;
}

/* see qrt/stats.h */
int qrt_iid_permutation(const uint8_t *s, size_t n, uint32_t permutations,
			uint64_t seed, uint8_t *scratch, qrt_iid_result *r)
{
	struct iid_const k;
	double t0[QRT_IID_NSTAT], t[QRT_IID_NSTAT];
	uint32_t p, tail;
	qrt_mwc g;
	size_t i;
	int j;

	if (!s || !scratch || !r || permutations == 0)
		return QRT_EINVAL;
	if (n < 2 || n > UINT32_MAX)
		return QRT_ERANGE;
	memset(r, 0, sizeof *r);
	iid_prepare(s, n, &k);
	iid_compute(s, n, &k, t0);
	memcpy(scratch, s, n);
	qrt_mwc_seed64(&g, seed);
	for (p = 0; p < permutations; p++) {
		for (i = n - 1; i > 0; i--) {
			uint32_t jx;
			uint8_t tmp;
			qrt_mwc_bounded(&g, (uint32_t)(i + 1), &jx);
			tmp = scratch[i];
			scratch[i] = scratch[jx];
			scratch[jx] = tmp;
		}
		iid_compute(scratch, n, &k, t);
		for (j = 0; j < QRT_IID_NSTAT; j++) {
			r->c0[j] += t[j] > t0[j];
			r->c1[j] += t[j] == t0[j];
		}
	}
	r->permutations = permutations;
	tail = permutations / 2000;
	for (j = 0; j < QRT_IID_NSTAT; j++)
		if (r->c0[j] + r->c1[j] <= tail || r->c0[j] >= permutations - tail)
			r->rejected = 1;
	return QRT_OK;
}

/* log Gamma(x) for x >= 0.5 by Lanczos' approximation (g = 7, 9 terms; the
 * published coefficients, relative error about 1e-15). libm's lgamma() is
 * not used because it writes the global signgam (newlib, glibc), and the
 * core keeps no global state. */
static double log_gamma(double x)
{
	static const double p[9] = {
		0.99999999999980993, 676.5203681218851, -1259.1392167224028,
		771.32342877765313, -176.61502916214059, 12.507343278686905,
		-0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7
	};
	double a = p[0], t;
	int i;
	x -= 1.0;
	for (i = 1; i < 9; i++)
		a += p[i] / (x + i);
	t = x + 7.5;
	return 0.91893853320467274178 + (x + 0.5) * log(t) - t + log(a);
}

/* log Gamma(a) for any a > 0: below 0.5 through Gamma(a) = Gamma(a + 1) / a. */
static double log_gamma_pos(double a)
{
	return a < 0.5 ? log_gamma(a + 1.0) - log(a) : log_gamma(a);
}

/* t - log(1 + t) for t > -1 without the cancellation at small t: with
 * u = t / (2 + t), log(1 + t) = 2 atanh(u) = 2 (u + u^3/3 + u^5/5 + ...)
 * and t - 2u = t u, so t - log1p(t) = t u - 2 u^3 (1/3 + u^2/5 + ...). */
static double t_minus_log1p(double t)
{
	double u, u2, term, sum = 0;
	int k;
	if (t < -0.5 || t > 0.5)
		return t - log1p(t);
	u = t / (2.0 + t); /* |u| <= 1/3 */
	u2 = u * u;
	term = 1.0;
	for (k = 3; k < 80; k += 2) {
		double add = term / k;
		sum += add;
		if (add < 1e-18 * sum)
			break;
		term *= u2;
	}
	return t * u - 2.0 * u * u2 * sum;
}

/* log of Gamma*(a) = Gamma(a) / (sqrt(2 pi / a) (a / e)^a), Stirling's
 * series (Abramowitz and Stegun 6.1.40) for a >= 20, where its first
 * omitted term is below 1e-17. */
static double log_gamma_star(double a)
{
	double r = 1.0 / a, r2 = r * r;
	return r * (1.0 / 12 - r2 * (1.0 / 360 - r2 * (1.0 / 1260 - r2 * (1.0 / 1680 -
		r2 * (1.0 / 1188 - r2 * (691.0 / 360360))))));
}

/* x^a e^-x / Gamma(a): for a >= 20 as sqrt(a / 2 pi) exp(-a phi) / Gamma*(a)
 * with phi = t - log(1 + t), t = (x - a) / a, which keeps the digits that
 * a log x - x - log Gamma(a) (three numbers of size a log a) would cancel. */
static double gamma_prefix(double a, double x)
{
	if (a < 20.0)
		return exp(a * log(x) - x - log_gamma_pos(a));
	return sqrt(a / (2.0 * 3.14159265358979323846)) *
	       exp(-a * t_minus_log1p((x - a) / a) - log_gamma_star(a));
}

/* Temme's uniform expansion (DLMF 8.12.3-8.12.8) for a > 1e8: Q(a, x) =
 * erfc(eta sqrt(a/2)) / 2 + exp(-a eta^2 / 2) / sqrt(2 pi a) (c0(eta) +
 * O(1/a)), eta = sign(x - a) sqrt(2 phi), c0 = 1/(x/a - 1) - 1/eta. The
 * O(1/a) term is below 2e-3 / a times the 1/sqrt(2 pi a) factor, under 1e-15
 * here. Near eta = 0, c0 = -1/3 + eta/12 - 2 eta^2/135 + O(eta^3)
 * (DLMF 8.12.8). */
static double gamma_q_temme(double a, double x)
{
	double t = (x - a) / a, phi = t_minus_log1p(t);
	double eta = sqrt(2.0 * phi), c0;
	if (t < 0)
		eta = -eta;
	if (fabs(eta) < 1e-3)
		c0 = -1.0 / 3 + eta * (1.0 / 12 - eta * (2.0 / 135));
	else
		c0 = 1.0 / t - 1.0 / eta;
	return 0.5 * erfc(eta * sqrt(0.5 * a)) +
	       exp(-a * phi) / sqrt(2.0 * 3.14159265358979323846 * a) * c0;
}

/* Regularized upper incomplete gamma Q(a, x), a > 0: the power series of P
 * for x < a + 1, else the Legendre continued fraction (modified Lentz); both
 * need O(sqrt(a)) terms when x is near a, so the cap grows with it. */
static double gamma_q(double a, double x)
{
	double pre, sum, del, ap, b, c, d, h;
	long i, cap;

	if (x <= 0.0)
		return 1.0;
	if (x == INFINITY)
		return a == INFINITY ? NAN : 0.0;
	if (a == INFINITY)
		return 1.0;
	if (a > 1e8)
		return gamma_q_temme(a, x);
	pre = gamma_prefix(a, x);
	cap = 1000 + 20 * (long)sqrt(a);
	if (x < a + 1.0) {
		ap = a;
		sum = del = 1.0 / a;
		for (i = 0; i < cap; i++) {
			ap += 1.0;
			del *= x / ap;
			sum += del;
			if (fabs(del) < fabs(sum) * 1e-17)
				break;
		}
		return i < cap ? 1.0 - sum * pre : NAN;
	}
	b = x + 1.0 - a;
	c = 1.0 / 1e-300;
	d = 1.0 / b;
	h = d;
	for (i = 1; i < cap; i++) {
		double an = -i * (i - a);
		b += 2.0;
		d = an * d + b;
		if (fabs(d) < 1e-300)
			d = 1e-300;
		c = b + an / c;
		if (fabs(c) < 1e-300)
			c = 1e-300;
		d = 1.0 / d;
		del = d * c;
		h *= del;
		if (fabs(del - 1.0) < 1e-16)
			break;
	}
	return i < cap ? pre * h : NAN;
}

/* see qrt/stats.h */
double qrt_chisq_upper(double x, double df)
{
	if (!(df > 0.0) || x != x)
		return NAN;
	return gamma_q(0.5 * df, 0.5 * x);
}

/* Orders value indices by a key, ascending (insertion sort: at most 256). */
static void sort_by(int *idx, int m, const double *key)
{
	int i, j;
	for (i = 1; i < m; i++) {
		int v = idx[i];
		for (j = i; j > 0 && key[idx[j - 1]] > key[v]; j--)
			idx[j] = idx[j - 1];
		idx[j] = v;
	}
}

static int check_samples(const uint8_t *s, size_t n, unsigned bits)
{
	size_t i;
	if (!s || bits < 1 || bits > 8)
		return QRT_EINVAL;
	for (i = 0; i < n; i++)
		if (s[i] >> bits)
			return QRT_EINVAL;
	return QRT_OK;
}

/* see qrt/stats.h */
int qrt_iid_chisq_fit(const uint8_t *s, size_t n, unsigned bits, double *stat,
		      int *df, double *p)
{
	uint64_t cnt[256] = { 0 };
	double e[256], binexp[256], T = 0.0;
	int idx[256], bin[256], m = 0, nb = 0, v, d;
	size_t part = n / 10, i;
	double acc = 0.0;
	int rc = check_samples(s, n, bits);

	if (!rc && (!stat || !df || !p))
		rc = QRT_EINVAL;

	if (rc)
		return rc;
	if (part < 1)
		return QRT_ERANGE;
	for (i = 0; i < 10 * part; i++)
		cnt[s[i]]++;
	for (v = 0; v < 256; v++) {
		e[v] = (double)cnt[v] / 10.0;
		if (cnt[v])
			idx[m++] = v;
	}
	sort_by(idx, m, e);
	/* bins of expected count >= 5 per part, from the rarest value up; a
	 * short remainder joins the last bin */
	for (i = 0; i < (size_t)m; i++) {
		bin[idx[i]] = nb;
		acc += e[idx[i]];
		if (acc >= 5.0) {
			binexp[nb++] = acc;
			acc = 0.0;
		}
	}
	if (acc > 0.0) {
		if (nb == 0)
			return QRT_ERANGE;
		binexp[nb - 1] += acc;
		for (i = 0; i < (size_t)m; i++)
			if (bin[idx[i]] == nb)
				bin[idx[i]] = nb - 1;
	}
	if (nb < 2)
		return QRT_ERANGE;
	for (d = 0; d < 10; d++) {
		double o[256];
		int b;
		memset(o, 0, sizeof o);
		for (i = d * part; i < (d + 1) * part; i++)
			o[bin[s[i]]] += 1.0;
		for (b = 0; b < nb; b++)
			T += (o[b] - binexp[b]) * (o[b] - binexp[b]) / binexp[b];
	}
	*stat = T;
	*df = 9 * (nb - 1);
	*p = qrt_chisq_upper(T, *df);
	return QRT_OK;
}

/* see qrt/stats.h */
int qrt_iid_chisq_independence(const uint8_t *s, size_t n, unsigned bits,
			       uint32_t *table, double *stat, int *df, double *p)
{
	uint64_t cnt[256] = { 0 };
	double prob[256], negp[256], pcat[257], T = 0.0, pairs = (double)(n / 2);
	double need, acc;
	int idx[256], cat[256], m = 0, K, v, a, b;
	size_t i;
	int rc = check_samples(s, n, bits);

	if (!rc && (!table || !stat || !df || !p))
		rc = QRT_EINVAL;

	if (rc)
		return rc;
	if (!table)
		return QRT_EINVAL;
	if (n < 4 || n / 2 > UINT32_MAX)
		return QRT_ERANGE;
	for (i = 0; i < n; i++)
		cnt[s[i]]++;
	for (v = 0; v < 256; v++) {
		prob[v] = (double)cnt[v] / (double)n;
		negp[v] = -prob[v];
		if (cnt[v])
			idx[m++] = v;
	}
	sort_by(idx, m, negp); /* most frequent first */
	/* categories: runs of values in that order whose probability reaches
	 * sqrt(5 / pairs), so that every cell expects at least 5 pairs; a
	 * short remainder joins the last category */
	need = sqrt(5.0 / pairs);
	K = 0;
	acc = 0.0;
	memset(pcat, 0, sizeof pcat);
	for (v = 0; v < m; v++) {
		cat[idx[v]] = K;
		acc += prob[idx[v]];
		if (acc >= need) {
			pcat[K++] = acc;
			acc = 0.0;
		}
	}
	if (acc > 0.0) {
		if (K == 0)
			return QRT_ERANGE;
		pcat[K - 1] += acc;
		for (v = 0; v < m; v++)
			if (cat[idx[v]] == K)
				cat[idx[v]] = K - 1;
	}
	if (K < 2)
		return QRT_ERANGE;
	memset(table, 0, (size_t)K * K * sizeof *table);
	for (i = 0; i + 1 < n; i += 2)
		table[cat[s[i]] * K + cat[s[i + 1]]]++;
	for (a = 0; a < K; a++)
		for (b = 0; b < K; b++) {
			double ex = pairs * pcat[a] * pcat[b];
			double o = (double)table[a * K + b];
			T += (o - ex) * (o - ex) / ex;
		}
	*stat = T;
	*df = (K - 1) * (K - 1);
	*p = qrt_chisq_upper(T, *df);
	return QRT_OK;
}
