/* SPDX-License-Identifier: MIT */
/* The dimension plan of the renderer sampler: see qrt/sampler.h. */
#include "qrt/sampler.h"

/* Ordering classes: camera effects, numbered (per-vertex) effects, and the
 * extras without a number. Within a vertex the known families come first. */
enum { G_CAMERA = 0, G_VERTEX = 1, G_EXTRA = 2 };

/* Known families: name, size, class, whether a vertex number is required,
 * rank within the class. */
static const struct family {
	const char *name;
	uint8_t size;
	uint8_t group;
	uint8_t rank;
} families[] = {
	{ "pixel", 2, G_CAMERA, 0 },
	{ "time", 1, G_CAMERA, 1 },
	{ "lens", 2, G_CAMERA, 2 },
	{ "light", 2, G_VERTEX, 0 },
	{ "bsdf", 2, G_VERTEX, 1 },
	{ "rr", 1, G_VERTEX, 2 },
};
#define NFAMILIES (sizeof families / sizeof families[0])
#define EXTRA_RANK 3 /* extras numbered K come after lightK, bsdfK, rrK */

static size_t name_len(const char *s, size_t max)
{
	size_t n = 0;
	while (n <= max && s[n])
		n++;
	return n;
}

static int streq_n(const char *a, size_t n, const char *b)
{
	size_t i;
	for (i = 0; i < n; i++)
		if (a[i] != b[i])
			return 0;
	return b[n] == '\0';
}

/* Splits a name into family and vertex number; returns 0 or QRT_EINVAL.
 * *fam gets the index in families[] or -1 for an extra; *vertex the number
 * (or UINT32_MAX for none). */
static int classify(const char *name, size_t len, int *fam, uint32_t *vertex)
{
	size_t i, flen;
	unsigned f;
	if (len == 0 || len > QRT_EFFECT_NAME_MAX || !(name[0] >= 'a' && name[0] <= 'z'))
		return QRT_EINVAL;
	for (i = 0; i < len; i++) {
		char c = name[i];
		if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
			return QRT_EINVAL;
	}
	flen = len;
	while (flen > 0 && name[flen - 1] >= '0' && name[flen - 1] <= '9')
		flen--;
	*vertex = UINT32_MAX;
	if (flen < len) {
		uint32_t v = 0;
		if (name[flen] == '0' && len - flen > 1)
			return QRT_EINVAL; /* leading zero: light01 */
		if (len - flen > 6)
			return QRT_EINVAL; /* more than QRT_EFFECT_MAX_VERTEX */
		for (i = flen; i < len; i++)
			v = v * 10 + (uint32_t)(name[i] - '0');
		*vertex = v;
	}
	*fam = -1;
	for (f = 0; f < NFAMILIES; f++)
		if (streq_n(name, flen, families[f].name)) {
			int numbered = *vertex != UINT32_MAX;
			if ((families[f].group == G_VERTEX) != numbered)
				return QRT_EINVAL; /* pixel0, light */
			*fam = (int)f;
			break;
		}
	return QRT_OK;
}

int qrt_plan_init(qrt_plan *p)
{
	unsigned i;
	if (!p)
		return QRT_EINVAL;
	p->count = 0;
	p->dims = 0;
	for (i = 0; i < QRT_PLAN_MAX_EFFECTS; i++) {
		unsigned k;
		for (k = 0; k <= QRT_EFFECT_NAME_MAX; k++)
			p->effect[i].name[k] = '\0';
		p->effect[i].size = 0;
		p->effect[i].group = 0;
		p->effect[i].dim = 0;
		p->effect[i].vertex = 0;
		p->effect[i].rank = 0;
		p->effect[i].seq = 0;
		p->order[i] = 0;
	}
	return QRT_OK;
}

/* 1 when effect a comes before effect b in plan order. */
static int before(const struct qrt_plan_effect *a, const struct qrt_plan_effect *b)
{
	if (a->group != b->group)
		return a->group < b->group;
	if (a->group == G_VERTEX && a->vertex != b->vertex)
		return a->vertex < b->vertex;
	if (a->rank != b->rank)
		return a->rank < b->rank;
	return a->seq < b->seq;
}

/* Recomputes order[] and the dimension offsets (insertion sort). */
static void reorder(qrt_plan *p)
{
	unsigned i, d = 0;
	for (i = 0; i < p->count; i++) {
		unsigned j = i;
		uint8_t h = (uint8_t)i;
		while (j > 0 && before(&p->effect[h], &p->effect[p->order[j - 1]])) {
			p->order[j] = p->order[j - 1];
			j--;
		}
		p->order[j] = h;
	}
	for (i = 0; i < p->count; i++) {
		struct qrt_plan_effect *e = &p->effect[p->order[i]];
		e->dim = (uint16_t)d;
		d += e->size;
	}
	p->dims = d;
}

static int find_n(const qrt_plan *p, const char *name, size_t len)
{
	unsigned i;
	for (i = 0; i < p->count; i++)
		if (streq_n(name, len, p->effect[i].name))
			return (int)i;
	return QRT_EINVAL;
}

static int add_n(qrt_plan *p, const char *name, size_t len, unsigned size, int implied)
{
	struct qrt_plan_effect *e;
	int fam, rc;
	uint32_t vertex;
	size_t k;
	if ((rc = classify(name, len, &fam, &vertex)) != 0)
		return rc;
	if (implied) {
		if (fam < 0)
			return QRT_EINVAL; /* an extra needs its size */
		size = families[fam].size;
	}
	if (size < 1 || size > 2 || (fam >= 0 && size != families[fam].size))
		return QRT_EINVAL;
	if (find_n(p, name, len) >= 0)
		return QRT_EINVAL;
	if (p->count >= QRT_PLAN_MAX_EFFECTS)
		return QRT_ENOSPC;
	e = &p->effect[p->count];
	for (k = 0; k <= QRT_EFFECT_NAME_MAX; k++)
		e->name[k] = k < len ? name[k] : '\0';
	e->size = (uint8_t)size;
	e->vertex = vertex == UINT32_MAX ? 0 : vertex;
	e->seq = p->count;
	if (fam >= 0) {
		e->group = families[fam].group;
		e->rank = families[fam].rank;
	} else {
		e->group = vertex == UINT32_MAX ? G_EXTRA : G_VERTEX;
		e->rank = EXTRA_RANK;
	}
	p->count++;
	reorder(p);
	return (int)(p->count - 1);
}

int qrt_plan_add(qrt_plan *p, const char *name, unsigned size)
{
	if (!p || !name || p->count > QRT_PLAN_MAX_EFFECTS)
		return QRT_EINVAL;
	return add_n(p, name, name_len(name, QRT_EFFECT_NAME_MAX + 1), size, 0);
}

static int is_blank(char c)
{
	return c == ' ' || c == '\t';
}

int qrt_plan_parse(qrt_plan *p, const char *text, size_t *err_at)
{
	size_t i = 0;
	if (!p)
		return QRT_EINVAL;
	qrt_plan_init(p);
	if (err_at)
		*err_at = 0;
	if (!text)
		return QRT_EINVAL;
	for (;;) {
		size_t start, nlen;
		unsigned size = 0;
		int implied = 1, rc;
		while (is_blank(text[i]))
			i++;
		if (!text[i])
			return QRT_OK;
		start = i;
		while (text[i] && !is_blank(text[i]) && text[i] != ':')
			i++;
		nlen = i - start;
		if (text[i] == ':') {
			size_t ds = ++i;
			implied = 0;
			while (text[i] >= '0' && text[i] <= '9') {
				if (size < 100)
					size = size * 10 + (unsigned)(text[i] - '0');
				i++;
			}
			if (i == ds || (text[i] && !is_blank(text[i])))
				rc = QRT_EINVAL; /* "lens:" or "lens:2x" */
			else
				rc = add_n(p, text + start, nlen, size, 0);
		} else {
			rc = add_n(p, text + start, nlen, 0, implied);
		}
		if (rc < 0) {
			qrt_plan_init(p);
			if (err_at)
				*err_at = start;
			return rc;
		}
	}
}

int qrt_plan_format(const qrt_plan *p, char *buf, size_t size)
{
	size_t n = 0;
	unsigned r;
	if (!p || !buf || size == 0)
		return QRT_EINVAL;
	for (r = 0; r < p->count; r++) {
		const struct qrt_plan_effect *e = &p->effect[p->order[r]];
		size_t len = name_len(e->name, QRT_EFFECT_NAME_MAX), k;
		/* separator + name + ':' + digit, and the final NUL */
		if (n + (r ? 1 : 0) + len + 2 + 1 > size) {
			buf[0] = '\0';
			return QRT_ENOSPC;
		}
		if (r)
			buf[n++] = ' ';
		for (k = 0; k < len; k++)
			buf[n++] = e->name[k];
		buf[n++] = ':';
		buf[n++] = (char)('0' + e->size);
	}
	buf[n] = '\0';
	return (int)n;
}

int qrt_plan_find(const qrt_plan *p, const char *name)
{
	size_t len;
	if (!p || !name)
		return QRT_EINVAL;
	len = name_len(name, QRT_EFFECT_NAME_MAX + 1);
	if (len > QRT_EFFECT_NAME_MAX)
		return QRT_EINVAL;
	return find_n(p, name, len);
}

unsigned qrt_plan_count(const qrt_plan *p)
{
	return p ? p->count : 0;
}

unsigned qrt_plan_dims(const qrt_plan *p)
{
	return p ? p->dims : 0;
}

int qrt_plan_at(const qrt_plan *p, unsigned rank)
{
	if (!p || rank >= p->count)
		return QRT_EINVAL;
	return p->order[rank];
}

const char *qrt_plan_name(const qrt_plan *p, int effect)
{
	if (!p || effect < 0 || (unsigned)effect >= p->count)
		return NULL;
	return p->effect[effect].name;
}

int qrt_plan_size(const qrt_plan *p, int effect)
{
	if (!p || effect < 0 || (unsigned)effect >= p->count)
		return QRT_EINVAL;
	return p->effect[effect].size;
}

int qrt_plan_dim(const qrt_plan *p, int effect)
{
	if (!p || effect < 0 || (unsigned)effect >= p->count)
		return QRT_EINVAL;
	return p->effect[effect].dim;
}
