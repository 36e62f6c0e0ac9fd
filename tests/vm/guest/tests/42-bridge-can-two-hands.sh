# Two gloves, one bridge, one bus (issue 14 item 3): the right hand's frames at
# base 0x300, the left hand's at 0x310, both decoded with the project's DBC
# (GB_* and GBL_* messages) by the independent decoder and compared to that
# hand's JSON lines, and `glovectl can --hand` for each. About 8 s.
. /vmtests/lib.sh
. /vmtests/bridge.sh

CHECKS="can-two-hands: both hands' frames on vcan0 (0x300 and 0x310)
can-two-hands: DBC decode of each hand's frames equals that hand's poses
can-two-hands: glovectl can --hand decodes each hand"
skip_unless_built "$CHECKS" glovebridge glovectl || exit 0
DBC=$VMT_SRC/hal/outputs/can/glovebridge.dbc

ip link show vcan0 >/dev/null 2>&1 || ip link add dev vcan0 type vcan
ip link set vcan0 up
candump -L vcan0 >/tmp/c2h.log 2>&1 &
bg_track $!
wait_for 10 can_listening vcan0

bridge_start c2h "board vm-can-two-hands
description qemu guest: two synthetic gloves to vcan0
source sim-synthetic hand=left rate_hz=75 noise_deg=0.5 period_s=2.0 seed=2
source sim-synthetic hand=right rate_hz=75 noise_deg=0.5 period_s=1.5 seed=1
sink json
sink can iface=vcan0"

status() { grep -c " vcan0 $1#" /tmp/c2h.log; }
both_streaming() { [ "$(status 300)" -gt 100 ] && [ "$(status 310)" -gt 100 ]; }
if wait_for 20 both_streaming; then
  pass "can-two-hands: both hands' frames on vcan0 (0x300 and 0x310) ($(status 300) and $(status 310) poses)"
else
  fail "can-two-hands: both hands' frames on vcan0: $(status 300) and $(status 310) status frames; $(bridge_err c2h)"
fi

glovectl can --iface vcan0 --hand right --count 40 --json >/tmp/c2h-ctl-right.jsonl 2>/tmp/c2h-ctl-right.err &
r=$!
bg_track $r
glovectl can --iface vcan0 --hand left --count 40 --json >/tmp/c2h-ctl-left.jsonl 2>/tmp/c2h-ctl-left.err &
l=$!
bg_track $l
wait_gone 20 pid_alive $r
wait_gone 20 pid_alive $l
bridge_stop
sleep 0.2

awk -f /vmtests/dbc-decode.awk "$DBC" /tmp/c2h.log >/tmp/c2h.dec
ok=1 summary="" ctl_ok=1 ctl_summary=""
for hand in right left; do
  base=300
  [ $hand = left ] && base=310
  grep "\"hand\":\"$hand\"" /tmp/c2h.jsonl | awk -v from=json -f /vmtests/poses.awk >/tmp/c2h-$hand.sent
  awk -v from=dbc -v base=$base -f /vmtests/poses.awk /tmp/c2h.dec >/tmp/c2h-$hand.recv 2>/tmp/c2h-$hand.err
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/c2h-$hand.sent /tmp/c2h-$hand.recv)
  set -- $res
  summary="$summary $hand: $res $(cat /tmp/c2h-$hand.err);"
  if [ "$2" -lt 100 ] || [ "$4" != 0 ] || [ "$6" != 0 ]; then ok=0; fi
  other=left
  [ $hand = left ] && other=right
  grep -q "\"hand\":\"$other\"" /tmp/c2h-ctl-$hand.jsonl && ctl_ok=0
  awk -v from=json -f /vmtests/poses.awk /tmp/c2h-ctl-$hand.jsonl >/tmp/c2h-ctl-$hand.poses
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/c2h-$hand.sent /tmp/c2h-ctl-$hand.poses)
  set -- $res
  ctl_summary="$ctl_summary $hand: $res;"
  if [ "$2" -lt 30 ] || [ "$4" != 0 ] || [ "$6" != 0 ]; then ctl_ok=0; fi
done
if [ $ok = 1 ]; then
  pass "can-two-hands: DBC decode of each hand's frames equals that hand's poses ($summary)"
else
  fail "can-two-hands: DBC decode of each hand's frames equals that hand's poses:$summary"
fi
if [ $ctl_ok = 1 ]; then
  pass "can-two-hands: glovectl can --hand decodes each hand ($ctl_summary)"
else
  fail "can-two-hands: glovectl can --hand decodes each hand:$ctl_summary $(cat /tmp/c2h-ctl-right.err /tmp/c2h-ctl-left.err | tr '\n' '|' | cut -c1-300)"
fi
