/* SPDX-License-Identifier: MIT */
/* Entropy pool: see qrt/pool.h. */
#include "qrt/pool.h"
#include "qrt/sha256.h"

#include <string.h>

void qrt_pool_init(qrt_pool *p)
{
	memset(p, 0, sizeof *p);
	p->min_sources = 1;
}

int qrt_pool_set_min(qrt_pool *p, uint32_t min_sources)
{
	if (!p || min_sources < 1 || min_sources > QRT_POOL_MAX)
		return QRT_EINVAL;
	p->min_sources = min_sources;
	return 0;
}

uint32_t qrt_pool_changes(qrt_pool *p, uint32_t *left, uint32_t *back)
{
	uint32_t l = 0, b = 0;
	if (p) {
		l = p->left_mask;
		b = p->back_mask;
		p->left_mask = p->back_mask = 0;
	}
	if (left)
		*left = l;
	if (back)
		*back = b;
	return l | b;
}

int qrt_pool_add(qrt_pool *p, qrt_source *s)
{
	if (!p || !s || !s->backend || s->state == QRT_SOURCE_CLOSED)
		return QRT_EINVAL;
	if (p->n >= QRT_POOL_MAX)
		return QRT_ENOSPC;
	p->src[p->n] = s;
	p->status[p->n] = 0;
	p->delivering_mask |= (uint32_t)1 << p->n;
	p->n++;
	return 0;
}

unsigned qrt_pool_contributors(const qrt_pool *p)
{
	uint32_t m = p->contributed_mask;
	unsigned c = 0;
	while (m) {
		c += m & 1u;
		m >>= 1;
	}
	return c;
}

/* One pool block: SHA-256 over (name, NUL, 32 conditioned bytes) of every
 * source that delivers. */
static int pool_block(qrt_pool *p, uint8_t digest[QRT_SHA256_SIZE])
{
	uint8_t part[QRT_SHA256_SIZE];
	qrt_sha256 h;
	uint32_t i, got = 0, gone;
	qrt_sha256_init(&h);
	p->contributed_mask = 0;
	for (i = 0; i < p->n; i++) {
		qrt_source *s = p->src[i];
		int rc = qrt_source_read(s, part, sizeof part);
		p->status[i] = rc;
		if (rc)
			continue;
		qrt_sha256_update(&h, s->backend->name, strlen(s->backend->name) + 1);
		qrt_sha256_update(&h, part, sizeof part);
		p->contributed_mask |= (uint32_t)1 << i;
		got++;
	}
	qrt_wipe(part, sizeof part);
	gone = p->delivering_mask & ~p->contributed_mask;
	for (i = 0; i < p->n; i++)
		if (gone >> i & 1u)
			p->left_status[i] = p->status[i];
	p->left_mask |= gone;
	p->back_mask |= p->contributed_mask & ~p->delivering_mask;
	p->delivering_mask = p->contributed_mask;
	if (got < p->min_sources || got == 0) {
		qrt_wipe(&h, sizeof h);
		return QRT_ENODEV;
	}
	qrt_sha256_final(&h, digest);
	return 0;
}

int qrt_pool_read(qrt_pool *p, uint8_t *out, size_t len)
{
	uint8_t digest[QRT_SHA256_SIZE];
	size_t done = 0;
	int rc = 0;
	if (!p || (!out && len))
		return QRT_EINVAL;
	if (p->n == 0)
		return QRT_EINVAL;
	while (done < len) {
		size_t k = len - done < sizeof digest ? len - done : sizeof digest;
		rc = pool_block(p, digest);
		if (rc)
			break;
		memcpy(out + done, digest, k);
		done += k;
	}
	qrt_wipe(digest, sizeof digest);
	if (rc && len)
		qrt_wipe(out, len);
	return rc;
}

int qrt_pool_seed_mwc(qrt_pool *p, qrt_mwc *g)
{
	uint8_t b[8];
	uint64_t v = 0;
	int i, rc;
	if (!p || !g)
		return QRT_EINVAL;
	rc = qrt_pool_read(p, b, sizeof b);
	if (rc)
		return rc;
	for (i = 0; i < 8; i++)
		v |= (uint64_t)b[i] << (8 * i);
	qrt_mwc_seed64(g, v);
	qrt_wipe(b, sizeof b);
	qrt_wipe(&v, sizeof v);
	return 0;
}
