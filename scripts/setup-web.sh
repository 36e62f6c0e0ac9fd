#!/usr/bin/env bash
# Installs the web view's page library (three.js) and its test driver
# (puppeteer-core) from npm, exactly as web/package-lock.json pins them (npm ci
# checks each package's sha512), into web/node_modules. The web view
# (glovebridge --view web, glovectl view) needs this once; nothing is fetched
# at run time.
#   setup-web.sh              three.js and puppeteer-core (scripts/ci.d/40-web.sh)
#   setup-web.sh --page-only  three.js alone (scripts/run.sh --view web): 4.8 MB
# Without npm it first installs Debian 12's (apt-get install npm, with Node:
# 33 MB, measured with scripts/deps-download-size.sh). npm is not in a
# scripts/deps list: Debian's npm conflicts with the nodejs builds that bundle
# their own npm (NodeSource's), so it is installed only where none is found.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
page_only=no
[ "${1:-}" = "--page-only" ] && page_only=yes
if ! command -v npm >/dev/null; then
  echo "setup-web: installing Debian's npm (once; the web page's three.js comes through it)" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends npm
fi
lock=$top/web/package-lock.json
stamp=$top/web/node_modules/.package-lock.json
have() { [ -f "$top/web/node_modules/$1" ]; }
if [ -f "$stamp" ] && [ "$stamp" -nt "$lock" ] && have three/build/three.module.js &&
  { [ $page_only = yes ] || have puppeteer-core/package.json; }; then
  echo "setup-web: web/node_modules is up to date"
  exit 0
fi
if [ $page_only = yes ]; then
  npm ci --prefix "$top/web" --omit=dev --no-audit --no-fund
else
  npm ci --prefix "$top/web" --no-audit --no-fund
fi
