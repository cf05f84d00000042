#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Known-answer vectors for the renderer sampler (qrt/sampler.h).

An independent Python reading of the techniques as docs/sampler.md and the
comments of lib/sampling/sampler*.c define them, in big integers:

- independent: MWC in its multiplicative form z -> a*z mod p (as
  mwc_vectors.py), seeded by qrt_mwc_seed64 of the sample's hash;
- stratified, cmj: the strata from their exact rational definition
  (floor((j + u/2^32)/n * 2^32), raised to ceil(j 2^32 / n)), the grid from
  the divisor search, the shuffles from the permutation's definition;
- sobol: Morton order by a bit loop, the bit reversals by string reversal,
  Sobol' dimension 1 from the Pascal matrix (binomials mod 2, math.comb), not
  from the superset transform the C code uses;
- halton: digit permutations by Fisher-Yates over Lemire's bounded draws, the
  value as the sum over digit chunks of floor(2^32 * chunk), the digits of h
  taken one at a time.

Writes tests/vectors/sampler_kat.h; --check compares instead. The portable
runner (tests/portable/kat_sampler.c) checks every vector on the host, -m32,
the Cortex-M3 under qemu and Windows under Wine.
"""
import math
import os
import sys

M64 = 2 ** 64 - 1
M32 = 2 ** 32 - 1
G = 0x9E3779B97F4A7C15
A = 1965537969
P = A * 2 ** 32 - 1
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "sampler_kat.h")

PLAN = [("pixel", 2), ("time", 1), ("lens", 2), ("light0", 2), ("bsdf0", 2), ("rr0", 1)]
# plan order is declaration order here, so dimension offsets are running sums
DIM = {}
_d = 0
for _n, _s in PLAN:
    DIM[_n] = _d
    _d += _s
PRIMES = [p for p in range(2, 100) if all(p % q for q in range(2, p))]


def mix(z):
    z ^= z >> 30
    z = z * 0xBF58476D1CE4E5B9 & M64
    z ^= z >> 27
    z = z * 0x94D049BB133111EB & M64
    return z ^ (z >> 31)


def hash2(a, b):
    return mix(a ^ mix((b + G) & M64))


def stream(k, n):
    return mix((k + n * G) & M64)


def name_hash(s):
    h = 0xCBF29CE484222325
    for c in s.encode():
        h = ((h ^ c) * 0x100000001B3) & M64
    return mix(h)


def rev32(x):
    return int(format(x, "032b")[::-1], 2)


def log2_ceil(n):
    m = 0
    while (1 << m) < n:
        m += 1
    return m


class MWC:
    """qrt_mwc_seed64 and qrt_mwc_next as z -> a z mod p."""

    def __init__(self, s):
        self.z = 1 + mix((s + G) & M64) % (P - 1)

    def next(self):
        self.z = self.z * A % P
        return self.z % 2 ** 32

    def bounded(self, n):
        while True:
            m = self.next() * n
            if m % 2 ** 32 >= (2 ** 32 - n) % n:
                return m >> 32


def stratum(j, n, u):
    """The 32-bit fraction of stratum j of n at offset u / 2^32."""
    v = (j * 2 ** 32 + u) // n
    lo = -(-(j * 2 ** 32) // n)
    return max(v, lo)


def permute(x, n, key):
    """The bijective hash on w = ceil(log2 n) bits, walked until below n."""
    if n <= 1:
        return 0
    w = log2_ceil(n)
    mask = (1 << w) - 1
    k0, k1 = key & M32, (key >> 32) | 1
    s1, s2 = (w + 1) // 2, (w + 2) // 3
    while True:
        x = ((x ^ k0) * 0xE170893D) & mask
        x ^= x >> s1
        x = ((x + k1) * (k1 | 1)) & mask
        x ^= x >> s2
        x = (x * 0x0929EB3F) & mask
        x ^= x >> s1
        x = ((x + (k0 >> 7)) * 0x6935FA69) & mask
        x ^= x >> s2
        if x < n:
            return x


def lk(x, seed):
    """Vegdahl's Laine-Karras steps on 32 bits."""
    x ^= (x * 0x3D20ADEA) & M32
    x = (x + seed) & M32
    x = (x * ((seed >> 16) | 1)) & M32
    x ^= (x * 0x05526C56) & M32
    x ^= (x * 0x53A22864) & M32
    return x


def sobol1(i):
    """Sobol' dimension 1 (polynomial x + 1): column j of the generator is row
    j of Pascal's triangle mod 2, bit t (from the top) set when C(j, t) is odd."""
    v = 0
    for j in range(32):
        if i >> j & 1:
            for t in range(j + 1):
                if math.comb(j, t) % 2:
                    v ^= 1 << (31 - t)
    return v


def grid(n):
    nx = math.isqrt(n)
    while n % nx:
        nx -= 1
    return nx, n // nx


class Sampler:
    def __init__(self, tech, spp, seed, frame):
        self.tech, self.spp = tech, spp
        self.key = hash2(seed, ((frame << 8) ^ 0x5A3B1E0F00) & M64)
        self.ekey = {n: hash2(self.key, name_hash(n)) for n, _ in PLAN}
        self.nx, self.ny = grid(spp)
        self.perms = {}

    # -- halton's digit permutations, one per (base, digit position)
    def perm(self, b, j):
        if (b, j) not in self.perms:
            g = MWC(hash2(hash2(self.key, 0x4A170E), (b << 32) | j))
            p = list(range(b))
            for i in range(b - 1, 0, -1):
                r = g.bounded(i + 1)
                p[i], p[r] = p[r], p[i]
            self.perms[(b, j)] = p
        return self.perms[(b, j)]

    def halton(self, b, h):
        if b == 2:
            return sum(self.perm(2, j)[(h >> j) & 1] << (31 - j) for j in range(32))
        k = 1
        while b ** (k + 1) <= 4096:
            k += 1
        n = 0
        while b ** n < 2 ** 32:
            n += 1
        C = -(-n // k)
        total = 0
        digits = [(h // b ** j) % b for j in range(C * k)]
        for t in range(C):
            N = 0
            for u in range(k):
                N = N * b + self.perm(b, t * k + u)[digits[t * k + u]]
            total += N * 2 ** 32 // b ** ((t + 1) * k)
        return total

    def get(self, x, y, i, name, size):
        pkey = hash2(self.key, (y << 32) | x)
        ek = self.ekey[name]
        if self.tech == "independent":
            g = MWC(hash2(pkey, i) ^ ek)
            return [g.next() for _ in range(2)][:size]
        if self.tech in ("stratified", "cmj"):
            pe = mix(pkey ^ ek)
            L = log2_ceil(self.spp)
            if size == 1:
                j = permute(i, self.spp, pe)
                return [stratum(j, self.spp, stream(pe, 1 + i) & M32)]
            c = permute(i, self.spp, pe)
            row, col = c // self.nx, c % self.nx
            if self.tech == "stratified":
                h = stream(pe, 1 + i)
                return [stratum(col, self.nx, h & M32), stratum(row, self.ny, h >> 32)]
            h = stream(pe, 1)
            sx = permute(col, self.nx, h)
            sy = permute(row, self.ny, ((h >> 32) | (h << 32)) & M64)
            h = stream(pe, 3 + i)
            return [stratum(col * self.ny + sy, self.spp, h & M32),
                    stratum(row * self.nx + sx, self.spp, h >> 32)]
        if self.tech == "sobol":
            L = log2_ceil(self.spp)
            M = 0
            for t in range(32):
                M |= ((x >> t) & 1) << (2 * t + 1) | ((y >> t) & 1) << (2 * t)
            Gi = (M << L) | i
            lo, hi = Gi & M32, Gi >> 32
            b = mix(hi ^ self.key)
            seed = ((b ^ ek) * G & M64) >> 32
            idx = rev32(lk(rev32(lo), seed))
            v = stream(ek, 1)
            out = [rev32(lk(idx, v & M32))]
            if size == 2:
                out.append(rev32(lk(rev32(sobol1(idx)), v >> 32)))
            return out
        if self.tech == "halton":
            h = (pkey >> 33) + i
            return [self.halton(PRIMES[DIM[name] + c], h) for c in range(size)]
        raise ValueError(self.tech)


TECHS = {"independent": 0, "stratified": 1, "halton": 2, "sobol": 3, "cmj": 5}
CASES = [
    # technique, spp, seed, frame, pixels, samples
    ("independent", 16, 0, 0, [(0, 0), (3, 4)], [0, 15]),
    ("independent", 2 ** 32, M64, 7, [(M32, M32)], [M32]),
    ("stratified", 16, 2026, 0, [(0, 0), (5, 9)], [0, 7, 15]),
    ("stratified", 12, 1, 3, [(100, 200)], [0, 11]),
    ("stratified", 2 ** 32, 5, 0, [(M32, 0)], [M32, 12345]),
    ("cmj", 16, 2026, 0, [(0, 0), (5, 9)], [0, 15]),
    ("cmj", 97, 8, 1, [(1, 1)], [0, 96]),
    ("sobol", 16, 2026, 0, [(0, 0), (1, 0), (6, 10)], [0, 1, 15]),
    ("sobol", 1, 0, 0, [(M32, M32)], [0]),
    ("sobol", 2 ** 32, 9, 2, [(70000, 3), (M32, M32)], [M32, 0]),
    ("sobol", 1000, M64, M32, [(123456, 654321)], [999]),
    ("halton", 16, 2026, 0, [(0, 0), (5, 9)], [0, 15]),
    ("halton", 2 ** 32, 3, 1, [(7, 7), (M32, 1)], [M32, 2 ** 31 + 5]),
]


def header():
    lines = []
    w = lines.append
    w("/* SPDX-License-Identifier: MIT */")
    w("/* Generated by tests/vectors/sampler_vectors.py; do not edit. */")
    w("#ifndef QRT_SAMPLER_KAT_H")
    w("#define QRT_SAMPLER_KAT_H")
    w("#include <stdint.h>")
    w("/* plan \"%s\"; handles in this order */" %
      " ".join("%s:%d" % e for e in PLAN))
    w("#define SAMPLER_KAT_PLAN \"%s\"" % " ".join("%s:%d" % e for e in PLAN))
    w("struct sampler_kat {")
    w("\tint technique;")
    w("\tuint64_t spp, seed;")
    w("\tuint32_t frame, x, y, i;")
    w("\tint effect;")
    w("\tuint32_t u[2];")
    w("};")
    w("static const struct sampler_kat sampler_kat[] = {")
    for tech, spp, seed, frame, pixels, samples in CASES:
        s = Sampler(tech, spp, seed, frame)
        for (x, y) in pixels:
            for i in samples:
                for e, (name, size) in enumerate(PLAN):
                    u = s.get(x, y, i, name, size) + [0]
                    w("\t{ %d, UINT64_C(%d), UINT64_C(0x%016x), %du, %du, %du, %du, %d, { %du, %du } },"
                      % (TECHS[tech], spp, seed, frame, x, y, i, e, u[0], u[1]))
    w("};")
    w("#endif")
    return "\n".join(lines) + "\n"


def main():
    text = header()
    mode = sys.argv[1] if len(sys.argv) > 1 else "--write"
    if mode == "--check":
        with open(OUT) as f:
            if f.read() != text:
                print("sampler_vectors.py: %s differs from a fresh computation" % OUT)
                return 1
        print("sampler_kat.h: ok")
        return 0
    with open(OUT, "w") as f:
        f.write(text)
    print("wrote", OUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
