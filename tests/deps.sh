#!/bin/sh
# SPDX-License-Identifier: MIT
# Installs the Debian packages named on the command line that are not yet
# installed. Idempotent: with nothing missing it changes nothing. Packages
# with an :i386 suffix enable the i386 architecture first (for -m32 tests).
set -eu
SUDO=
if [ "$(id -u)" -ne 0 ]; then
	command -v sudo >/dev/null 2>&1 || { echo "deps: not root and no sudo" >&2; exit 1; }
	SUDO=sudo
fi
native=$(dpkg --print-architecture)
missing=
for p in "$@"; do
	# With a foreign architecture enabled, "libfoo-dev" matches every
	# installed architecture; only the native (or arch: all) one counts
	# for a name without a suffix.
	case $p in
	*:*) want="${p#*:}" ;;
	*) want="$native" ;;
	esac
	dpkg-query -W -f='${Architecture} ${db:Status-Status}\n' "$p" 2>/dev/null |
		grep -Eqx "($want|all) installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
	echo "deps: all $# Debian packages already installed"
	exit 0
fi
case "$missing" in
*:i386*)
	if ! dpkg --print-foreign-architectures | grep -qx i386; then
		echo "deps: enabling the i386 architecture (for -m32 tests)"
		$SUDO dpkg --add-architecture i386
	fi ;;
esac
echo "deps: installing:$missing"
$SUDO apt-get update
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
