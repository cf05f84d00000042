#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Keeps the rules of lib/'s layout (docs/design.md, "The core by area").

- lib/'s top holds only error.c, text.c, qrt.pc.in, shared private headers
  (qrti_*.h) and the area folders.
- Each area includes the public headers of its own area, of qrt/common.h and
  of the areas it may use, and no other area's private headers; nothing in
  lib/ includes platform/ or an OS header.
- A public header in lib/qrt/ includes only headers its area may use.
- platform/ uses lib's public headers, the shared private headers and the
  entropy area's private headers, nothing else of lib/.
- Every tracked source file carries an SPDX-License-Identifier line at its top.

Run from the top of the tree: layout_check.py [--selftest]. --selftest first
builds small trees that break each rule and checks that each is reported.
"""
import os
import re
import subprocess
import sys
import tempfile

AREAS = ("rng", "sampling", "discrepancy", "entropy", "stats")
# The public headers each area owns (lib/qrt/NAME.h).
OWNS = {
    "common": {"common.h"},
    "rng": {"mwc.h", "mwcx.h"},
    "sampling": {"radical.h", "sequences.h", "patterns.h", "spatial.h", "qs.h",
                 "optimized.h", "sampler.h"},
    "discrepancy": {"discrepancy.h", "optimize.h"},
    "entropy": {"source.h", "health.h", "pool.h", "sha256.h", "fwh.h", "platform.h"},
    "stats": {"stats.h"},
}
# Which other areas an area may use. The top of lib/ (error.c, text.c) and
# the shared private headers use only common.
USES = {
    "top": set(),
    "rng": set(),
    "sampling": {"rng"},
    "discrepancy": {"rng", "sampling"},
    "entropy": {"rng", "stats"},
    "stats": {"rng"},
}
TOP_FILES = {"error.c", "text.c", "qrt.pc.in"}
# System headers the core may include: C99's freestanding set plus string.h
# and math.h (mem*, sqrt, log: the firmware build lists what libm supplies),
# and two compiler headers for the x86 paths, each in its one place.
SYSTEM_OK = {"stdint.h", "stddef.h", "string.h", "math.h", "float.h", "limits.h",
             "stdarg.h", "stdbool.h", "iso646.h"}
SYSTEM_PLACES = {"cpuid.h": {"lib/qrti_cpu.h"},
                 "immintrin.h": {"lib/rng/mwc_lanes.c"}}
SPDX = "SPDX-License-Identifier: MIT"
SOURCE_EXT = (".c", ".h", ".py", ".sh", ".mk", ".ld", ".in", ".1")
SOURCE_NAMES = ("Makefile", "run")

INC = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def owner(public):
    for area, names in OWNS.items():
        if public in names:
            return area
    return None


def allowed_public(area):
    ok = set(OWNS["common"])
    if area in OWNS:
        ok |= OWNS[area]
    for dep in USES.get(area, ()):
        ok |= OWNS[dep]
    return ok


def area_of(rel):
    parts = rel.split("/")
    if len(parts) == 2:
        return "top"
    if parts[1] == "qrt":
        return owner(parts[2]) or "unknown"
    return parts[1]


def check_include(rel, kind, name, errors):
    """rel: path of the including file under the tree (lib/... or platform/...)."""
    where = "%s: #include %s%s%s" % (rel, "<" if kind == "<" else '"', name,
                                      ">" if kind == "<" else '"')
    if rel.startswith("platform/"):
        if kind == "<" or name.startswith("qrt/"):
            return
        if re.fullmatch(r"qrti_[a-z0-9_]+\.h", name) or \
                re.fullmatch(r"entropy/qrti_[a-z0-9_]+\.h", name) or \
                re.fullmatch(r"[a-z0-9_]+\.h", name):
            return  # shared private header, entropy's, or a platform/ header
        errors.append(where + ": platform/ may use lib's public headers, the shared "
                      "qrti_*.h and entropy/qrti_*.h only")
        return
    area = area_of(rel)
    if kind == "<":
        if name in SYSTEM_OK:
            return
        if rel in SYSTEM_PLACES.get(name, ()):
            return
        errors.append(where + ": not a header the portable core may include")
        return
    if name.startswith("platform/") or "/platform/" in name or name.startswith("../"):
        errors.append(where + ": lib/ never includes platform/ or reaches out of its folder")
        return
    if name.startswith("qrt/"):
        public = name[4:]
        if public == "qrt.h":
            errors.append(where + ": qrt/qrt.h is for users; include the headers you use")
        elif owner(public) is None:
            errors.append(where + ": no such public header in the area map")
        elif public not in allowed_public(area):
            errors.append(where + ": area '%s' may not use area '%s'" % (area, owner(public)))
        return
    if re.fullmatch(r"qrti_[a-z0-9_]+\.h", name):
        here = os.path.dirname(rel)
        # Same folder first (the compiler's own rule for quotes), then lib/.
        return here, name
    if "/" in name:
        errors.append(where + ": another area's private header")
        return
    # A generated table or other private header of the same folder.
    return os.path.dirname(rel), name


def check_tree(root, files):
    errors = []
    top = sorted(os.listdir(os.path.join(root, "lib")))
    for name in top:
        path = os.path.join(root, "lib", name)
        if os.path.isdir(path):
            if name not in AREAS + ("qrt",):
                errors.append("lib/%s/: not an area of the layout" % name)
        elif name not in TOP_FILES and not re.fullmatch(r"qrti_[a-z0-9_]+\.h", name):
            errors.append("lib/%s: only error.c, text.c, qrt.pc.in and shared private "
                          "headers (qrti_*.h) sit at lib/'s top" % name)
    qrt_dir = os.path.join(root, "lib", "qrt")
    publics = sorted(os.listdir(qrt_dir)) if os.path.isdir(qrt_dir) else []
    for public in publics:
        if public != "qrt.h" and owner(public) is None:
            errors.append("lib/qrt/%s: not in the area map of tests/layout/layout_check.py"
                          % public)
    if "qrt.h" in publics:
        with open(os.path.join(qrt_dir, "qrt.h"), encoding="utf-8") as f:
            umbrella = {n for _, n in INC.findall(f.read())}
        for public in publics:
            if public != "qrt.h" and "qrt/" + public not in umbrella:
                errors.append("lib/qrt/qrt.h: does not include qrt/%s" % public)
    for rel in files:
        if not (rel.startswith("lib/") or rel.startswith("platform/")):
            continue
        if not rel.endswith((".c", ".h")) or rel == "lib/qrt/qrt.h":
            continue
        text = open(os.path.join(root, rel), encoding="utf-8", errors="replace").read()
        for kind, name in INC.findall(text):
            found = check_include(rel, kind, name, errors)
            if found and rel.startswith("lib/"):
                here, hdr = found
                if not (os.path.exists(os.path.join(root, here, hdr)) or
                        (hdr.startswith("qrti_") and
                         os.path.exists(os.path.join(root, "lib", hdr)))):
                    errors.append("%s: #include \"%s\": neither in its folder nor a shared "
                                  "private header at lib/'s top" % (rel, hdr))
    for rel in files:
        base = os.path.basename(rel)
        if not (rel.endswith(SOURCE_EXT) or base in SOURCE_NAMES):
            continue
        path = os.path.join(root, rel)
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            head = [f.readline() for _ in range(2)]
        if not any(SPDX in line for line in head):
            errors.append("%s: no '%s' line at the top" % (rel, SPDX))
    return errors


def tracked(root):
    out = subprocess.run(["git", "ls-files"], cwd=root, capture_output=True, text=True)
    if out.returncode != 0:
        # Not a git checkout (a release tarball): every file under the tree.
        files = []
        for d, _, names in os.walk(root):
            for n in names:
                files.append(os.path.relpath(os.path.join(d, n), root))
        return files
    return [f for f in out.stdout.split("\n") if f]


def selftest():
    """Each broken rule in a small tree must be reported."""
    cases = {
        "top-level source": {"lib/extra.c": "/* %s */\n" % SPDX},
        "unknown area": {"lib/misc/x.c": "/* %s */\n" % SPDX},
        "rng uses sampling": {"lib/rng/a.c": '/* %s */\n#include "qrt/radical.h"\n' % SPDX},
        "private of another area": {
            "lib/stats/a.c": '/* %s */\n#include "rng/qrti_mwc.h"\n' % SPDX},
        "OS header": {"lib/stats/a.c": "/* %s */\n#include <stdio.h>\n" % SPDX},
        "platform include": {
            "lib/entropy/a.c": '/* %s */\n#include "platform/x86_rng.h"\n' % SPDX},
        "umbrella": {"lib/sampling/a.c": '/* %s */\n#include "qrt/qrt.h"\n' % SPDX},
        "public header dependency": {
            "lib/qrt/mwc.h": '/* %s */\n#include "qrt/stats.h"\n' % SPDX},
        "platform private": {
            "platform/a.c": '/* %s */\n#include "sampling/qrti_sampling.h"\n' % SPDX},
        "missing SPDX": {"lib/rng/a.c": "/* nothing */\n"},
        "cpuid elsewhere": {"lib/stats/a.c": "/* %s */\n#include <cpuid.h>\n" % SPDX},
        "unmapped public header": {"lib/qrt/new.h": "/* %s */\n" % SPDX},
        "umbrella misses one": {"lib/qrt/stats.h": "/* %s */\n" % SPDX},
    }
    good = {"lib/error.c": "/* %s */\n#include \"qrt/common.h\"\n" % SPDX,
            "lib/qrti_text.h": "/* %s */\n" % SPDX,
            "lib/rng/qrti_mwc.h": "/* %s */\n" % SPDX,
            "lib/rng/mwc.c": '/* %s */\n#include "qrt/mwc.h"\n#include "qrti_mwc.h"\n'
                             '#include <stdint.h>\n' % SPDX,
            "lib/sampling/a.c": '/* %s */\n#include "qrt/mwc.h"\n#include "qrti_text.h"\n'
                                % SPDX,
            "platform/b.c": '/* %s */\n#include "entropy/qrti_jitter.h"\n#include <stdio.h>\n'
                            % SPDX,
            "lib/qrt/mwc.h": '/* %s */\n#include "qrt/common.h"\n' % SPDX,
            "lib/qrt/qrt.h": '/* %s */\n#include "qrt/mwc.h"\n' % SPDX,
            "lib/entropy/qrti_jitter.h": "/* %s */\n" % SPDX}
    failures = 0
    for label, extra in [("a tree that keeps every rule", {})] + list(cases.items()):
        with tempfile.TemporaryDirectory() as d:
            tree = dict(good)
            tree.update(extra)
            for rel, text in tree.items():
                os.makedirs(os.path.join(d, os.path.dirname(rel)), exist_ok=True)
                with open(os.path.join(d, rel), "w") as f:
                    f.write(text)
            errs = check_tree(d, sorted(tree))
            ok = (not errs) if not extra else bool(errs)
            if not ok:
                failures += 1
                print("layout selftest: %s: %s" % (label, errs or "not reported"),
                      file=sys.stderr)
    if failures:
        return False
    print("layout selftest: %d broken trees reported, the good one passes" % len(cases))
    return True


def main():
    root = os.getcwd()
    if "--selftest" in sys.argv and not selftest():
        return 1
    errs = check_tree(root, tracked(root))
    for e in errs:
        print("layout: " + e, file=sys.stderr)
    if errs:
        return 1
    print("layout: lib/ areas, includes and SPDX lines follow docs/design.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
