/* SPDX-License-Identifier: MIT */
/* The statistics of ent: see qrt/stats.h. */
#include <math.h>
#include <string.h>

#include "qrt/stats.h"
#include "qrti_stats.h"

/* see qrt/stats.h */
void qrt_ent_init(qrt_ent *e)
{
	memset(e, 0, sizeof *e);
}

/* (2^24 - 1)^2: ent's circle, with 24-bit coordinates from 6-byte groups. */
#define MC_RADIUS2 ((uint64_t)0xFFFFFF * 0xFFFFFF)

static inline uint32_t mc_inside(const uint8_t *g)
{
	uint64_t x = ((uint32_t)g[0] << 16) | ((uint32_t)g[1] << 8) | g[2];
	uint64_t y = ((uint32_t)g[3] << 16) | ((uint32_t)g[4] << 8) | g[5];
	return x * x + y * y <= MC_RADIUS2;
}

#define CHUNK 65536 /* keeps the 32-bit partial sums below 2^32 */

static void update_chunk(qrt_ent *e, const uint8_t *p, size_t n)
{
	uint32_t h[4][256];
	uint32_t scc = 0, inside = 0;
	size_t i, groups;
	int v;

	memset(h, 0, sizeof h);
	for (i = 0; i + 4 <= n; i += 4) {
		h[0][p[i]]++;
		h[1][p[i + 1]]++;
		h[2][p[i + 2]]++;
		h[3][p[i + 3]]++;
	}
	for (; i < n; i++)
		h[0][p[i]]++;
	for (v = 0; v < 256; v++)
		e->count[v] += (uint64_t)h[0][v] + h[1][v] + h[2][v] + h[3][v];

	/* serial correlation: products of neighbours (max 65025 * 65535 < 2^32) */
	if (e->total > 0)
		scc = e->last * p[0];
	else
		e->first = p[0];
	for (i = 0; i + 1 < n; i++)
		scc += (uint32_t)p[i] * p[i + 1];
	e->scc_sum += scc;
	e->last = p[n - 1];
	e->total += n;

	/* Monte Carlo: finish a pending group, then whole groups */
	i = 0;
	if (e->mc_fill > 0) {
		while (e->mc_fill < 6 && i < n)
			e->mc_buf[e->mc_fill++] = p[i++];
		if (e->mc_fill < 6)
			return;
		e->mc_tries++;
		e->mc_inside += mc_inside(e->mc_buf);
		e->mc_fill = 0;
	}
	groups = (n - i) / 6;
	e->mc_tries += groups;
	for (; groups > 0; groups--, i += 6)
		inside += mc_inside(p + i);
	e->mc_inside += inside;
	for (; i < n; i++)
		e->mc_buf[e->mc_fill++] = p[i];
}

/* see qrt/stats.h */
void qrt_ent_update(qrt_ent *e, const void *data, size_t n)
{
	const uint8_t *p = data;
	while (n > 0) {
		size_t take = n < CHUNK ? n : CHUNK;
		update_chunk(e, p, take);
		p += take;
		n -= take;
	}
}

/* ent's log2: log10 scaled, kept for bit-identical entropy. */
static double ent_log2(double x)
{
	return 3.32192809488736234787 * log10(x);
}

/* see qrt/stats.h */
int qrt_ent_final(const qrt_ent *e, qrt_ent_result *r)
{
	double total, cexp, chisq = 0.0, datasum = 0.0, ent = 0.0;
	double t1, t2, t3, den, num;
	int i;

	if (!e || !r)
		return QRT_EINVAL;
	if (e->total == 0)
		return QRT_ESTATE;
	/* Same operations in the same order as ent, so the doubles agree. */
	total = (double)e->total;
	cexp = total / 256.0;
	for (i = 0; i < 256; i++) {
		double c = (double)e->count[i];
		double a = c - cexp;
		double prob = qrti_dbl(c / total);
		chisq = qrti_dbl(chisq + qrti_dbl(qrti_dbl(a * a) / cexp));
		datasum = qrti_dbl(datasum + (double)i * c);
		if (prob > 0.0)
			ent = qrti_dbl(ent + qrti_dbl(prob * ent_log2(1 / prob)));
	}
	r->samples = e->total;
	r->entropy = ent;
	r->compression = (int)(short)(100 * (8 - ent) / 8.0);
	r->chisq = chisq;
	r->chisq_p = qrt_chisq_upper_ent(chisq, 255);
	r->mean = datasum / total;
	r->pi = 4.0 * ((double)e->mc_inside / (double)e->mc_tries);
	r->pi_error = 100.0 * (fabs(3.14159265358979323846 - r->pi) /
			       3.14159265358979323846);

	/* Serial correlation with ent's wrap-around (last byte times first).
	 * The sums are integers below 2^53, exact in double. */
	t1 = (double)(e->scc_sum + (uint64_t)e->last * e->first);
	t2 = (double)(uint64_t)datasum;
	t3 = 0.0;
	for (i = 0; i < 256; i++)
		t3 += (double)((uint64_t)i * i * e->count[i]);
	t2 = qrti_dbl(t2 * t2);
	den = qrti_dbl(qrti_dbl(total * t3) - t2);
	if (den == 0.0) {
		r->scc = -100000.0;
		r->scc_defined = 0;
	} else {
		num = qrti_dbl(qrti_dbl(total * t1) - t2);
		r->scc = num / den;
		r->scc_defined = r->scc >= -99999;
	}
	return QRT_OK;
}

/* Normal upper/lower tail of Adams (ACM algorithm 39), the coefficients
 * ent's chisq.c uses; returns P(Z < z). */
static double ent_poz(double z)
{
	double x, y, w;

	if (z == 0.0) {
		x = 0.0;
	} else {
		y = 0.5 * fabs(z);
		if (y >= 3.0) {
			x = 1.0;
		} else if (y < 1.0) {
			w = y * y;
			x = ((((((((0.000124818987 * w - 0.001075204047) * w +
				   0.005198775019) * w - 0.019198292004) * w +
				 0.059054035642) * w - 0.151968751364) * w +
			       0.319152932694) * w - 0.531923007300) * w +
			     0.797884560593) * y * 2.0;
		} else {
			y -= 2.0;
			x = (((((((((((((-0.000045255659 * y + 0.000152529290) * y -
					0.000019538132) * y - 0.000676904986) * y +
				      0.001390604284) * y - 0.000794620820) * y -
				    0.002034254874) * y + 0.006549791214) * y -
				  0.010557625006) * y + 0.011630447319) * y -
				0.009279453341) * y + 0.005353579108) * y -
			      0.002141268741) * y + 0.000535310849) * y +
			    0.999936657524;
		}
	}
	return z > 0.0 ? (x + 1.0) * 0.5 : (1.0 - x) * 0.5;
}

static double ent_ex(double x)
{
	return x < -20.0 ? 0.0 : exp(x);
}

/* see qrt/stats.h */
double qrt_chisq_upper_ent(double x, int df)
{
	double a, y = 0.0, s, e, c, z, lim;
	int even;

	if (x <= 0.0 || df < 1)
		return 1.0;
	if (x == INFINITY)
		return 0.0;
	a = 0.5 * x;
	even = (df % 2) == 0;
	if (df > 1)
		y = ent_ex(-a);
	s = even ? y : 2.0 * ent_poz(-sqrt(x));
	if (df <= 2)
		return s;
	lim = 0.5 * (df - 1.0);
	z = even ? 1.0 : 0.5;
	if (a == 0.0) /* x/2 underflowed: the series below is 0 * inf */
		return s > 1.0 ? 1.0 : s;
	if (a > 20.0) {
		/* log form: the terms would overflow */
		e = even ? 0.0 : 0.5723649429247000870717135; /* log(sqrt(pi)) */
		c = log(a);
		for (; z <= lim; z += 1.0) {
			e = log(z) + e;
			s += ent_ex(c * z - a - e);
		}
		return s > 1.0 ? 1.0 : s;
	}
	e = even ? 1.0 : 0.5641895835477562869480795 / sqrt(a); /* 1/sqrt(pi) */
	c = 0.0;
	for (; z <= lim; z += 1.0) {
		e = e * (a / z);
		c = c + e;
	}
	/* the normal tail's 1e-9 error can carry the sum past 1 */
	s = c * y + s;
	return s > 1.0 ? 1.0 : s;
}
