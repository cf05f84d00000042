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
# --list opens every available source (the jitter ones measure themselves,
# a few seconds): run it once and look at what it printed
expect 0 - 0 -- --list
cp "$tmp/out" "$tmp/list"
n=$(wc -l <"$tmp/list" | tr -d ' ')
[ "$n" = 12 ] || { echo "FAIL: --list printed $n lines, want 12"; fail=1; }
grep -q '^fwh  *QRT_ENOTSUP: bare metal only' "$tmp/list" ||
	{ echo "FAIL: --list does not explain fwh"; fail=1; }
grep -q '^os  *available; claims [0-9.]* bits per 8-bit sample$' "$tmp/list" ||
	{ echo "FAIL: --list gives no claim for os"; fail=1; }
if grep -q '^jitter-busy  *available' "$tmp/list"; then
	grep -q '^jitter-busy  *available; claims 0\.[0-9]* bits per 8-bit sample, measured at open: 1/4 of the start-up assessment [0-9.]* (.*, 100000 samples), at most 0\.500$' "$tmp/list" ||
		{ echo "FAIL: --list does not say how jitter-busy settled its claim"; fail=1; }
fi
grep -q '^pool  *available: [0-9]* sources; each 32-byte block hashes' "$tmp/list" ||
	{ echo "FAIL: --list does not say what the pool guarantees"; fail=1; }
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
if grep -q '^rdrand  *available' "$tmp/list"; then
	expect 0 13 0 -- --source rdrand --raw --bytes 13
	expect 0 4096 0 -- --source rdrand --bytes 4096
fi
# the pool names its sources on stderr (one line); it asks for at least
# --min-sources of them, and more than it has is a failure without output
expect 0 64 1 -- --source pool --bytes 64
grep -q '^qrt: entropy: pool of [0-9]* (at least 1 per block):' "$tmp/err" ||
	{ echo "FAIL: pool line: $(cat "$tmp/err")"; fail=1; }
expect 1 0 1 -- --source pool --min-sources 16 --bytes 64
grep -q 'at least 16 needed' "$tmp/err" || { echo "FAIL: pool minimum: $(cat "$tmp/err")"; fail=1; }
expect 2 0 1 -- --source pool --min-sources 0
expect 2 0 1 -- --source pool --min-sources 17
expect 2 0 1 -- --source os --min-sources 2
[ $fail = 0 ] && echo "qrt entropy CLI: exit codes and output sizes as documented"
exit $fail
