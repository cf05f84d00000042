#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-compare.sh "WINE-COMMAND" QRT.EXE HOST-QRT WORKDIR: the Windows CLI
# must print exactly what the host CLI prints (the host's is checked
# against the known answers by make check), in decimal and in --raw
# binary (which text-mode stdout would corrupt), and must refuse a bad
# argument with exit status 2.
set -u
run=$1 exe=$2 host=$3 dir=$4
fail=0
check() { # name, then the arguments
	name=$1
	shift
	$run "$exe" "$@" > "$dir/cli.win" 2> "$dir/cli.err"
	st=$?
	"$host" "$@" > "$dir/cli.host"
	if [ $st -ne 0 ]; then
		echo "FAIL qrt.exe $*: exit status $st"; cat "$dir/cli.err"; fail=1
	elif [ "$name" = text ] && tr -d '\r' < "$dir/cli.win" | cmp -s - "$dir/cli.host"; then
		echo "ok   qrt.exe $*: $(wc -l < "$dir/cli.host") lines as on the host"
	elif [ "$name" = raw ] && cmp -s "$dir/cli.win" "$dir/cli.host"; then
		echo "ok   qrt.exe $*: $(wc -c < "$dir/cli.host") bytes as on the host"
	else
		echo "FAIL qrt.exe $*: output differs from the host's"; fail=1
	fi
}
check text mwc --seed 1:2 --count 1000
check text mwc --seed64 18446744073709551615 --count 1000
check raw mwc --seed64 42 --raw --bytes 1000000
$run "$exe" mwc --count x > /dev/null 2> "$dir/cli.err"
st=$?
if [ $st -eq 2 ]; then
	echo "ok   qrt.exe mwc --count x: exit status 2"
else
	echo "FAIL qrt.exe mwc --count x: exit status $st, want 2"; fail=1
fi
exit $fail
