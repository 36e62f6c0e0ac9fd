# The HID joystick part as a game reads it: glovebridge-emit's hid-gadget on
# dummy_udc.0, the host side's hid-input + evdev in the same kernel. Checks the
# kernel's absinfo (0..4095, the flat of 255 docs/HID.md warns about), that
# `glovectl joystick --raw` sets flat and fuzz to 0 (EVIOCSABS), and that every
# report read from /dev/input/eventN carries the curls and gesture buttons of a
# pose that was sent. About 8 s.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/bridge.sh

CHECKS="joystick: an event node with the five curl axes
joystick: the kernel gives the axes 0..4095 with flat 255
joystick: glovectl joystick --raw sets flat and fuzz to 0
joystick: evdev axes and buttons equal the poses sent"
skip_unless_built "$CHECKS" glovebridge-emit glovectl || exit 0
VID=1D6B
PID=0104

glovebridge-emit --sink "hid-gadget udc=dummy_udc.0" --count 800 --rate 100 --json >/tmp/ejoy.jsonl 2>/tmp/ejoy.err &
emit=$!
bg_track $emit
if ! wait_for 15 hidraw_present $VID $PID; then
  fail "joystick: an event node with the five curl axes: no hidraw for $VID:$PID; $(tr '\n' '|' </tmp/ejoy.err)"
  exit 0
fi
raw=$(hidraw_for $VID $PID)
# hid-input makes one input device per application; the joystick's has ABS_X..ABS_RY
# (capability bits 0-4), the vendor one only ABS_MISC.
joy_event() {
  local ev caps
  for ev in /sys/class/hidraw/$(basename "$raw")/device/input/input*/event*; do
    [ -e "$ev" ] || continue
    caps=$(cat "$(dirname "$ev")/capabilities/abs")
    case $caps in *1f) echo "/dev/input/$(basename "$ev")"; return 0 ;; esac
  done
  return 1
}
if wait_for 10 joy_event >/dev/null && ev=$(joy_event) && wait_for 5 test -c "$ev"; then
  pass "joystick: an event node with the five curl axes ($ev)"
else
  # What the kernel made instead: every input device of the gadget's HID device,
  # its name, its abs capability bits and its children.
  what=$(for i in /sys/class/hidraw/$(basename "$raw")/device/input/input*; do
    echo "$(basename "$i") name=$(cat "$i/name" 2>/dev/null) abs=$(cat "$i/capabilities/abs" 2>/dev/null) key=$(cat "$i/capabilities/key" 2>/dev/null) children=$(ls "$i" | tr '\n' ,)"
  done | tr '\n' '|')
  fail "joystick: an event node with the five curl axes: none under $raw: $what /dev/input: $(ls /dev/input 2>&1 | tr '\n' ' ')"
  exit 0
fi

timeout 20 glovectl joystick --device "$ev" --raw --count 300 --timeout-ms 10000 >/tmp/ejoy.recv 2>/tmp/ejoy.info
rc=$?
if grep -q '^axis 1: 0..4095 fuzz [0-9]* flat 255' /tmp/ejoy.info; then
  pass "joystick: the kernel gives the axes 0..4095 with flat 255"
else
  fail "joystick: the kernel gives the axes 0..4095 with flat 255: $(tr '\n' '|' </tmp/ejoy.info)"
fi
if [ "$(grep -c -- '-> fuzz 0 flat 0' /tmp/ejoy.info)" = 5 ]; then
  pass "joystick: glovectl joystick --raw sets flat and fuzz to 0"
else
  fail "joystick: glovectl joystick --raw sets flat and fuzz to 0: $(tr '\n' '|' </tmp/ejoy.info)"
fi
wait_gone 20 pid_alive $emit
res=$(awk -f /vmtests/joystick.awk /tmp/ejoy.jsonl /tmp/ejoy.recv 2>/tmp/ejoy.cmp)
set -- $res
if [ $rc = 0 ] && [ "$2" -ge 200 ] && [ "$4" = 0 ] && [ "$6" -ge 3 ]; then
  pass "joystick: evdev axes and buttons equal the poses sent ($res)"
else
  fail "joystick: evdev axes and buttons equal the poses sent: exit $rc, $res; $(head -c 300 /tmp/ejoy.cmp); $(grep '^state at start' /tmp/ejoy.info); first read: $(head -2 /tmp/ejoy.recv | tr '\n' ' ')"
fi
