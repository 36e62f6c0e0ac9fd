#!/bin/sh
# The VM and image tests' OpenGloves matcher (tests/vm/guest/opengloves.awk) on
# what the real bridge sends: `sink json` and `sink opengloves seq=yes` on a
# PTY, read here as the guest reads the gadget's /dev/ttyACM0 (raw, a Z request
# written on the same port). Then the same lines, each damaged once, must not
# match, so a matcher that passes anything shows here and not only in the
# guest. Runs under mawk (the image's awk) and busybox awk where present.
# usage: opengloves_matcher.sh GLOVEBRIDGE WORKDIR
set -eu
bridge=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
matcher=$here/../vm/guest/opengloves.awk
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat >og.board <<EOB
board og
description the image test's board, its OpenGloves port a PTY
source sim-synthetic rate_hz=75 noise_deg=0.5 cycle=model period_s=3.0
sink json
sink opengloves pty=yes link=$work/og.link seq=yes pace=no
EOB
"$bridge" --board og.board --view json --frames 300 >sent.jsonl 2>bridge.err &
pid=$!
# The link appears once the sink is up; bounded by polls, not by time.
n=0
until [ -e og.link ]; do
  n=$((n + 1))
  if [ $n -gt 600 ] || ! kill -0 $pid 2>/dev/null; then
    echo "FAIL: no PTY link from the bridge: $(cat bridge.err)"
    exit 1
  fi
  sleep 0.05
done
exec 3<>og.link
stty raw -echo <&3
# cat ends when the bridge exits and closes the PTY's master (EIO).
cat <&3 >got.txt 2>/dev/null &
reader=$!
printf 'Z\n' >&3
wait $pid
wait $reader || true
exec 3>&-

fails=0
for awk in mawk "busybox awk"; do
  command -v ${awk%% *} >/dev/null || { echo "skipped: $awk missing"; continue; }
  run() { $awk -f "$matcher" sent.jsonl "$1" 2>/dev/null; }
  expect() {  # FILE FIELD VALUE WHAT
    got=$(run "$1")
    set -- "$got" "$2" "$3" "$4"
    val=$(echo "$1" | tr ' ' '\n' | sed -n "/^$2\$/{n;p;}")
    if [ "$val" = "$3" ]; then echo "ok ($awk): $4 ($1)"; else
      echo "FAIL ($awk): $4: want $2 $3, got '$1'"
      fails=$((fails + 1))
    fi
  }
  got=$(run got.txt)
  set -- $got
  if [ "$2" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ] && [ "${8}" -le 1 ] && [ "${10}" -ge 1 ]; then
    echo "ok ($awk): the bridge's lines match its JSON poses ($got)"
  else
    echo "FAIL ($awk): the bridge's lines against its JSON poses: $got"
    fails=$((fails + 1))
  fi
  # One damage each, on the 20th pose line (whole lines only: none starts with '(').
  grep -n '^A' got.txt | sed -n '20p' | cut -d: -f1 >line.no
  k=$(cat line.no)
  sed "${k}s/B\([0-9]*\)(BAA)/B9\1(BAA)/" got.txt >bad-finger.txt
  expect bad-finger.txt mismatched 1 "a finger's curl changed is a mismatch"
  sed "${k}s/(CAC)\([0-9]*\)/(CAC)4095\1/" got.txt >bad-joint.txt
  expect bad-joint.txt mismatched 1 "a joint curl changed is a mismatch"
  sed "${k}s/(SEQ)[0-9]*//" got.txt >no-seq.txt
  expect no-seq.txt torn 1 "a line without its seq is torn"
  sed "${k}s/(SEQ)/(SEQ)7777/" got.txt >bad-seq.txt
  expect bad-seq.txt unknown 1 "a seq never sent is unknown"
  sed "${k}s/E[0-9]*(EAA)/(EAA)/" got.txt >no-e.txt
  expect no-e.txt torn 1 "a line without a finger is torn"
  # Pinch (M) added, or taken away where the line had it.
  sed "${k}s/(SEQ)/M(SEQ)/" got.txt | sed "${k}s/MM(SEQ)/(SEQ)/" >bad-button.txt
  expect bad-button.txt mismatched 1 "a pinch button added or taken away is a mismatch"
  grep -v '^(ZV)' got.txt >no-info.txt
  expect no-info.txt info 0 "no info reply is counted as none"
done
[ $fails = 0 ]
