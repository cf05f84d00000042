#!/bin/sh
# SPDX-License-Identifier: MIT
# core-check.sh NM SIZE LIBM OBJ...: checks the cross-compiled core objects
# keep the rules of lib/ that a compiler can see:
#  - no global state: .data and .bss are empty in every object;
#  - no OS, stdio or malloc: the only undefined symbols are the core's own
#    (qrt_, qrti_), the platform hooks of the shared backends (qrtp_: the
#    jitter and OS backends and the registry live in lib/entropy/ and call
#    the clock or generator that a platform/ file supplies; the firmware
#    links none of them, since nothing it uses names those backends), the
#    compiler's runtime helpers (__aeabi_*, __gnu_*,
#    __*di3 and friends from libgcc), the four functions GCC may emit
#    even with -ffreestanding (memcpy, memmove, memset, memcmp), the pure
#    <string.h> functions that touch no global state and allocate nothing
#    (strlen, strcmp, memchr, ...; not strtok, strerror or strdup), and the
#    math functions of LIBM (the toolchain's libm.a; reported as used).
set -u
nm=$1 size=$2 libm=$3
shift 3
fail=0
totals=$($size -t "$@" | awk '/\(TOTALS\)/ { print $2 + $3 }')
if [ "$totals" != 0 ]; then
	echo "core-check: FAIL: .data + .bss = $totals bytes (lib/ must have no globals)"
	$size "$@"
	fail=1
fi
ext=$($nm -u "$@" | awk 'NF == 2 { print $2 }' | sort -u |
	grep -Ev '^(qrt[ip]?_.*|__aeabi_.*|__gnu_.*|__[a-z]+[sdt]i[23]|memcpy|memmove|memset|memcmp|memchr|strlen|strnlen|strcmp|strncmp|strchr|strrchr|strspn|strcspn|strstr)$')
math=
bad=
if [ -n "$ext" ]; then
	mathdefs=$($nm -g --defined-only "$libm" 2>/dev/null | awk 'NF == 3 && $2 ~ /[TW]/ { print $3 }' | sort -u)
	for s in $ext; do
		if printf '%s\n' "$mathdefs" | grep -qx "$s"; then math="$math $s"; else bad="$bad $s"; fi
	done
fi
[ -n "$math" ] && echo "core-check: the core uses libm:$math"
if [ -n "$bad" ]; then
	echo "core-check: FAIL: the core calls outside itself:" $bad
	fail=1
fi
[ $fail -eq 0 ] && echo "core-check: no .data/.bss, no calls outside the core and compiler runtime"
exit $fail
