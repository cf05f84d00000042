#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Known answers for the discrepancies (lib/discrepancy/), computed here
independently of the C code:

- edge (halfplane) and star discrepancies of small point sets full of ties
  and subnormal coordinates, in exact rational arithmetic (fractions): every
  double is a rational, so the areas, volumes and orientations below are
  exact and no coordinate can underflow. Edge: every line through two of the
  points and corners plus the corner-bisecting lines (the candidate set of
  docs/discrepancy.md), each halfplane's area by exact clipping of the
  square. Star: every corner of the grid of coordinates, open and closed.
- the L2 family (star, centered, wrap-around, mixture) at large d, where
  (19/12)^d overflows a double and 3^-d underflows it, in decimal floating
  point with 40 digits and an exponent range that does not end. The points
  are made by a formula the C test repeats (l2_point below).

usage: discrepancy_vectors.py --write | --check
"""
import os
import struct
import sys
from decimal import Decimal, getcontext
from fractions import Fraction

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "discrepancy_kat.h")
TINY = 2.0 ** -1074           # smallest subnormal
CORNERS = [(Fraction(0), Fraction(0)), (Fraction(1), Fraction(0)),
           (Fraction(1), Fraction(1)), (Fraction(0), Fraction(1))]


# ---- a small generator for the pseudo-random sets (not the library's) ----
class Lcg:
    def __init__(self, seed):
        self.s = seed

    def next(self):
        self.s = (self.s * 6364136223846793005 + 1442695040888963407) % 2 ** 64
        return self.s >> 33


SPECIAL = [0.0, TINY, 3 * TINY, 2.0 ** -1022, 2.0 ** -1022 - TINY, 2.0 ** -600,
           0.25, 0.5, 0.5 - 2.0 ** -54, 0.5 + 2.0 ** -53, 0.75, 1 - 2.0 ** -53, 1.0]


def coord(g):
    """A coordinate that is often special (ties, subnormal) and often equal
    to an earlier one."""
    r = g.next() % 4
    if r < 2:
        return SPECIAL[g.next() % len(SPECIAL)]
    if r == 2:
        return (g.next() % 9) / 8.0
    return (g.next() % (1 << 30)) / float(1 << 30)


# ---- edge discrepancy, exact ------------------------------------------------
def orient(a, b, c):
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def left_area(a, b):
    """Area of the square's part left of (or on) the directed line a->b."""
    poly = []
    for i in range(4):
        p, q = CORNERS[i], CORNERS[(i + 1) % 4]
        sp, sq = orient(a, b, p), orient(a, b, q)
        if sp >= 0:
            poly.append(p)
        if sp * sq < 0:
            # the crossing of segment p-q with the line, exactly
            dp = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
            dq = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])
            t = dp / (dp - dq)
            poly.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    area = Fraction(0)
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        area += p[0] * q[1] - q[0] * p[1]
    return area / 2


def line_value(pts, a, b):
    n = len(pts)
    left = sum(1 for p in pts if orient(a, b, p) > 0)
    on = sum(1 for p in pts if orient(a, b, p) == 0)
    area = left_area(a, b)
    return max(area - Fraction(left, n), Fraction(left + on, n) - area)


def edge_exact(fpts):
    pts = [(Fraction(x), Fraction(y)) for x, y in fpts]
    sites = pts + CORNERS
    best = Fraction(0)
    for i in range(len(sites)):
        for j in range(i + 1, len(sites)):
            if sites[i] != sites[j]:
                best = max(best, line_value(pts, sites[i], sites[j]))
    half = Fraction(1, 2)
    for p in pts:
        for c in CORNERS:
            ux, uy = p[0] - c[0], p[1] - c[1]
            if abs(ux) <= half and abs(uy) <= half and ux != 0 and uy != 0:
                a = (c[0] + 2 * ux, c[1])
                b = (c[0], c[1] + 2 * uy)
                best = max(best, line_value(pts, a, b))
    return best


# ---- star discrepancy, exact ------------------------------------------------
def star_exact(fpts, d):
    pts = [tuple(Fraction(v) for v in p) for p in fpts]
    n = len(pts)
    grids = [sorted(set([p[k] for p in pts] + [Fraction(1)])) for k in range(d)]
    best = Fraction(0)

    def walk(k, corner):
        nonlocal best
        if k == d:
            vol = Fraction(1)
            for v in corner:
                vol *= v
            opened = sum(1 for p in pts if all(p[i] < corner[i] for i in range(d)))
            best = max(best, vol - Fraction(opened, n))
            if all(v < 1 for v in corner):
                closed = sum(1 for p in pts if all(p[i] <= corner[i] for i in range(d)))
                best = max(best, Fraction(closed, n) - vol)
            return
        for v in grids[k]:
            walk(k + 1, corner + [v])
    walk(0, [])
    return best


# ---- L2 family at large d ---------------------------------------------------
def l2_point(i, k, d):
    """Coordinate k of point i: the same formula as tests/test_discrepancy.c
    and tests/portable/kat_discrepancy.c (dyadic, so exact in both)."""
    h = ((i * d + k) * 2654435761 + 0x9E3779B9) % 2 ** 32
    if h % 61 == 0:
        return 0.0
    if h % 67 == 0:
        return 1.0
    return h / 2.0 ** 32


def l2_exact(kind, n, d):
    getcontext().prec = 40
    getcontext().Emax = 10 ** 9
    getcontext().Emin = -10 ** 9
    pts = [[Decimal(l2_point(i, k, d)) for k in range(d)] for i in range(n)]
    half = Decimal(1) / 2
    q = Decimal(1) / 4

    def k1(x):
        a = abs(x - half)
        if kind == "star":
            return (1 - x * x) / 2
        if kind == "centered":
            return 1 + a / 2 - a * a / 2
        return Decimal(5) / 3 - q * a - q * a * a

    def k2(x, y):
        a, b, c = abs(x - half), abs(y - half), abs(x - y)
        if kind == "star":
            return 1 - max(x, y)
        if kind == "centered":
            return 1 + a / 2 + b / 2 - c / 2
        if kind == "wraparound":
            return Decimal(3) / 2 - c * (1 - c)
        return Decimal(15) / 8 - q * a - q * b - 3 * q * c + c * c / 2

    c0 = {"star": Decimal(1) / 3, "centered": Decimal(13) / 12,
          "wraparound": Decimal(4) / 3, "mixture": Decimal(19) / 12}[kind] ** d
    if kind == "wraparound":
        c0 = -c0
    s1 = Decimal(0)
    if kind != "wraparound":
        for p in pts:
            t = Decimal(1)
            for x in p:
                t *= k1(x)
            s1 += t
    s2 = Decimal(0)
    for p in pts:
        for r in pts:
            t = Decimal(1)
            for x, y in zip(p, r):
                t *= k2(x, y)
            s2 += t
    return c0 - 2 * s1 / n + s2 / (n * n)


L2_KINDS = ["star", "centered", "wraparound", "mixture"]
L2_CASES = [(3, 1), (3, 2), (4, 50), (3, 700), (2, 1000), (2, 1600), (2, 2500),
            (2, 9000)]
DBL_MAX = Decimal(struct.unpack("<d", bytes.fromhex("ffffffffffffef7f"))[0])
DBL_MIN = Decimal(2.0 ** -1022)


def in_range(v):
    return DBL_MIN <= v <= DBL_MAX


# ---- the point sets -----------------------------------------------------------
def edge_sets():
    sets = [
        ("issue 13: brute gave 1", [(0.3, 0.3), (0.3, 0.0), (0.3, 5e-324)]),
        ("issue 13: brute gave 1 (2)", [(0.1, 0.1), (0.1, 0.0), (0.1, 4.9e-324)]),
        ("subnormal column", [(0.0, TINY), (0.0, 2 * TINY), (0.0, 3 * TINY), (1.0, 1.0)]),
        ("subnormal row", [(TINY, 0.0), (2 * TINY, 0.0), (0.5, 0.5)]),
        ("near corner", [(TINY, TINY), (1 - 2.0 ** -53, TINY), (0.5, 0.5)]),
        ("subnormal slope", [(0.0, 0.0), (1.0, TINY), (0.5, 0.0), (0.5, 2.0 ** -1022)]),
        ("ulp cluster", [(0.5, 0.5), (0.5 + 2.0 ** -53, 0.5), (0.5, 0.5 - 2.0 ** -54),
                         (0.5 + 2.0 ** -53, 0.5 - 2.0 ** -54)]),
        ("all equal", [(0.25, 0.75)] * 4),
        ("corners", [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]),
        ("one subnormal point", [(TINY, 1 - 2.0 ** -53)]),
    ]
    g = Lcg(13)
    for s in range(24):
        n = 2 + g.next() % 6
        sets.append(("random tie-heavy %d" % s, [(coord(g), coord(g)) for _ in range(n)]))
    return sets


def star_sets():
    g = Lcg(1313)
    sets = [
        ("subnormal corner", 2, [(TINY, TINY), (0.5, 0.5)]),
        ("subnormal and one", 2, [(TINY, 1.0), (1.0, TINY), (0.3, 5e-324)]),
        ("issue 13 set", 2, [(0.3, 0.3), (0.3, 0.0), (0.3, 5e-324)]),
    ]
    for s in range(30):
        d = 1 + s % 3
        n = 1 + g.next() % 7
        sets.append(("random tie-heavy d=%d %d" % (d, s), d,
                     [tuple(coord(g) for _ in range(d)) for _ in range(n)]))
    return sets


def hexd(v):
    return float(v).hex()


def render():
    out = [
        "/* SPDX-License-Identifier: MIT */",
        "/* Generated by tests/vectors/discrepancy_vectors.py (exact rationals;",
        " * 40-digit decimals for L2): do not edit. */",
        "#ifndef QRT_DISCREPANCY_KAT_H",
        "#define QRT_DISCREPANCY_KAT_H",
        "#include <stddef.h>",
        "struct disc_kat { const char *name; unsigned d; size_t n; const double *pts;",
        "\tdouble value; };",
    ]
    for tag, sets in (("edge", [(nm, 2, p) for nm, p in edge_sets()]), ("star", star_sets())):
        for i, (nm, d, pts) in enumerate(sets):
            out.append("static const double %s_kat_pts%d[] = {" % (tag, i))
            out.append("\t" + ", ".join(hexd(v) for p in pts for v in p) + ",")
            out.append("};")
        out.append("static const struct disc_kat %s_kat[] = {" % tag)
        for i, (nm, d, pts) in enumerate(sets):
            v = edge_exact(pts) if tag == "edge" else star_exact(pts, d)
            out.append("\t{ \"%s\", %d, %d, %s_kat_pts%d, %s }, /* %.17g */"
                       % (nm, d, len(pts), tag, i, hexd(v), float(v)))
        out.append("};")
    out.append("/* L2 at large d: points by l2_point(); expect QRT_ERANGE when")
    out.append(" * in_range is 0 for the value asked for. kind is enum qrt_l2_kind. */")
    out.append("struct l2_kat { int kind; size_t n; unsigned d; double sq; int sq_in_range;")
    out.append("\tdouble disc; int disc_in_range; };")
    out.append("static const struct l2_kat l2_kat[] = {")
    for n, d in L2_CASES:
        for ki, kind in enumerate(L2_KINDS):
            sq = l2_exact(kind, n, d)
            disc = sq.sqrt()
            out.append("\t{ %d, %d, %d, %s, %d, %s, %d }, /* %s: %s, %s */"
                       % (ki, n, d, hexd(sq) if in_range(sq) else "0", in_range(sq),
                          hexd(disc) if in_range(disc) else "0", in_range(disc),
                          kind, format(sq, ".6e"), format(disc, ".6e")))
    out.append("};")
    out.append("#endif")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in ("--write", "--check"):
        sys.exit(__doc__)
    text = render()
    if sys.argv[1] == "--write":
        with open(OUT, "w") as f:
            f.write(text)
        return
    with open(OUT) as f:
        if f.read() != text:
            sys.exit("%s: differs from its generator; run it with --write" % OUT)
    print("discrepancy_kat.h: agrees")


if __name__ == "__main__":
    main()
