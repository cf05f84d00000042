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
C table fails.

"P h_millibits alpha_log2 run count" lines are the predictor test
(lib/qrt/health.h), W = 4096 = 2^12, each statistic at alpha' = 2^-(a+3):
  run:   R = the smallest r with W p^r <= alpha', p = 2^-H; exactly
         r H >= 12 + a + 3, in rationals: R = ceil(1000 (15 + a) / h).
  count: C = the smallest c with P(Binomial(W, p) >= c) <= alpha'
         (binom.isf, checked against binom.sf), W + 1 when even
         P(B >= W) = p^W exceeds alpha'.
and, for the false-alarm claim itself, the window's alarm probability
bound 3 (W p^R + P(B >= C)) <= 2^-a, evaluated with SciPy.
Run with Debian's /usr/bin/python3 (it has SciPy).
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


PRED_W = 4096


def predict_expected(h_milli, alpha_log2):
    a = alpha_log2 + 3
    run = math.ceil(Fraction(1000 * (12 + a), h_milli))
    # minimality of R, exactly: (R - 1) H < 12 + a
    assert Fraction((run - 1) * h_milli, 1000) < 12 + a <= Fraction(run * h_milli, 1000)
    p = 2.0 ** (-h_milli / 1000.0)
    alpha = 2.0 ** -a
    c = int(binom.isf(alpha, PRED_W, p)) + 1
    if c <= PRED_W:
        if not binom.sf(c - 1, PRED_W, p) <= alpha:
            raise SystemExit("isf inconsistent (too small) at H=%d" % h_milli)
        if c >= 2 and binom.sf(c - 2, PRED_W, p) <= alpha:
            raise SystemExit("isf inconsistent (too large) at H=%d" % h_milli)
    else:
        c = PRED_W + 1
        if not p ** PRED_W > alpha:
            raise SystemExit("count test off although P(B >= W) <= alpha at H=%d" % h_milli)
    # the whole test's false-alarm bound per window, from these cutoffs
    tail = binom.sf(c - 1, PRED_W, p) if c <= PRED_W else 0.0
    bound = 3 * (PRED_W * p ** run + tail)
    if not bound <= 2.0 ** -alpha_log2:
        raise SystemExit("predictor test bound %g > 2^-%d at H=%d" % (bound, alpha_log2, h_milli))
    return run, c


def main():
    rows = 0
    bad = 0
    for line in sys.stdin:
        if line.startswith("P "):
            h, a, run, count = (int(x) for x in line.split()[1:])
            er, ec = predict_expected(h, a)
            rows += 1
            if (er, ec) != (run, count):
                bad += 1
                print("MISMATCH predictor H=%.3f alpha=2^-%d: C run %d count %d, "
                      "python run %d count %d" % (h / 1000.0, a, run, count, er, ec))
            continue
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
    print("health cutoffs: %d rows (RCT, APT, predictor test) agree with "
          "scipy.stats.binom.isf and exact rationals" % rows)


if __name__ == "__main__":
    main()
