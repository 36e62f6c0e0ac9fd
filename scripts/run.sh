#!/usr/bin/env bash
# The main job from the README: installs what is needed, builds the release
# simulator build and runs the bridge. With a 5DT glove plugged in (USB vendor
# 0x5D70) it runs the rpi4 board, else the simulator with the compiled-in
# default model. Extra arguments go to glovebridge (e.g. --frames 300,
# --play FILE, --model FILE, --board FILE). With --view web (or a board with a
# `sink web` line) it first fetches the page's three.js (scripts/setup-web.sh
# --page-only; Debian's npm too where there is none), so nothing else is typed.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
# Only what the main job needs (scripts/deps/run.txt), and a build of its own
# without the tests and benchmarks, so no test framework has to be installed.
"$top/scripts/install-deps.sh" run
build=$top/build/run
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
  -DGLOVEBRIDGE_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target glovebridge

board=boards/sim.board
web=no
prev=""
for arg in "$@"; do
  [ "$arg" = "--board" ] && board=""
  { [ "$prev" = "--view" ] && [ "$arg" = web ]; } || [ "$arg" = "--view=web" ] && web=yes
  [ "$prev" = "--board" ] && grep -qs '^sink web' "$arg" && web=yes
  prev=$arg
done
# The web view's page needs three.js (npm, pinned by web/package-lock.json):
# fetched here, once, when asked for, so `run.sh --view web` needs nothing else.
[ $web = yes ] && "$top/scripts/setup-web.sh" --page-only
if [ -n "$board" ] && grep -qsi '^5d70$' /sys/bus/usb/devices/*/idVendor && [ -f boards/rpi4.board ]; then
  board=boards/rpi4.board
  echo "run: a 5DT glove is plugged in: using $board" >&2
fi
exec "$build/firmware/bridge/glovebridge" ${board:+--board "$board"} "$@"
