#!/bin/sh
# SPDX-License-Identifier: MIT
# Prints the README's quick-start commands, as written there: the lines
# indented four spaces under "## Quick start" that start with "make", each
# without its "# ..." comment. `readme_commands.sh first` prints the first
# (install, build, demo), `readme_commands.sh test` the second (the test
# suite); .ci/run and tests/fresh/fresh.sh run what this prints, so the README
# cannot drift from what CI runs. Fails unless there are exactly two.
set -eu
readme=${README:-$(dirname "$0")/../../README.md}
cmds=$(awk '/^## Quick start/ { q = 1; next } /^## / { q = 0 }
	q && /^    make / { sub(/^ +/, ""); sub(/ *#.*$/, ""); print }' "$readme")
n=$(printf '%s\n' "$cmds" | grep -c . || true)
if [ "$n" -ne 2 ]; then
	echo "readme_commands: want 2 'make' lines under '## Quick start' in $readme, found $n" >&2
	exit 1
fi
case ${1:-} in
first) printf '%s\n' "$cmds" | sed -n 1p ;;
test) printf '%s\n' "$cmds" | sed -n 2p ;;
*) echo "usage: readme_commands.sh first|test" >&2; exit 2 ;;
esac
