#!/usr/bin/env bash
# glovebridge-probe as a shell script drives it (this is what the qemu stage
# does with real hardware): exit codes and JSON lines.
set -euo pipefail
probe=$1 sim_glove=$2 sim_reports=$3 boards=$4
tmp=$(mktemp -d)
glove_pid=""
cleanup() { [ -n "$glove_pid" ] && kill "$glove_pid" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. Every board file checks out (exit 0), and a bad one is refused (exit 1)
#    with file:line and the reason.
"$probe" check "$boards"/*.board > "$tmp/check.json" || fail "check boards: $(cat "$tmp/check.json")"
grep -q '"inputs":true' "$tmp/check.json" || fail "no input entries seen"
printf 'board bad\nsource 5dt-serial model=dg9 device=/dev/ttyS0\n' > "$tmp/bad.board"
set +e
"$probe" check "$tmp/bad.board" > "$tmp/bad.json"; rc=$?
set -e
[ $rc -eq 1 ] || fail "bad board: exit $rc"
grep -q "bad.board:2: source 5dt-serial: model=dg9 is not one of" "$tmp/bad.json" || fail "bad board message: $(cat "$tmp/bad.json")"

# 2. Capture from a simulated wired DG5 on a PTY: 20 frames, exit 0.
"$sim_glove" --model dg5 --link "$tmp/tty" --rate 150 > "$tmp/glove.json" &
glove_pid=$!
for _ in $(seq 50); do [ -e "$tmp/tty" ] && break; sleep 0.1; done
[ -e "$tmp/tty" ] || fail "emulator did not come up"
"$probe" capture --source "5dt-serial model=dg5 device=$tmp/tty" --count 20 --idle-ms 5000 > "$tmp/cap.json" \
  || fail "capture exit $?: $(cat "$tmp/cap.json")"
[ "$(grep -c '"event":"frame"' "$tmp/cap.json")" -eq 20 ] || fail "frame count: $(cat "$tmp/cap.json")"
tail -1 "$tmp/cap.json" | grep -q '"event":"end","reason":"count","frames":20,' || fail "end line: $(tail -1 "$tmp/cap.json")"

# 3. Kill the glove mid-capture: a "lost" line, then exit 2 when idle.
kill "$glove_pid"; wait "$glove_pid" 2>/dev/null || true; glove_pid=""
set +e
"$probe" capture --source "5dt-serial model=dg5 device=$tmp/tty" --count 0 --idle-ms 800 > "$tmp/idle.json"; rc=$?
set -e
[ $rc -eq 2 ] || fail "idle capture: exit $rc: $(cat "$tmp/idle.json")"
tail -1 "$tmp/idle.json" | grep -q '"reason":"idle"' || fail "idle end line"

# 4. A report recording with bad reports: frames and the malformed count.
"$sim_reports" --out "$tmp/r.reports" --count 50 --bad-every 10
"$probe" capture --source "5dt-usb-replay file=$tmp/r.reports realtime=no" --count 0 --stats-only > "$tmp/rep.json" \
  || fail "replay exit $?"
tail -1 "$tmp/rep.json" | grep -q '"reason":"ended","frames":45,"malformed":5,' || fail "replay stats: $(tail -1 "$tmp/rep.json")"

# 5. Without GPIO hardware the button command fails cleanly (exit 4, JSON error).
set +e
"$probe" button --gpio "button chip=gpiochip-none line=3" --timeout-ms 100 > "$tmp/btn.json"; rc=$?
set -e
[ $rc -eq 4 ] || fail "button without chip: exit $rc"
grep -q '"event":"error".*gpiochip-none' "$tmp/btn.json" || fail "button error: $(cat "$tmp/btn.json")"
echo "probe CLI: all checks passed"
