#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Re-derives the Fresnel known answers in tests/test_experiments.c
(fresnel_kat: int_0^x e^{it^2} dt) from SciPy and fails if any differs.

int_0^x cos(t^2) dt = sqrt(pi/2) C(x sqrt(2/pi)), likewise sin with S, where
scipy.special.fresnel returns (S, C) for the pi t^2 / 2 convention.
Run with Debian's /usr/bin/python3 (it has SciPy): --check (default).
"""
import math
import re
import sys

from scipy.special import fresnel

SRC = "tests/test_experiments.c"


def main():
    text = open(SRC).read()
    block = re.search(r"fresnel_kat\[\] = \{(.*?)\};", text, re.S).group(1)
    rows = re.findall(r"\{\s*([-0-9.e]+),\s*([-0-9.e]+),\s*([-0-9.e]+)\s*\}", block)
    if len(rows) < 10:
        print("experiments_fresnel: could not read the table in", SRC)
        return 1
    k = math.sqrt(math.pi / 2)
    bad = 0
    for xs, res, ims in rows:
        x = float(xs)
        s, c = fresnel(x * math.sqrt(2 / math.pi))
        re_, im_ = k * float(c), k * float(s)
        if abs(re_ - float(res)) > 1e-15 or abs(im_ - float(ims)) > 1e-15:
            print("experiments_fresnel: x=%r table (%s, %s) scipy (%r, %r)" % (x, res, ims, re_, im_))
            bad += 1
    if bad:
        return 1
    print("experiments_fresnel: %d Fresnel values agree with SciPy" % len(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
