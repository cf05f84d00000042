#!/bin/sh
# SPDX-License-Identifier: MIT
# verdict.sh LOG STATUS: the pass/fail decision for a portable runner's
# output, shared by the host, Wine and qemu runs. Passes only when the
# program's exit status is 0 and the last line of LOG is exactly
# "N passed, 0 failed" with N > 0 (a runner that dies early prints no such
# line, so a crash after the last check still fails).
log=$1 status=$2
last=$(tail -n 1 "$log")
if [ "$status" -eq 0 ] && printf '%s\n' "$last" | grep -Eqx '[1-9][0-9]* passed, 0 failed'; then
	echo "portable runner: PASS ($last)"
	exit 0
fi
echo "portable runner: FAIL (exit status $status, last line: '$last')"
exit 1
