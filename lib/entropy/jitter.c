/* SPDX-License-Identifier: MIT */
/* Portable timer test and sampling for the jitter backends: see
 * qrti_jitter.h and qrt/platform.h. */
#include "qrti_jitter.h"
#include "qrti_text.h"

#include <string.h>

int qrti_jitter_delta(struct qrti_jitter *j, uint64_t *d)
{
	uint64_t t1, t2;
	int rc = j->cfg.now(j->cfg.user, &t1);
	if (rc)
		return rc;
	j->cfg.wait(j->cfg.user);
	rc = j->cfg.now(j->cfg.user, &t2);
	if (rc)
		return rc;
	if (t2 <= t1)
		return QRT_EDEGENERATE;
	*d = t2 - t1;
	return 0;
}

int qrti_jitter_calibrate(struct qrti_jitter *j, char *reason, size_t len)
{
	unsigned char seen[256];
	uint64_t d, first = 0;
	int i, distinct = 0, equal = 1, rc;
	int need = j->busy ? QRT_JITTER_CAL_MIN_DISTINCT_BUSY
			   : QRT_JITTER_CAL_MIN_DISTINCT;
	memset(seen, 0, sizeof seen);
	for (i = 0; i < QRT_JITTER_CAL_SAMPLES; i++) {
		rc = qrti_jitter_delta(j, &d);
		if (rc == QRT_EDEGENERATE) {
			qrti_text_set(reason, len, "timer test: the clock did not advance across a ");
			qrti_text_cat(reason, len, j->busy ? "busy loop" : "1 ms sleep");
			qrti_text_cat(reason, len, " (stuck timer)");
			return QRT_ENOTSUP;
		}
		if (rc) {
			qrti_text_set(reason, len, "timer test: reading the clock failed");
			return rc;
		}
		if (i == 0)
			first = d;
		if (!seen[d & 255u]) {
			seen[d & 255u] = 1;
			distinct++;
		}
		if (d != first)
			equal = 0;
	}
	if (equal) {
		qrti_text_set(reason, len, "timer test: all 64 deltas equal ");
		qrti_text_u64(reason, len, first);
		qrti_text_cat(reason, len, " ticks (coarse or stuck timer)");
		return QRT_ENOTSUP;
	}
	if (distinct < need) {
		qrti_text_set(reason, len, "timer test: only ");
		qrti_text_u64(reason, len, (uint64_t)distinct);
		qrti_text_cat(reason, len, " distinct low bytes in 64 deltas (coarse timer; need ");
		qrti_text_u64(reason, len, (uint64_t)need);
		qrti_text_cat(reason, len, ")");
		return QRT_ENOTSUP;
	}
	return 0;
}

int qrti_jitter_read(struct qrti_jitter *j, uint64_t *samples, size_t n,
		     char *reason, size_t len)
{
	size_t i;
	for (i = 0; i < n; i++) {
		uint64_t d;
		int rc = qrti_jitter_delta(j, &d);
		if (rc == QRT_EDEGENERATE) {
			qrti_text_set(reason, len, "the clock stopped advancing (stuck timer)");
			return QRT_EIO;
		}
		if (rc) {
			qrti_text_set(reason, len, "reading the clock failed");
			return rc;
		}
		samples[i] = d & 255u;
	}
	return 0;
}
