#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Compares `qrt discrepancy` with scipy.stats.qmc.discrepancy.

SciPy returns the SQUARED centered (CD), wrap-around (WD) and mixture (MD)
discrepancies and the L2-star discrepancy itself; qrt prints the
discrepancy itself, and its square with --squared. Both are compared here
to 1e-12 (absolute) on the same points: uniform, on a coarse grid (ties),
with 0 and 1 coordinates, with duplicate points, in d = 1 .. 6.

Run with Debian's python (/usr/bin/python3): the pyenv python has no SciPy.
    tests/scipy/compare_discrepancy.py [--qrt "WRAPPER build/qrt"]
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile

import numpy as np
from scipy.stats import qmc

TOL = 1e-12
METHODS = [("CD", "centered", True), ("WD", "wraparound", True),
           ("MD", "mixture", True), ("L2-star", "l2star", False)]


def point_sets(rng):
    for n in (1, 2, 3, 7, 16, 64, 257, 512):
        for d in (1, 2, 3, 6):
            if n * n * d > 2_000_000:
                continue
            yield f"uniform n={n} d={d}", rng.random((n, d))
    yield "grid 5x5 n=100", rng.integers(0, 5, (100, 2)) / 4.0
    x = rng.random((60, 3))
    x[rng.random(x.shape) < 0.2] = 0.0
    x[rng.random(x.shape) < 0.2] = 1.0
    yield "zeros and ones n=60 d=3", x
    x = rng.random((40, 2))
    yield "duplicates n=80 d=2", np.vstack([x, x])
    yield "one point at 1,1", np.ones((1, 2))


def run_qrt(qrt, measure, squared, path):
    cmd = qrt + ["discrepancy", measure] + (["--squared"] if squared else []) + [path]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {out.stderr.strip()}")
    return float(out.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qrt", default="build/qrt")
    args = ap.parse_args()
    qrt = shlex.split(args.qrt)
    rng = np.random.default_rng(20261212)
    worst, count, fails = 0.0, 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pts.txt")
        for name, x in point_sets(rng):
            with open(path, "w") as f:
                for row in x:
                    f.write(" ".join(repr(float(v)) for v in row) + "\n")
            for sm, qm, squared in METHODS:
                ref = float(qmc.discrepancy(x, method=sm))
                got = run_qrt(qrt, qm, squared, path)
                err = abs(got - ref)
                worst = max(worst, err)
                count += 1
                if not err <= TOL:
                    fails += 1
                    print(f"MISMATCH {name} {sm}: qrt {got!r} scipy {ref!r}")
        # out-of-range input: SciPy raises, qrt must refuse (exit 2)
        with open(path, "w") as f:
            f.write("0.5 0.5\n0.25 1.0000000000000002\n")
        r = subprocess.run(qrt + ["discrepancy", "centered", path], capture_output=True)
        if r.returncode != 2 or b":2:" not in r.stderr:
            fails += 1
            print("MISMATCH: out-of-range input not refused with the line number")
    print(f"scipy: {count} comparisons, largest |qrt - scipy| = {worst:.3g}"
          f" (tolerance {TOL:g}), {fails} failure(s)")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
