#!/usr/bin/env bash
# Installs every Debian package the project needs: the union of scripts/deps/*.txt
# (one package a line, '#' starts a comment). Each component keeps its own list.
# With arguments, only those lists: `install-deps.sh run` (scripts/run.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lists=("$here"/deps/*.txt)
if [ $# -gt 0 ]; then
  lists=()
  for l in "$@"; do
    [ -f "$here/deps/$l.txt" ] || { echo "install-deps: no list scripts/deps/$l.txt" >&2; exit 2; }
    lists+=("$here/deps/$l.txt")
  done
fi
mapfile -t pkgs < <(sed -e 's/#.*//' "${lists[@]}" | tr -s ' \t' '\n' | grep -v '^$' | sort -u)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
