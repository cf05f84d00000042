#!/bin/sh
# SPDX-License-Identifier: MIT
# Exit codes and output contract of `qrt entropy` (docs/man/qrt.1):
# --list exits 0 with one line per source; a failing or absent source
# exits 1 with one stderr line and nothing on stdout; an unknown name or
# a malformed request exits 2; --bytes N writes exactly N bytes.
set -u
qrt=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() { # expect CODE STDOUT_BYTES STDERR_LINES -- args...
	code=$1 bytes=$2 lines=$3
	shift 4
	$TEST_WRAPPER "$qrt" entropy "$@" >"$tmp/out" 2>"$tmp/err"
	rc=$?
	got=$(wc -c <"$tmp/out" | tr -d ' ')
	errl=$(wc -l <"$tmp/err" | tr -d ' ')
	if [ "$rc" != "$code" ] || { [ "$bytes" != "-" ] && [ "$got" != "$bytes" ]; } ||
	   { [ "$lines" != "-" ] && [ "$errl" != "$lines" ]; }; then
		echo "FAIL: qrt entropy $*: exit $rc (want $code), $got bytes (want $bytes), $errl stderr lines (want $lines)"
		sed 's/^/  stderr: /' "$tmp/err"
		fail=1
	fi
}
expect 0 - 0 -- --list
n=$($TEST_WRAPPER "$qrt" entropy --list | wc -l | tr -d ' ')
[ "$n" = 10 ] || { echo "FAIL: --list printed $n lines, want 10"; fail=1; }
$TEST_WRAPPER "$qrt" entropy --list | grep -q '^fwh  *QRT_ENOTSUP: bare metal only' ||
	{ echo "FAIL: --list does not explain fwh"; fail=1; }
# fwh has no register hooks on a hosted OS: a reason, exit 1, no output
expect 1 0 1 -- --source fwh --bytes 64
grep -q 'intel-rng' "$tmp/err" || { echo "FAIL: fwh reason: $(cat "$tmp/err")"; fail=1; }
expect 1 0 1 -- --source fwh --raw
expect 2 0 1 -- --source nosuch
expect 2 0 1 -- --source pool --raw
expect 2 0 1 -- --bogus
expect 2 0 1 -- --source os --bytes x
expect 2 0 1 --
expect 0 100 0 -- --source os --bytes 100
expect 0 0 0 -- --source os --bytes 0
expect 0 33 0 -- --source os --bytes 33 --raw
if $TEST_WRAPPER "$qrt" entropy --list | grep -q '^rdrand  *available'; then
	expect 0 13 0 -- --source rdrand --raw --bytes 13
	expect 0 4096 0 -- --source rdrand --bytes 4096
fi
# the pool names its sources on stderr (one line)
expect 0 64 1 -- --source pool --bytes 64
[ $fail = 0 ] && echo "qrt entropy CLI: exit codes and output sizes as documented"
exit $fail
