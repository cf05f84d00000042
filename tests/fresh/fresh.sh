#!/bin/sh
# SPDX-License-Identifier: MIT
# The README's quick start on a bare Debian machine (issue #13, part 1).
#
# Builds a minimal Debian root with mmdebstrap (--variant=apt plus git, make
# and sudo: what a new user has before reading the README), clones this
# repository's HEAD commit into it, and runs the README's two commands there,
# exactly as tests/fresh/readme_commands.sh reads them from README.md, as
# root in a chroot, each in one invocation. Nothing is cached between runs:
# every package comes from the mirror each time, so a missing install step
# fails here even when the host has the package.
#
# Needs root and mmdebstrap (in DEB_PACKAGES via tests/fresh/fresh.mk). The
# mounts (a tmpfs for the root, /proc, /sys, /dev) live in a private mount
# namespace (unshare -m), so they vanish with it whatever happens.
# Environment: FRESH_SUITE (default bookworm); FRESH_TMPFS=auto|yes|no (the
# root on a tmpfs: auto = when more than 12 GB of memory is available; the
# root needs about 4.5 GB); FRESH_DIR (where the root or its mount point
# goes, default /var/tmp); FRESH_KEEP=1 keeps an on-disk root for a look.
set -eu
cd "$(dirname "$0")/../.."
suite=${FRESH_SUITE:-bookworm}
start=$(date +%s)
say() { echo "fresh: $* ($(( $(date +%s) - start )) s)"; }

[ "$(id -u)" -eq 0 ] || { echo "fresh: needs root (mmdebstrap, chroot, mounts)" >&2; exit 1; }
command -v mmdebstrap >/dev/null 2>&1 ||
	{ echo "fresh: needs mmdebstrap ('make deps' installs it)" >&2; exit 1; }
command -v unshare >/dev/null 2>&1 || { echo "fresh: needs unshare (util-linux)" >&2; exit 1; }

first=$(sh tests/fresh/readme_commands.sh first)
test_cmd=$(sh tests/fresh/readme_commands.sh test)
commit=$(git rev-parse HEAD)
if ! git diff --quiet HEAD 2>/dev/null; then
	echo "fresh: note: the working tree has uncommitted changes; testing commit $commit only"
fi

# The host's Debian sources for this suite (so the root uses the mirror this
# machine reaches); without any, mmdebstrap's default (deb.debian.org, with
# updates and security for a stable release).
mirrors=
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
	[ -f "$f" ] || continue
	grep -Eq "^[^#]*(deb |Suites:).*\\b$suite\\b" "$f" || continue
	grep -Eq '^[^#]*debian' "$f" || continue
	mirrors="$mirrors $f"
done
if [ -n "$mirrors" ]; then
	say "mirror: the host's sources for $suite:$mirrors"
else
	say "mirror: none for $suite in /etc/apt/sources.list*; mmdebstrap's default"
fi

# The root lives on a tmpfs when the machine has the memory (dpkg's many
# small writes and the final delete are then fast, and the tmpfs vanishes
# with the mount namespace); else on disk under FRESH_DIR.
avail_kb=$(awk '/^MemAvailable:/ { print $2 }' /proc/meminfo)
tmpfs=no
if [ "${FRESH_TMPFS:-auto}" = yes ] ||
   { [ "${FRESH_TMPFS:-auto}" = auto ] && [ "${avail_kb:-0}" -gt $((12 * 1024 * 1024)) ]; }; then
	tmpfs=yes
fi
[ "${FRESH_KEEP:-0}" = 1 ] && tmpfs=no
root=$(mktemp -d "${FRESH_DIR:-/var/tmp}/qrt-fresh.XXXXXX")
cleanup() {
	rc=$?
	# processes left in the root (none expected): report and end them by pid
	for p in /proc/[0-9]*; do
		[ "$(readlink "$p/root" 2>/dev/null)" = "$root" ] || continue
		echo "fresh: process ${p#/proc/} still runs in the root: $(tr '\0' ' ' < "$p/cmdline")"
		kill "${p#/proc/}" 2>/dev/null || true
	done
	if [ "${FRESH_KEEP:-0}" = 1 ]; then
		echo "fresh: root kept in $root"
	elif grep -q " $root" /proc/self/mountinfo; then
		echo "fresh: something is still mounted under $root; not deleting it" >&2
		rc=1
	else
		rm -rf --one-file-system "$root"
	fi
	exit $rc
}
trap cleanup EXIT INT TERM
if [ $tmpfs = yes ]; then
	say "root on a tmpfs (MemAvailable $((avail_kb / 1024)) MB; FRESH_TMPFS=no for disk)"
else
	say "root on disk in $root"
fi

# Everything from here runs in one private mount namespace (unshare -m):
# the tmpfs and the /proc, /sys, /dev mounts of the root exist only there
# and vanish with it, whatever happens. Each README command runs alone in a
# clean environment, as root, from the clone.
unshare --mount --propagation private -- sh -eu -c '
	suite=$1 root=$2 tmpfs=$3 commit=$4 mirrors=$5 start=$6; shift 6
	say() { echo "fresh: $* ($(( $(date +%s) - start )) s)"; }
	[ "$tmpfs" = no ] || mount -t tmpfs -o size=12g,mode=0755 qrt-fresh "$root"
	say "mmdebstrap --variant=apt --include=git,make,sudo $suite $root"
	# shellcheck disable=SC2086
	mmdebstrap --quiet --variant=apt --include=git,make,sudo "$suite" "$root" $mirrors
	say "bare root: $(du -sm --one-file-system "$root" | cut -f1) MB"
	cp -L /etc/resolv.conf "$root/etc/resolv.conf"
	git clone --quiet --no-local --no-checkout . "$root/root/qrt"
	git -C "$root/root/qrt" checkout --quiet --detach "$commit"
	say "cloned $commit into /root/qrt"
	mount -t proc proc "$root/proc"
	mount -t sysfs sysfs "$root/sys"
	mount --rbind /dev "$root/dev"
	for c in "$@"; do
		t0=$(date +%s)
		say "# $c"
		if ! chroot "$root" /usr/bin/env -i HOME=/root TERM=dumb \
			PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
			sh -c "cd /root/qrt && $c"; then
			say "FAILED: \"$c\" on a bare $suite root, after $(( $(date +%s) - t0 )) s"
			exit 1
		fi
		say "\"$c\" passed in $(( $(date +%s) - t0 )) s"
	done
	say "root grew to $(du -sm --one-file-system "$root" | cut -f1) MB"
' fresh "$suite" "$root" "$tmpfs" "$commit" "$mirrors" "$start" "$first" "$test_cmd"
say "the README's commands pass on a bare $suite root"
