#!/bin/sh
# The VM joystick test's matcher (tests/vm/guest/joystick.awk) on reads made
# here from the emitter's real pose sequence, so a matcher that is wrong shows
# on the host and not only as a flaky check in the guest. Runs the matcher
# under busybox awk, as the guest does.
# usage: joystick_matcher.sh EMIT WORKDIR
set -eu
emit=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
matcher=$here/../vm/guest/joystick.awk
awk="busybox awk"
mkdir -p "$work"
cd "$work"
"$emit" --sink "hid-file path=$work/joy.bin" --count 800 --rate 100000 --linger-ms 0 --json > sent.jsonl

# What evdev would give for sent poses FIRST..LAST (0-based), each once, with
# pose DUP read twice (the double SYN_REPORT) and pose BAD's buttons replaced.
reads() {
  $awk -v first="$1" -v last="$2" -v dup="$3" -v bad="$4" '
    function num(s, key,   i) { i = index(s, "\"" key "\":"); return substr(s, i + length(key) + 3) + 0 }
    {
      i = NR - 1
      if (i < first || i > last) next
      r = substr($0, index($0, "\"curl\":[") + 8); r = substr(r, 1, index(r, "]") - 1)
      split(r, c, ",")
      b = or(or(num($0, "buttons"), lshift(num($0, "fingers_closed"), 3)), lshift(num($0, "fingers_open"), 8))
      if (i == bad) b = xor(b, 4)
      line = sprintf("{\"source\":\"evdev\",\"axes\":[%d,%d,%d,%d,%d],\"buttons\":%d}",
                     int(c[1] * 4095 + 0.5), int(c[2] * 4095 + 0.5), int(c[3] * 4095 + 0.5),
                     int(c[4] * 4095 + 0.5), int(c[5] * 4095 + 0.5), b)
      print line
      if (i == dup) print line
    }' sent.jsonl
}
check() {
  got=$($awk -f "$matcher" sent.jsonl got.jsonl 2>/dev/null)
  if [ "$got" != "$1" ]; then
    echo "FAIL: $2: got '$got', want '$1'"
    exit 1
  fi
  echo "ok: $2 ($got)"
}

# The CI failure of 2026-12-23: the read began at pose 73, whose frame came
# twice; pose 450 equals pose 73 within a count, so the old matcher jumped there.
reads 73 371 73 -1 > got.jsonl
check "matched 300 unmatched 0 distinct_buttons 26 first_frame_partial 0 repeated 1" \
  "a repeated first frame is the same pose"
# A repeat in the middle is the same pose too.
reads 0 299 150 -1 > got.jsonl
check "matched 301 unmatched 0 distinct_buttons 25 first_frame_partial 0 repeated 1" \
  "a repeated frame mid-stream is the same pose"
# The matcher must still catch an invented pose (one button flipped).
reads 0 299 -1 120 > got.jsonl
check "matched 299 unmatched 1 distinct_buttons 25 first_frame_partial 0 repeated 0" \
  "a pose with a wrong button is unmatched"
# And a report that repeats an unmatched one is unmatched again.
reads 0 299 120 120 > got.jsonl
check "matched 299 unmatched 2 distinct_buttons 25 first_frame_partial 0 repeated 0" \
  "a repeat of an unmatched report is unmatched"
