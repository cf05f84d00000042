#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the fixed input files on which qrt's batteries are compared with
rngtest and ent (tests/stats/compare.sh). Deterministic: Python's seeded
Mersenne Twister, big-integer bit operations, and run-length constructions
that put FIPS 140-2 counts exactly on the boundaries of rngtest's intervals.

usage: gen_files.py OUTDIR
"""
import os
import random
import sys

BLOCK = 2500          # bytes per FIPS block
BOOT = b"\x5a\xa5\x0f\xf0"  # rngtest's first word: seeds the continuous test


def rbytes(rnd, n):
    return rnd.randbytes(n)


def bits_to_bytes(bits):
    out = bytearray()
    for i in range(0, len(bits), 8):
        v = 0
        for b in bits[i:i + 8]:
            v = 2 * v + b
        out.append(v)
    return bytes(out)


def biased(rnd, n, k):
    """P(bit = 1) = 1/2 + 2^-(k+1): r1 | (r2 & ... & r_{k+1})."""
    acc = int.from_bytes(rbytes(rnd, n), "big")
    for _ in range(k - 1):
        acc &= int.from_bytes(rbytes(rnd, n), "big")
    acc |= int.from_bytes(rbytes(rnd, n), "big")
    return acc.to_bytes(n, "big")


def run_block(rnd, first, zeros, ones, extra):
    """A block from run-length counts: zeros[k]/ones[k] runs of length k+1
    (k = 5: length 6, then `extra` bits spread over the last colour's
    6+ runs). Both colours have the same number of runs, alternating from
    `first`."""
    def lengths(spec, add):
        out = []
        for k, c in enumerate(spec[:5]):
            out += [k + 1] * c
        six = [6] * spec[5]
        i = 0
        while add > 0:
            six[i % len(six)] += 1
            add -= 1
            i += 1
        out += six
        rnd.shuffle(out)
        return out
    z = lengths(zeros, 0)
    o = lengths(ones, extra)
    assert len(z) == len(o)
    bits = []
    for a, b in zip(z, o):
        if first == 0:
            bits += [0] * a + [1] * b
        else:
            bits += [1] * b + [0] * a
    assert len(bits) == 20000, len(bits)
    return bits_to_bytes(bits)


def runs_boundary_blocks(rnd):
    """Blocks whose run counts sit on and next to the bounds of each
    interval, with either first bit, so rngtest's bookkeeping (runs filed
    under the colour that ends them, the phantom run of a block starting
    with 1) is exercised on every bucket."""
    lo = [2315, 1114, 527, 240, 103, 103]
    hi = [2685, 1386, 723, 384, 209, 209]
    base = [2500, 1300, 625, 312, 156, 156]
    blocks = []
    for k in range(6):
        for bound in (lo[k] - 1, lo[k], lo[k] + 1, hi[k] - 1, hi[k], hi[k] + 1):
            for colour in (0, 1):
                for first in (0, 1):
                    z = list(base)
                    o = list(base)
                    (z if colour == 0 else o)[k] = bound
                    # equal run counts per colour: adjust the other colour's
                    # length-1 runs
                    other = o if colour == 0 else z
                    other[0] += sum(z if colour == 0 else o) - sum(other)
                    bz = sum((i + 1) * c for i, c in enumerate(z))
                    bo = sum((i + 1) * c for i, c in enumerate(o))
                    extra = 20000 - bz - bo
                    if extra < 0:
                        continue
                    # put the spare bits in the colour not under test
                    if colour == 0:
                        blk = run_block(rnd, first, z, o, extra)
                    else:
                        # build with colours swapped, then complement
                        blk = run_block(rnd, 1 - first, o, z, extra)
                        blk = bytes(x ^ 0xFF for x in blk)
                    blocks.append(blk)
    return blocks


def set_bits(block, start, length, value):
    b = bytearray(block)
    for p in range(start, start + length):
        if value:
            b[p // 8] |= 0x80 >> (p % 8)
        else:
            b[p // 8] &= ~(0x80 >> (p % 8)) & 0xFF
    return bytes(b)


def longrun_blocks(rnd):
    """Runs of 25 and 26 bits at the start, the end, across the 64-bit word
    boundaries qrt's bit-parallel code uses, and across the last half word."""
    out = []
    for length in (25, 26, 27):
        for start in (0, 1, 40, 63, 64 - 13, 2496 * 8 - 13, 20000 - length,
                      20000 - length - 1, 9999):
            for value in (0, 1):
                blk = rbytes(rnd, BLOCK)
                blk = set_bits(blk, start, length, value)
                # bound the run with opposite bits so its length is exact
                if start > 0:
                    blk = set_bits(blk, start - 1, 1, 1 - value)
                if start + length < 20000:
                    blk = set_bits(blk, start + length, 1, 1 - value)
                out.append(blk)
    return out


def monobit_blocks(rnd):
    """Blocks with exactly 9724..9726 and 10274..10276 ones."""
    out = []
    for target in (9724, 9725, 9726, 10274, 10275, 10276):
        bits = [1] * target + [0] * (20000 - target)
        rnd.shuffle(bits)
        out.append(bits_to_bytes(bits))
    return out


def main():
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    rnd = random.Random(20261212)
    files = {}
    files["random"] = rbytes(rnd, 4 + 400 * BLOCK + 1234)
    files["biased"] = biased(rnd, 4 + 400 * BLOCK, 7)        # P(1) = 0.5078
    files["biased_heavy"] = biased(rnd, 100000, 2)          # P(1) = 0.625
    stuck = bytearray(rbytes(rnd, 4 + 200 * BLOCK))
    for i in range(4, len(stuck) - 8, 9000):                # repeated words
        stuck[i + 4:i + 8] = stuck[i:i + 4]
    stuck[50000:60000] = b"\x00" * 10000                    # stuck at 0
    stuck[80000:81000] = b"\xff" * 1000                     # stuck at 1
    for i in range(120000, 140000):                         # one stuck bit
        stuck[i] |= 0x10
    files["stuck"] = bytes(stuck)
    pattern = rbytes(rnd, 997)
    files["periodic"] = (pattern * (4 + 200 * BLOCK // 997 + 1))[:4 + 200 * BLOCK]
    files["period4"] = rbytes(rnd, 4) * (50 * BLOCK // 4 + 1)
    files["alternating"] = b"\xaa" * (4 + 10 * BLOCK)
    files["zeros"] = b"\x00" * (4 + 10 * BLOCK)
    files["runs_bounds"] = BOOT + b"".join(runs_boundary_blocks(rnd))
    files["longrun_bounds"] = BOOT + b"".join(longrun_blocks(rnd))
    files["monobit_bounds"] = BOOT + b"".join(monobit_blocks(rnd))
    files["short_2503"] = rbytes(rnd, 2503)
    files["short_2504"] = rbytes(rnd, 2504)
    for n in (1, 2, 5, 6, 7, 13):
        files["tiny_%d" % n] = rbytes(rnd, n)
    files["flat"] = bytes(range(256)) * 40
    files["text"] = (b"Quasi-random techniques: hardware entropy, "
                     b"multiply-with-carry, low-discrepancy sampling.\n") * 300
    for name, data in files.items():
        with open(os.path.join(outdir, name + ".bin"), "wb") as f:
            f.write(data)
    print(" ".join(sorted(files)))


if __name__ == "__main__":
    main()
