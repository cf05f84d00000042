#!/bin/sh
# SPDX-License-Identifier: MIT
# Checks a staged `make install`: the headers, both libraries, qrt.pc and
# the tools are there, and a program builds against them with pkg-config.
set -eu
stage=$1
prefix=$2
libdir=$stage$prefix/lib
for f in "$stage$prefix/include/qrt/qrt.h" "$libdir/libqrt.a" "$libdir/pkgconfig/qrt.pc" \
	 "$stage$prefix/bin/qrt" "$stage$prefix/share/man/man1/qrt.1"; do
	[ -e "$f" ] || { echo "install_check: missing $f"; exit 1; }
done
# a command and its page go together: no installed page without its
# command (qrt-trace's stays in the tree), no command without a page
for m in "$stage$prefix"/share/man/man1/*.1; do
	t=$(basename "$m" .1)
	[ -x "$stage$prefix/bin/$t" ] || { echo "install_check: $m installed without bin/$t"; exit 1; }
done
for t in "$stage$prefix"/bin/*; do
	[ -e "$stage$prefix/share/man/man1/$(basename "$t").1" ] ||
		{ echo "install_check: $t installed without its man page"; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/use.c" <<'C'
#include <qrt/qrt.h>
#include <stdio.h>
int main(void)
{
	qrt_mwc g;
	if (qrt_mwc_seed(&g, 1, 2))
		return 1;
	return qrt_mwc_next(&g) == 1965537971u ? 0 : 1;
}
C
export PKG_CONFIG_SYSROOT_DIR="$stage"
export PKG_CONFIG_LIBDIR="$libdir/pkgconfig"
# shellcheck disable=SC2046
cc -std=c99 -o "$tmp/use" "$tmp/use.c" $(pkg-config --cflags qrt) $(pkg-config --libs qrt)
LD_LIBRARY_PATH="$libdir" "$tmp/use"
cc -std=c99 -o "$tmp/use-static" "$tmp/use.c" $(pkg-config --cflags qrt) "$libdir/libqrt.a" -lm
"$tmp/use-static"
echo "install_check: headers, libraries, qrt.pc, tools and man page installed; pkg-config link works"
