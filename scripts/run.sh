#!/usr/bin/env bash
# The main job from the README: installs what is needed, builds the release
# simulator build and runs the bridge. With a 5DT glove plugged in (USB vendor
# 0x5D70) it runs the rpi4 board, else the simulator with the compiled-in
# default model. Extra arguments go to glovebridge (e.g. --frames 300,
# --play FILE, --model FILE, --board FILE).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
"$top/scripts/install-deps.sh"
cmake --preset sim-release >/dev/null
cmake --build --preset sim-release -j "$(nproc)" --target glovebridge

board=boards/sim.board
for arg in "$@"; do [ "$arg" = "--board" ] && board=""; done
if [ -n "$board" ] && grep -qsi '^5d70$' /sys/bus/usb/devices/*/idVendor && [ -f boards/rpi4.board ]; then
  board=boards/rpi4.board
  echo "run: a 5DT glove is plugged in: using $board" >&2
fi
exec "$top/build/sim-release/firmware/bridge/glovebridge" ${board:+--board "$board"} "$@"
