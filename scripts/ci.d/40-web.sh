#!/usr/bin/env bash
# CI stage: the web view in a real browser (issue 13). Debian's chromium,
# headless, driven by puppeteer-core (web/test/browser.test.mjs): the page loads
# with no console error, an open hand and a fist differ in a screenshot of the
# hand, >= 90 % of a 75 Hz stream's frames reach the page over 10 s, the page
# reconnects after a server restart, a two-glove board's hands are both drawn.
# Then three.js's own BVHLoader reads a
# glovectl record --bvh file (web/test/bvh.test.mjs) when that test exists.
# TIME BOUND: 180 s for the browser test, 60 s for the BVH test, enforced
# with timeout (about 50 s on the 2-core CI machine, busy).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
build=build/sim-release
"$top/scripts/setup-web.sh"  # installs Debian's npm first where there is none
cmake --preset sim-release >/dev/null
cmake --build "$build" -j "$(nproc)" --target glovebridge glovectl
t0=$(date +%s)
timeout --kill-after=10 180 node web/test/browser.test.mjs "$build" "$top/$build/web-test"
if [ -f web/test/bvh.test.mjs ]; then
  timeout --kill-after=10 60 node web/test/bvh.test.mjs "$build"
fi
echo "40-web: $(( $(date +%s) - t0 )) s"
