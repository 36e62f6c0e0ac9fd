# Two gloves, one bridge, one HID gadget on dummy_udc.0 (issue 14 item 3): an
# interface per hand as the host side's kernel enumerated it (the right hand's
# reports 1 and 2, the left's 3 and 4), hid-input's joystick for each hand,
# each hand's reports on its /dev/hidrawN decoded independently to that hand's
# poses, and `glovectl hid --hand` finding each hand's interface. About 10 s.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/bridge.sh

CHECKS="two-hands: the gadget enumerates an interface per hand (two hidraw nodes)
two-hands: the kernel's descriptors: reports 1 and 2 on one, 3 and 4 on the other
two-hands: hid-input makes a joystick for each hand
two-hands: each hand's hidraw reports decode to that hand's poses
two-hands: glovectl hid --hand reads each hand's interface"
skip_unless_built "$CHECKS" glovebridge glovectl || exit 0
VID=1D6B
PID=0104

bridge_start b2h "board vm-two-hands
description qemu guest: two synthetic gloves to one HID gadget on dummy_udc.0
source sim-synthetic hand=left rate_hz=75 noise_deg=0.5 period_s=2.0 seed=2
source sim-synthetic hand=right rate_hz=75 noise_deg=0.5 period_s=1.5 seed=1
sink json
sink hid-gadget udc=dummy_udc.0"

# Every hidraw node of the gadget, one per interface.
nodes() {
  local d
  for d in /sys/class/hidraw/hidraw*; do
    grep -q "^HID_ID=0003:0000$VID:0000$PID\$" "$d/device/uevent" 2>/dev/null && basename "$d"
  done
}
two_nodes() { [ "$(nodes | wc -l)" = 2 ]; }
if wait_for 20 two_nodes; then
  pass "two-hands: the gadget enumerates an interface per hand (two hidraw nodes: $(nodes | tr '\n' ' '))"
else
  fail "two-hands: the gadget enumerates an interface per hand: $(nodes | tr '\n' ' '); bridge: $(bridge_err b2h)"
  bridge_stop
  exit 0
fi

right="" left=""
for n in $(nodes); do
  desc=$(od -An -v -tx1 "/sys/class/hidraw/$n/device/report_descriptor" | tr -s ' \n' ' ')
  case $desc in
    *" 85 01 "*" 85 02 "*) right=$n ;;
    *" 85 03 "*" 85 04 "*) left=$n ;;
  esac
done
if [ -n "$right" ] && [ -n "$left" ]; then
  pass "two-hands: the kernel's descriptors: reports 1 and 2 on one, 3 and 4 on the other (right $right, left $left)"
else
  fail "two-hands: the kernel's descriptors: reports 1 and 2 on one, 3 and 4 on the other: right '$right' left '$left'"
fi

# hid-input: a joystick has ABS_X..ABS_RY (abs capability bits 0-4).
joysticks() {
  local n i c=0
  for n in $(nodes); do
    for i in /sys/class/hidraw/$n/device/input/input*; do
      [ -e "$i/capabilities/abs" ] || continue
      case $(cat "$i/capabilities/abs") in *1f) c=$((c + 1)) ;; esac
    done
  done
  echo $c
}
wait_for 10 test "$(joysticks)" -ge 2
names=$(for n in $(nodes); do for i in /sys/class/hidraw/$n/device/input/input*; do
  echo "$n: $(cat "$i/name") abs=$(cat "$i/capabilities/abs") key=$(cat "$i/capabilities/key")"
done; done | tr '\n' '|')
if [ "$(joysticks)" = 2 ]; then
  pass "two-hands: hid-input makes a joystick for each hand ($names)"
else
  fail "two-hands: hid-input makes a joystick for each hand: $(joysticks) ($names)"
fi

for hand in right left; do
  eval n=\$$hand
  [ -n "$n" ] && timeout 10 dd if=/dev/$n of=/tmp/b2h-$hand.bin bs=64 count=120 2>/dev/null
done
timeout 20 glovectl hid --hand right --count 40 --json >/tmp/b2h-ctl-right.jsonl 2>/tmp/b2h-ctl-right.err
rc_right=$?
timeout 20 glovectl hid --hand left --count 40 --json >/tmp/b2h-ctl-left.jsonl 2>/tmp/b2h-ctl-left.err
rc_left=$?
bridge_stop

ok=1
summary=""
for hand in right left; do
  id=1
  [ $hand = left ] && id=3
  grep "\"hand\":\"$hand\"" /tmp/b2h.jsonl | awk -v from=json -f /vmtests/poses.awk >/tmp/b2h-$hand.sent
  od -An -v -tu1 /tmp/b2h-$hand.bin 2>/dev/null | awk -v from=hid -v id=$id -f /vmtests/poses.awk >/tmp/b2h-$hand.recv 2>/tmp/b2h-$hand.err
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/b2h-$hand.sent /tmp/b2h-$hand.recv)
  set -- $res
  summary="$summary $hand: $res ($(cat /tmp/b2h-$hand.err));"
  if [ "$2" -lt 30 ] || [ "$4" != 0 ] || [ "$6" != 0 ]; then ok=0; fi
done
if [ $ok = 1 ]; then
  pass "two-hands: each hand's hidraw reports decode to that hand's poses ($summary)"
else
  fail "two-hands: each hand's hidraw reports decode to that hand's poses:$summary"
fi

ok=1
summary=""
for hand in right left; do
  # Only that hand's lines, and all of them.
  other=left
  [ $hand = left ] && other=right
  if grep -q "\"hand\":\"$other\"" /tmp/b2h-ctl-$hand.jsonl; then ok=0; fi
  awk -v from=json -f /vmtests/poses.awk /tmp/b2h-ctl-$hand.jsonl >/tmp/b2h-ctl-$hand.poses
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/b2h-$hand.sent /tmp/b2h-ctl-$hand.poses)
  set -- $res
  summary="$summary $hand: $res;"
  if [ "$2" -lt 20 ] || [ "$4" != 0 ] || [ "$6" != 0 ]; then ok=0; fi
done
if [ $rc_right = 0 ] && [ $rc_left = 0 ] && [ $ok = 1 ]; then
  pass "two-hands: glovectl hid --hand reads each hand's interface ($summary)"
else
  fail "two-hands: glovectl hid --hand reads each hand's interface: exit $rc_right/$rc_left,$summary $(cat /tmp/b2h-ctl-right.err /tmp/b2h-ctl-left.err | tr '\n' '|' | cut -c1-300)"
fi
