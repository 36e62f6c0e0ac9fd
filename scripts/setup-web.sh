#!/usr/bin/env bash
# Installs the web view's page library (three.js) and its test driver
# (puppeteer-core) from npm, exactly as web/package-lock.json pins them, into
# web/node_modules. The web view (glovebridge --view web, glovectl view) needs
# this once; nothing is fetched at run time. Needs nodejs and npm.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
if ! command -v npm >/dev/null; then
  echo "setup-web: npm is missing: apt-get install npm (Debian 12), then run this again" >&2
  exit 1
fi
lock=$top/web/package-lock.json
stamp=$top/web/node_modules/.package-lock.json
if [ -f "$stamp" ] && [ "$stamp" -nt "$lock" ] && [ -f "$top/web/node_modules/three/build/three.module.js" ]; then
  echo "setup-web: web/node_modules is up to date"
  exit 0
fi
npm ci --prefix "$top/web" --no-audit --no-fund
