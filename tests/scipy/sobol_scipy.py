#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Compares `qrt sample sobol` (unscrambled) with SciPy's Sobol' generator.

SciPy ships the same Joe-Kuo new-joe-kuo-6.21201 direction numbers; with
bits=32 its points are integers / 2^32 like qrt's, so they must agree
exactly. SciPy emits the points in Gray-code order (its n-th point is
qrt's point n ^ (n >> 1)); for a power-of-two N both give the same set.
Needs Debian's python3 with python3-scipy: run by
`make check` through the check-sobol-scipy target in tests/samplers.mk.
Usage: sobol_scipy.py [WRAPPER ...] PATH_TO_QRT (e.g. qemu-i386 -L / build/m32/qrt)
"""
import subprocess
import sys

from scipy.stats import qmc

N, D = 4096, 64


def main():
    qrt = sys.argv[1:]
    out = subprocess.run(qrt + ["sample", "sobol", "-n", str(N), "-d", str(D)],
                         check=True, capture_output=True, text=True).stdout.split("\n")
    ours = [[float(v) for v in line.split()] for line in out if line]
    ref = qmc.Sobol(d=D, scramble=False, bits=32).random(N)
    bad = 0
    for i in range(N):
        for d in range(D):
            g = i ^ (i >> 1)
            if ours[g][d] != ref[i][d]:
                if bad < 5:
                    print("point %d dim %d: qrt %r scipy %r" % (g, d, ours[g][d], ref[i][d]))
                bad += 1
    if bad:
        print("sobol vs scipy: %d of %d coordinates differ" % (bad, N * D))
        return 1
    print("sobol vs scipy: %d points x %d dims identical" % (N, D))
    return 0


if __name__ == "__main__":
    sys.exit(main())
