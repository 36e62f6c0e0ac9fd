#!/usr/bin/env bash
# Measures the MB to download for `apt-get install --no-install-recommends PKGS` on a minimal Debian 12:
# apt's resolver on an empty dpkg status, minus what the Priority: required set
# (debootstrap --variant=minbase) alone would download.
# Usage: scripts/deps-download-size.sh run   (a list name under scripts/deps/), or package names.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ $# -ge 1 ] && [ -f "$here/deps/$1.txt" ]; then
  set -- $(for l in "$@"; do sed -e "s/#.*//" "$here/deps/$l.txt"; done | tr -s " \t" "\n" | grep -v "^$" | sort -u)
fi
empty=$(mktemp)
req=$(apt-cache dumpavail | awk '/^Package:/{p=$2} /^Priority: required/{print p}' | sort -u | grep -v -- '-dbgsym$' | tr '\n' ' ')
size() {
  apt-get install -s -qq --no-install-recommends -o Dir::State::status="$empty" $req "$@" 2>/dev/null \
    | awk '/^Inst /{print $2}' | sort -u > "$empty.list"
  xargs -r apt-cache show --no-all-versions < "$empty.list" | awk '/^Size:/{s+=$2} END{print s+0}'
}
base=$(size)
with=$(size "$@")
echo "$(( (with - base) / 1000000 )) MB to download"
rm -f "$empty" "$empty.list"
