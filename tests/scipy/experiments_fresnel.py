#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Re-derives the Fresnel known answers in tests/test_experiments.c
(fresnel_kat: int_0^x e^{it^2} dt) and fails if any differs.

Two independent references:
  - mpmath at 40 digits: int_0^x e^{it^2} dt = (sqrt(pi)/2) e^{i pi/4}
    erf(x e^{-i pi/4}); the table must be this value rounded to double;
  - scipy.special.fresnel, which returns (S, C) for the pi t^2 / 2
    convention: int_0^x cos(t^2) dt = sqrt(pi/2) C(x sqrt(2/pi)), likewise
    sin with S. Its own error reaches 7e-15 at x = 60, so it must agree to
    2e-14 only.
Run with Debian's /usr/bin/python3 (python3-scipy, python3-mpmath): --check
(default).
"""
import math
import re
import sys

import mpmath
from scipy.special import fresnel

SRC = "tests/test_experiments.c"


def main():
    text = open(SRC).read()
    block = re.search(r"fresnel_kat\[\] = \{(.*?)\};", text, re.S).group(1)
    rows = re.findall(r"\{\s*([-0-9.e]+),\s*([-0-9.e]+),\s*([-0-9.e]+)\s*\}", block)
    if len(rows) < 10:
        print("experiments_fresnel: could not read the table in", SRC)
        return 1
    mpmath.mp.dps = 40
    w = mpmath.exp(1j * mpmath.pi / 4)
    k = math.sqrt(math.pi / 2)
    bad = 0
    for xs, res, ims in rows:
        x = float(xs)
        v = mpmath.sqrt(mpmath.pi) / 2 * w * mpmath.erf(mpmath.mpf(x) / w)
        if float(v.real) != float(res) or float(v.imag) != float(ims):
            print("experiments_fresnel: x=%r table (%s, %s) mpmath (%r, %r)"
                  % (x, res, ims, float(v.real), float(v.imag)))
            bad += 1
        s, c = fresnel(x * math.sqrt(2 / math.pi))
        if abs(k * c - float(res)) > 2e-14 or abs(k * s - float(ims)) > 2e-14:
            print("experiments_fresnel: x=%r table (%s, %s) scipy (%r, %r)"
                  % (x, res, ims, k * c, k * s))
            bad += 1
    if bad:
        return 1
    print("experiments_fresnel: %d Fresnel values agree with mpmath (exactly) and SciPy (2e-14)"
          % len(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
