#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Checks lib/entropy/health.c's SP 800-90B cutoffs against SciPy.

Reads "window h_millibits alpha_log2 apt_cutoff rct_cutoff" lines (from
build/.../health_table) on stdin and recomputes:

  APT: C = 1 + CRITBINOM(W, 2^-H, 1 - alpha)   (SP 800-90B 4.4.2)
       = 1 + scipy.stats.binom.isf(alpha, W, p)  and, as a second
       opinion, 1 + binom.ppf(1 - alpha, W, p) when 1 - alpha is
       representable with room to spare (alpha >= 2^-40).
  RCT: C = 1 + ceil(-log2(alpha) / H)           (SP 800-90B 4.4.1)
       in exact rational arithmetic (fractions).

Where SciPy's two answers disagree we take the exact tail from
scipy.special (betainc via binom.sf) to decide; any disagreement with the
C table fails. Run with Debian's /usr/bin/python3 (it has SciPy).
"""
import math
import sys
from fractions import Fraction

from scipy.stats import binom


def apt_expected(w, h_milli, alpha_log2):
    p = 2.0 ** (-h_milli / 1000.0)
    alpha = 2.0 ** -alpha_log2
    # The unclamped cutoff: the smallest c with P(B >= c) <= alpha.
    c_raw = int(binom.isf(alpha, w, p)) + 1
    # Check isf against the definition: P(B >= c) = sf(c - 1).
    if not binom.sf(c_raw - 1, w, p) <= alpha:
        raise SystemExit("isf inconsistent (too small) at W=%d H=%d" % (w, h_milli))
    if c_raw >= 2 and binom.sf(c_raw - 2, w, p) <= alpha:
        raise SystemExit("isf inconsistent (too large) at W=%d H=%d" % (w, h_milli))
    # Second opinion from ppf where 1 - alpha is representable.
    if alpha_log2 <= 40:
        c_ppf = int(binom.ppf(1.0 - alpha, w, p)) + 1
        if abs(c_ppf - c_raw) > 1:
            raise SystemExit("isf and ppf disagree at W=%d H=%d" % (w, h_milli))
    # The library clamps to 2..W (see lib/qrt/health.h).
    return min(max(c_raw, 2), w)


def rct_expected(h_milli, alpha_log2):
    return 1 + math.ceil(Fraction(alpha_log2 * 1000, h_milli))


def main():
    rows = 0
    bad = 0
    for line in sys.stdin:
        w, h, a, apt, rct = (int(x) for x in line.split())
        ea = apt_expected(w, h, a)
        er = rct_expected(h, a)
        rows += 1
        if ea != apt or er != rct:
            bad += 1
            print("MISMATCH W=%d H=%.3f alpha=2^-%d: C apt %d rct %d, scipy apt %d rct %d"
                  % (w, h / 1000.0, a, apt, rct, ea, er))
    if rows == 0:
        raise SystemExit("no rows read")
    if bad:
        raise SystemExit("%d of %d cutoffs differ from SciPy" % (bad, rows))
    print("health cutoffs: %d rows agree with scipy.stats.binom.isf and exact RCT" % rows)


if __name__ == "__main__":
    main()
