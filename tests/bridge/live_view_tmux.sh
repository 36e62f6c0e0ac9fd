#!/usr/bin/env bash
# The live view in a real terminal: the bridge on the simulator boards inside
# tmux (scripts/deps/base.txt), at 80x24, 120x40 and 200x50 and resized while
# it runs (larger, smaller, below 60x20 and back), one and two hands, and with
# TERM=dumb. After each step the pane (tmux capture-pane) must hold exactly one
# header, every line of the view once (each finger's joints, the status,
# gesture and mix of every hand, each key motion once a hand) and nothing
# else: no line of an earlier frame or size. Below 60x20, and on a terminal
# that cannot move the cursor, exactly one compact line.
#
# No sleep stands in for an event: each check waits until the header's frame
# number is past the one seen once the pane's terminal had its new size (stty
# reads it back, so the bridge has had its SIGWINCH), polling the pane
# (a 0.1 s pause between polls only spaces them), at most 60 s a wait. Bound:
# ctest's TIMEOUT 300 s (tests/bridge/CMakeLists.txt); measured 8.5 s.
# Usage: live_view_tmux.sh GLOVEBRIDGE BOARDS_DIR WORK_DIR
set -euo pipefail
bridge=$1
boards=$2
work=$3
command -v tmux >/dev/null || { echo "live_view_tmux: tmux is not installed (scripts/deps/base.txt)" >&2; exit 1; }
mkdir -p "$work"
: >"$work/stderr" # the bridges' stderr: checked for sanitizer reports at the end
sock=""
t() { tmux -L "$sock" -f /dev/null "$@"; }
trap '[ -z "$sock" ] || t kill-server 2>/dev/null || true' EXIT

fail() {
  echo "live_view_tmux: $*" >&2
  echo "--- the pane ($(t display -p -t "$sess" '#{pane_width}x#{pane_height}' 2>/dev/null)):" >&2
  t capture-pane -p -t "$sess" >&2 || true
  exit 1
}

capture() { t capture-pane -p -t "$sess"; }
# The header's frame number (full view "NAME   frame N", compact "NAME frame N").
frame_of() { sed -n 's/^glovebridge [^ ]* *frame \([0-9][0-9]*\).*/\1/p' | head -n 1; }

# wait_for CONDITION_FUNCTION DESCRIPTION: polls until it holds, 60 s at most.
wait_for() {
  local deadline=$((SECONDS + 60))
  until "$1"; do
    ((SECONDS < deadline)) || fail "waited 60 s for $2"
    sleep 0.1
  done
}

want_w=0 want_h=0 seen=0
# The size the kernel has for the pane's terminal (what TIOCGWINSZ tells the
# bridge, set with the SIGWINCH), not only tmux's own idea of it, which comes first.
pane_has_size() {
  [ "$(t display -p -t "$sess" '#{pane_width}x#{pane_height}')" = "${want_w}x${want_h}" ] &&
    [ "$(stty -F "$(t display -p -t "$sess" '#{pane_tty}')" size)" = "$want_h $want_w" ]
}
frame_advanced() {
  local n
  n=$(capture | frame_of)
  [ -n "$n" ] && [ "$n" -gt "$seen" ]
}

# size W H: the terminal becomes W x H (tmux sends the bridge SIGWINCH), then
# a frame drawn after that is on the screen.
size() {
  want_w=$1 want_h=$2
  t resize-window -t "$sess" -x "$1" -y "$2"
  wait_for pane_has_size "the pane to become $1x$2"
  seen=$(capture | frame_of)
  seen=${seen:-0}
  wait_for frame_advanced "a frame after frame $seen at $1x$2"
}

# start BOARD [ENV...]: the bridge on BOARD at 80x24, on a tmux server of its
# own (Debian 12's tmux 3.3a exits when a second session is made while
# window-size is manual, which resize-window needs).
sess=view runs=0
start() {
  local board=$1
  shift
  [ -z "$sock" ] || t kill-server
  runs=$((runs + 1))
  sock="glovebridge-view-$$-$runs"
  t new-session -d -s "$sess" -x 80 -y 24 \
    "env $* '$bridge' --board '$boards/$board' 2>>'$work/stderr'; echo EXITED \$?; sleep 600"
  t set-option -g window-size manual
  want_w=80 want_h=24 seen=0
  wait_for frame_advanced "the first frame of $board"
  seen=$(capture | frame_of)
  wait_for frame_advanced "a second frame of $board"
}

keys=(grip harness pinch scissors)  # the shipped model's key motions
fingers=("thumb  cmc" "index  mcp" "middle mcp" "ring   mcp" "little mcp")

# count TEXT: occurrences of TEXT (an extended regex) in the pane.
count() { capture | grep -oE -- "$1" | wc -l; }

# check_full HANDS BOARD_NAME: exactly one view, complete, of HANDS hands.
check_full() {
  local hands=$1 name=$2 pane lines=0 line k f
  pane=$(capture)
  [ "$(grep -cE "^glovebridge $name   frame [0-9]+" <<<"$pane")" -eq 1 ] || fail "not exactly one header"
  [ "$(count 'hand: ')" -eq "$hands" ] || fail "not $hands status lines"
  [ "$(count 'gesture [-0-9]+  grab (yes|no)  pinch (yes|no)  trigger (yes|no)')" -eq "$hands" ] ||
    fail "not $hands gesture lines"
  for f in "${fingers[@]}"; do
    [ "$(count "$f +-?[0-9]+\.[0-9] [#.]+ ")" -eq "$hands" ] || fail "'$f' is not shown $hands times"
  done
  for k in "${keys[@]}"; do
    [ "$(count "[> ] $k +[0-9]+%")" -eq "$hands" ] || fail "key motion $k is not shown $hands times"
  done
  # Nothing else: every line that is not blank is one of the view's.
  while IFS= read -r line; do
    [ -z "${line// /}" ] && continue
    lines=$((lines + 1))
    grep -qE "^glovebridge $name   frame |^(right|left) hand: |^gesture |^(thumb|index|middle|ring|little) |^[> ] [a-z]+ +[0-9]+%" <<<"$line" ||
      fail "a line that is not the view's: '$line'"
  done <<<"$pane"
  echo "ok: ${want_w}x${want_h}, $hands hand(s), $lines lines"
}

# check_compact BOARD_NAME: one line, the compact one.
check_compact() {
  local name=$1 pane
  pane=$(capture)
  [ "$(grep -cvE '^ *$' <<<"$pane")" -eq 1 ] || fail "more than the compact line"
  grep -qE "^glovebridge $name frame [0-9]+ \| R " <<<"$pane" || fail "no compact line"
  echo "ok: ${want_w}x${want_h}, compact"
}

start sim.board
check_full 1 sim
size 120 40
check_full 1 sim
size 200 50
check_full 1 sim
size 80 24 # smaller again: nothing of the wider frames stays
check_full 1 sim
size 50 15
check_compact sim
size 60 20
check_full 1 sim

start sim-two-hands.board
check_full 2 sim-two-hands
size 200 50
check_full 2 sim-two-hands
[ "$(count ' \| left hand: ')" -eq 1 ] || fail "200 columns: the hands are not side by side"
size 120 40
check_full 2 sim-two-hands
[ "$(count '^left hand: ')" -eq 1 ] || fail "120 columns: the hands are not one above the other"
size 60 20
check_full 2 sim-two-hands

start sim.board TERM=dumb
check_compact sim
size 120 40
check_compact sim

if grep -q EXITED <(capture); then fail "the bridge exited"; fi
if grep -qE 'runtime error|Sanitizer' "$work/stderr"; then
  grep -E -A5 'runtime error|Sanitizer' "$work/stderr" >&2
  fail "a sanitizer report on the bridge's stderr"
fi
echo "live_view_tmux: all checks hold"
