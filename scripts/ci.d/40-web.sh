#!/usr/bin/env bash
# CI stage: the web view in a real browser (issue 13). Debian's chromium,
# headless, driven by puppeteer-core (web/test/browser.test.mjs): the page loads
# with no console error, an open hand and a fist differ in a screenshot of the
# hand, >= 90 % of a 75 Hz stream's frames reach the page over 10 s, the page
# reconnects after a server restart, a two-glove board's hands are both drawn.
# Then three.js's own BVHLoader reads a
# glovectl record --bvh file (web/test/bvh.test.mjs); the page's skinned hands
# show the BVH export's angles and pose, both hands, read back from their
# bones (web/test/hand.test.mjs); the page on a phone (chromium's mobile
# emulation, 390 px, touch: web/test/phone.test.mjs); the board's page runs
# the button's calibration and serves the recordings, and nothing it does
# loses the stored calibration (web/test/board.test.mjs).
# TIME BOUND: 180 s for the browser test, 60 s for the BVH test, 120 s each
# for the hand and phone tests, 180 s for the board test (a whole calibration
# with the model's motions is about 35 s of steps), enforced with timeout
# (measured on the 2-core machine at a load average of 13: 97 s for the
# stage's tests, the build up to date; the board test alone 51 s).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
build=build/sim-release
"$top/scripts/setup-web.sh"  # installs Debian's npm first where there is none
cmake --preset sim-release >/dev/null
cmake --build "$build" -j "$(nproc)" --target glovebridge glovectl
t0=$(date +%s)
timeout --kill-after=10 180 node web/test/browser.test.mjs "$build" "$top/$build/web-test"
timeout --kill-after=10 60 node web/test/bvh.test.mjs "$build"
timeout --kill-after=10 120 node web/test/hand.test.mjs "$build" "$top/$build/web-test"
timeout --kill-after=10 120 node web/test/phone.test.mjs "$build" "$top/$build/web-test"
timeout --kill-after=10 180 node web/test/board.test.mjs "$build" "$top/$build/web-test"
echo "40-web: $(( $(date +%s) - t0 )) s"
