#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Why qrt_mwc fails Crush's 3-D tests: the lattice of its outputs.

A lag-1 MWC with multiplier a and base b = 2^32 is z -> a*z mod p on
z = c*b + x, p = a*b - 1, and its output satisfies x_n / b = z_{n+1} / p to
within 2^-32. So successive outputs u_n = x_n / 2^32 are, up to that
error, successive values of the multiplicative congruential generator
(a, p), whose t-tuples lie on a lattice. This script finds a short vector h
of the dual lattice (h0 + h1*a + h2*a^2 = 0 mod p) by LLL reduction, prints
its length against the best possible order p^(1/t), and then measures how
far h . (u_n, u_n+1, u_n+2) is from an integer over 200000 real outputs:
for a random sequence that distance is uniform on [0, 1/2].

  tests/battery/mwc_lattice.py       (python3; big integers only)
"""
import math
from fractions import Fraction

B = 2 ** 32
GENS = [("qrt_mwc  (output x)", 1965537969, lambda z: z % B),
        ("qrt_mwcx (output x^c)", 4294883355, lambda z: (z % B) ^ (z // B))]


def lll(B, delta=Fraction(3,4)):
    B=[list(map(int,b)) for b in B]; n=len(B)
    def dot(u,v): return sum(x*y for x,y in zip(u,v))
    def gs():
        Bs=[]; mu=[[Fraction(0)]*n for _ in range(n)]
        for i in range(n):
            v=[Fraction(x) for x in B[i]]
            for j in range(i):
                mu[i][j]=Fraction(dot(B[i],Bs[j]))/dot(Bs[j],Bs[j]) if dot(Bs[j],Bs[j]) else 0
                v=[a-mu[i][j]*b for a,b in zip(v,Bs[j])]
            Bs.append(v)
        return Bs,mu
    Bs,mu=gs(); k=1
    while k<n:
        for j in range(k-1,-1,-1):
            q=round(mu[k][j])
            if q:
                B[k]=[a-q*b for a,b in zip(B[k],B[j])]; Bs,mu=gs()
        if dot(Bs[k],Bs[k]) >= (delta-mu[k][k-1]**2)*dot(Bs[k-1],Bs[k-1]): k+=1
        else:
            B[k],B[k-1]=B[k-1],B[k]; Bs,mu=gs(); k=max(k-1,1)
    return B

def dual_short(a, p, t):
    rows = [[p] + [0] * (t - 1)]
    for i in range(1, t):
        r = [(-pow(a, i, p)) % p] + [0] * (t - 1)
        r[i] = 1
        rows.append(r)
    red = lll(rows)
    red.sort(key=lambda r: sum(x * x for x in r))
    return red[0]


def main():
    for name, a, out in GENS:
        p = a * B - 1
        print(name, " a =", a, " p = a*2^32-1 =", p)
        for t in (2, 3, 4):
            h = dual_short(a, p, t)
            assert sum(h[i] * pow(a, i, p) for i in range(t)) % p == 0
            print("  t=%d  short dual vector %s  log2|h| = %.2f  (p^(1/t) = 2^%.2f)"
                  % (t, h, math.log2(math.sqrt(sum(x * x for x in h))), math.log2(p) / t))
        h = dual_short(a, p, 3)
        z = 987654321987 % p
        us = []
        for _ in range(200000):
            z = z * a % p
            us.append(out(z) / B)
        worst = 0.0
        for n in range(len(us) - 2):
            v = h[0] * us[n] + h[1] * us[n + 1] + h[2] * us[n + 2]
            worst = max(worst, abs(v - round(v)))
        print("  max over 200000 output triples of dist(h . u, Z) = %.3g  (random: ~0.5)"
              % worst)


if __name__ == "__main__":
    main()
