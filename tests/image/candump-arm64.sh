#!/usr/bin/env bash
# Prints the path of can-utils' candump for arm64, Debian 12's own binary, for
# the boot test's CAN check (the image has no can-utils; run.sh puts candump in
# the test copy's ci/). Fetched once with `apt-get download can-utils:arm64`
# (the arm64 architecture is added to dpkg as scripts/ci.d/20-cross.sh does)
# and unpacked under DIR (default /var/cache/glovebridge/can-utils-arm64),
# kept by the package's version. candump needs only libc6, which the image has.
# Usage: tests/image/candump-arm64.sh [DIR]
set -euo pipefail
dir=${1:-/var/cache/glovebridge/can-utils-arm64}
die() { echo "candump-arm64: error: $*" >&2; exit 1; }
# (Read whole first: grep -q on the pipe would end it early, and pipefail would
# take dpkg's SIGPIPE for "not there".)
foreign=$(dpkg --print-foreign-architectures)
if ! grep -qx arm64 <<<"$foreign"; then
  dpkg --add-architecture arm64
  timeout 300 apt-get update -q >&2
fi
version=$(apt-cache policy can-utils:arm64 | sed -n 's/^ *Candidate: *//p')
[ -n "$version" ] && [ "$version" != "(none)" ] ||
  die "no can-utils:arm64 in apt's lists (apt-get update, with the arm64 architecture)"
out=$dir/$version
if [ ! -x "$out/usr/bin/candump" ]; then
  mkdir -p "$dir"
  tmp=$(mktemp -d "$dir/.get.XXXXXX")
  # apt's _apt user cannot write into root's directories: fetch into /tmp.
  (cd "$tmp" && chmod 0777 . && timeout 300 apt-get download -q "can-utils:arm64=$version" >&2) ||
    die "apt-get download can-utils:arm64=$version failed"
  dpkg-deb -x "$tmp"/can-utils_*_arm64.deb "$tmp/x"
  # ELF e_machine (bytes 18-19, little-endian) 183: EM_AARCH64.
  [ "$(od -An -tu2 -j18 -N2 "$tmp/x/usr/bin/candump" | tr -d ' ')" = 183 ] ||
    die "$tmp/x/usr/bin/candump is not an arm64 program"
  rm -rf "$out" && mv "$tmp/x" "$out" && rm -rf "$tmp"
fi
echo "$out/usr/bin/candump"
