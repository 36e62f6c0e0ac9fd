# glovebridge-gadget up --board (as glovebridge-gadget.service runs it, as
# root, before the bridge): a board with `sink hid-gadget manage=no` and `sink
# opengloves device=/dev/ttyGS0` gets one gadget on dummy_udc.1 with a HID
# function and an ACM serial port; the host side of the same kernel enumerates
# both (hidraw, and cdc_acm's /dev/ttyACMN); the bridge, unprivileged in the
# image, writes /dev/hidgN and /dev/ttyGS0, and the OpenGloves lines read on
# /dev/ttyACMN (raw, a Z request written there as the SteamVR driver does)
# equal its JSON poses (opengloves.awk, by seq); an unprivileged bridge with the
# board's `sink hid-gadget udc=` (manage=yes) uses the gadget root made; `down`
# removes it. Two bridge runs of several seconds each at the glove's 75 Hz, and reads
# bounded at 10 s: more than the default 90 s on a loaded machine.
# vmtest-timeout: 150
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/bridge.sh

CHECKS="gadget-acm: up --board names /dev/hidgN and /dev/ttyGS0
gadget-acm: host side enumerates hidraw and ttyACM (class ef/02/01, IAD)
gadget-acm: OpenGloves lines on ttyACM equal the bridge's JSON poses
gadget-acm: Z on ttyACM is answered with the info line
gadget-acm: hidraw reports equal the bridge's JSON poses
gadget-acm: an unprivileged bridge's sink hid-gadget (manage=yes) uses the root-made gadget and leaves it
gadget-acm: down removes the gadget and both host-side nodes"
skip_unless_built "$CHECKS" glovebridge-gadget glovebridge || exit 0
VID=1D6B
PID=0104

cat >/tmp/gacm.board <<'EOB'
board vm-acm
description qemu guest: synthetic hand to a HID gadget and OpenGloves on its serial port
source sim-synthetic rate_hz=75 noise_deg=0.5 period_s=2.0
sink json
sink hid-gadget manage=no
sink opengloves device=/dev/ttyGS0 seq=yes pace=no
EOB
nodes=$(glovebridge-gadget up --udc dummy_udc.1 --board /tmp/gacm.board 2>/tmp/gacm.up.err | tr '\n' ' ')
case $nodes in
  "/dev/hidg"[0-9]*" /dev/ttyGS0 ") pass "gadget-acm: up --board names /dev/hidgN and /dev/ttyGS0 ($nodes)" ;;
  *) fail "gadget-acm: up --board names /dev/hidgN and /dev/ttyGS0: '$nodes' $(tr '\n' '|' </tmp/gacm.up.err)" ;;
esac
hidg=${nodes%% *}
# As in the image: the bridge starts as soon as the gadget is up, before the
# host side has enumerated it, and writes with nobody reading for a while.
bridge_start gacm "$(sed "s|sink hid-gadget manage=no|sink hid-gadget manage=no device=$hidg|" /tmp/gacm.board)"

if wait_for 15 hidraw_present $VID $PID && wait_for 15 acm_present $VID $PID; then
  raw=$(hidraw_for $VID $PID) acm=$(acm_for $VID $PID)
  dev=/sys/class/tty/${acm#/dev/}/device/..
  cls="$(cat $dev/bDeviceClass)/$(cat $dev/bDeviceSubClass)/$(cat $dev/bDeviceProtocol)"
  if [ "$cls" = ef/02/01 ]; then
    pass "gadget-acm: host side enumerates hidraw and ttyACM (class ef/02/01, IAD): $raw, $acm"
  else
    fail "gadget-acm: host side enumerates hidraw and ttyACM: $raw, $acm, but device class $cls"
  fi
else
  fail "gadget-acm: host side enumerates hidraw and ttyACM: hidraw '$(hidraw_for $VID $PID)', $(ls /sys/class/tty | grep ACM | tr '\n' ' ')"
  bridge_stop
  glovebridge-gadget down --board /tmp/gacm.board
  exit 0
fi

wait_for 20 more_than /tmp/gacm.jsonl 300
# Opened in a subshell (not a session leader), so the port never becomes a
# controlling terminal (tests/image/guest/opengloves.sh says why that matters).
(
  stty raw -echo 115200 <&3
  # Until stty, the port echoed what it received back to the board (a new
  # tty's default), so the bridge holds the end of an echoed line with no
  # newline yet; the leading newline ends it, so that Z is a line of its own.
  printf '\nZ\n' >&3
  timeout 10 head -n 300 <&3 >/tmp/gacm.lines 2>/dev/null
) 3<>"$acm" &
reader=$!
timeout 10 dd if="$raw" of=/tmp/gacm.bin bs=64 count=120 2>/dev/null
wait $reader
sleep 0.5
bridge_stop
res=$(awk -f /vmtests/opengloves.awk /tmp/gacm.jsonl /tmp/gacm.lines 2>/tmp/gacm.awk.err)
set -- $res
# One torn line at most: the first, when the read began inside a line.
if [ "${2:-0}" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ] && [ "${8:-9}" -le 1 ]; then
  pass "gadget-acm: OpenGloves lines on ttyACM equal the bridge's JSON poses ($res)"
else
  fail "gadget-acm: OpenGloves lines on ttyACM equal the bridge's JSON poses: $res; $(cat /tmp/gacm.awk.err); $(bridge_err gacm)"
fi
if [ "${10:-0}" -ge 1 ]; then
  pass "gadget-acm: Z on ttyACM is answered with the info line ($(grep -m1 '^(ZV)' /tmp/gacm.lines))"
else
  fail "gadget-acm: Z on ttyACM is answered with the info line: none in $(wc -l </tmp/gacm.lines) lines; $(grep opengloves /tmp/gacm.err)"
fi
awk -v from=json -f /vmtests/poses.awk /tmp/gacm.jsonl >/tmp/gacm.sent
od -An -v -tu1 /tmp/gacm.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/gacm.recv 2>/dev/null
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/gacm.sent /tmp/gacm.recv)
set -- $res
if [ "${2:-0}" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
  pass "gadget-acm: hidraw reports equal the bridge's JSON poses ($res)"
else
  fail "gadget-acm: hidraw reports equal the bridge's JSON poses: $res"
fi

# The bridge as its own user, as in the image and the package's unit, with the
# board's `sink hid-gadget udc=...` (manage=yes, as boards/rpi4.board says): it
# may not change the gadget root made, so it uses it, and leaves it at exit.
# (udev gives the nodes to the bridge's groups on a board; here chmod does.)
echo 'gbuser:x:1000:1000::/tmp:/bin/sh' >>/etc/passwd
echo 'gbuser:x:1000:' >>/etc/group
chmod 0666 "$hidg" /dev/ttyGS0
mkdir -p /tmp/gbuser && chown 1000:1000 /tmp/gbuser
printf 'board vm-user\ndescription the bridge unprivileged on the root-made gadget\nsource sim-synthetic rate_hz=75 period_s=2.0\nsink json\nsink hid-gadget udc=dummy_udc.1\n' >/tmp/gbuser/b.board
su gbuser -c "cd /tmp/gbuser && $(command -v glovebridge) --board b.board --frames 400 --stats >b.jsonl 2>b.err" &
user_bridge=$!
bg_track $user_bridge
timeout 10 dd if="$raw" of=/tmp/guser.bin bs=64 count=60 2>/dev/null
wait $user_bridge
urc=$?
awk -v from=json -f /vmtests/poses.awk /tmp/gbuser/b.jsonl >/tmp/guser.sent
od -An -v -tu1 /tmp/guser.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/guser.recv 2>/dev/null
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/guser.sent /tmp/guser.recv)
set -- $res
if [ $urc = 0 ] && [ "${2:-0}" -ge 30 ] && [ "$4" = 0 ] && [ "$6" = 0 ] && [ -d $GADGETS/glovebridge ] &&
  grep -q "gadget on dummy_udc.1" /tmp/gbuser/b.err; then
  pass "gadget-acm: an unprivileged bridge's sink hid-gadget (manage=yes) uses the root-made gadget and leaves it ($res)"
else
  fail "gadget-acm: an unprivileged bridge's sink hid-gadget uses the root-made gadget: exit $urc, $res, gadget $(ls -d $GADGETS/glovebridge 2>&1); $(tr '\n' '|' </tmp/gbuser/b.err | cut -c1-400)"
fi

glovebridge-gadget down --board /tmp/gacm.board
if wait_gone 10 test -d $GADGETS/glovebridge && wait_gone 10 hidraw_present $VID $PID && wait_gone 10 acm_present $VID $PID; then
  pass "gadget-acm: down removes the gadget and both host-side nodes"
else
  fail "gadget-acm: down removes the gadget: $(ls $GADGETS 2>&1 | tr '\n' ' ') $(ls /sys/class/tty | grep ACM | tr '\n' ' ')"
fi
