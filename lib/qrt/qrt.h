/* SPDX-License-Identifier: MIT */
/* qrt/qrt.h - includes every public qrt header. */
#ifndef QRT_QRT_H
#define QRT_QRT_H

#include "qrt/common.h"
#include "qrt/mwc.h"
#include "qrt/stats.h"
#include "qrt/sha256.h"
#include "qrt/health.h"
#include "qrt/source.h"
#include "qrt/pool.h"
#include "qrt/fwh.h"
#include "qrt/platform.h"
#include "qrt/radical.h"
#include "qrt/sequences.h"
#include "qrt/spatial.h"
#include "qrt/patterns.h"
#include "qrt/qs.h"
#include "qrt/discrepancy.h"
#include "qrt/optimize.h"
#include "qrt/optimized.h"
#include "qrt/sampler.h"
#include "qrt/mwcx.h"

#endif /* QRT_QRT_H */
