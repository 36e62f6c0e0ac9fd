#!/usr/bin/env bash
# CI stage: the web view under abuse (issue 27, must-hold 1). A simulated
# glove at 75 Hz runs with the HID and CAN file stand-ins and `sink web` on
# 127.0.0.1 (a free port); tests/web/attack.py (Python 3, standard library,
# one poll() loop) attacks it, each attack bounded in count and time: one
# request of 100 MB of header lines, one 100 MB body, 500 idle connections
# (from one address, then from 50), 50 slow tricklers, 20 event-stream viewers
# that never read. Throughout, the bridge's resident memory may grow by at most
# 8 MB and must come back within 1 MB; a new viewer (another address) gets a
# frame within 2 s during each attack. Then the bridge stops and every pose it
# made must be in the HID and CAN outputs, in sequence, none missing.
# TIME BOUND: 240 s for the attacks (timeout), 30 s for the bridge to start
# and 30 s to stop; measured 75 s for the attacks on the 2-core machine with
# four other builds running (the attacks' own durations are fixed: 8 to 25 s).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
build=build/sim-release
"$top/scripts/install-deps.sh" base web >/dev/null
"$top/scripts/setup-web.sh" >/dev/null
cmake --preset sim-release >/dev/null
cmake --build "$build" -j "$(nproc)" --target glovebridge glovectl
t0=$(date +%s)
out=$top/$build/web-abuse
rm -rf "$out"
mkdir -p "$out"
cat > "$out/attacked.board" <<BOARD
board attacked
description the simulator with the HID and CAN stand-ins and the web view, for 41-web-abuse
source sim-synthetic rate_hz=75 noise_deg=0.5 cycle=model period_s=3.0
sink hid-file path=$out/hid.bin
sink can-log path=$out/can.log iface=vcan0
sink web listen=127.0.0.1:0
BOARD
"$build/firmware/bridge/glovebridge" --board "$out/attacked.board" --stats \
  >/dev/null 2>"$out/bridge.err" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT
port=""
for _ in $(seq 300); do  # 30 s for the bridge to say where it listens
  port=$(sed -n 's|.*web view on http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$out/bridge.err" | head -1)
  [ -n "$port" ] && break
  kill -0 "$pid" 2>/dev/null || { cat "$out/bridge.err" >&2; exit 1; }
  sleep 0.1
done
[ -n "$port" ] || { echo "41-web-abuse: the bridge never said its address" >&2; exit 1; }
status=0
timeout --kill-after=10 240 python3 tests/web/attack.py --port "$port" --pid "$pid" \
  --only header body idle idle-spread trickle stalled | tee "$out/attack.log" || status=1
kill -TERM "$pid"
for _ in $(seq 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
wait "$pid" || true
trap - EXIT
cat "$out/bridge.err" | grep -E '^(source|sink|pipeline)' || true
# Every pose made is in both outputs, numbered 0..N-1 without a gap.
poses=$(sed -n 's/^pipeline: poses \([0-9]*\),.*/\1/p' "$out/bridge.err")
frames=$(sed -n 's/^source: frames \([0-9]*\),.*/\1/p' "$out/bridge.err")
count() {  # decoded poses: their number, and those not one after the one before
  python3 -c '
import json, sys
s = [json.loads(l)["seq"] for l in sys.stdin if l.strip()]
print(len(s), sum(1 for i, x in enumerate(s) if x != i))'
}
read -r hid hid_bad < <("$build/host_tools/glovectl/glovectl" hid --file "$out/hid.bin" --json 2>/dev/null | count)
read -r can can_bad < <("$build/host_tools/glovectl/glovectl" can --json < "$out/can.log" 2>/dev/null | count)
echo "41-web-abuse: source frames $frames, poses $poses, HID reports $hid ($hid_bad out of sequence), CAN poses $can ($can_bad out of sequence)"
if [ -z "$poses" ] || [ "$poses" != "$frames" ] || [ "$hid" != "$poses" ] || [ "$can" != "$poses" ] ||
  [ "$hid_bad" != 0 ] || [ "$can_bad" != 0 ]; then
  echo "41-web-abuse: FAIL: a frame was lost on the way to HID or CAN" >&2
  status=1
fi
grep -q 'dropped 0, errors 0' <(grep '^sink hid' "$out/bridge.err") || status=1
grep -q 'dropped 0, errors 0' <(grep '^sink can' "$out/bridge.err") || status=1
echo "41-web-abuse: $(($(date +%s) - t0)) s"
exit $status
