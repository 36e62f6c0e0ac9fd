# The bridge's HID gadget on dummy_udc.0, seen from the host side of the same
# kernel: enumeration through usbhid/hid-generic, the descriptor the kernel reports,
# the reports on /dev/hidrawN decoded independently and by `glovectl hid`, nobody
# reading, and UDC unbind/rebind while streaming.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/bridge.sh

CHECKS="hid-bridge: gadget enumerates on the host side (hidraw)
hid-bridge: kernel's report descriptor has reports 1 and 2
hid-bridge: hidraw reports decode to the poses sent
hid-bridge: glovectl hid reads the poses and checks the descriptor
hid-bridge: bridge keeps running with nobody reading
hid-bridge: bridge survives UDC unbind
hid-bridge: streaming resumes after UDC rebind
hid-bridge: gadget removed on SIGTERM"
skip_unless_built "$CHECKS" glovebridge || exit 0
VID=1D6B
PID=0104
G=$GADGETS/glovebridge

bridge_start bhid "board vm-hid
description qemu guest: synthetic hand to a HID gadget on dummy_udc.0
source sim-synthetic rate_hz=75 noise_deg=0.5 period_s=2.0
sink json
sink hid-gadget udc=dummy_udc.0"

if wait_for 20 hidraw_present $VID $PID; then
  raw=$(hidraw_for $VID $PID)
  pass "hid-bridge: gadget enumerates on the host side (hidraw) as $raw"
else
  fail "hid-bridge: gadget enumerates on the host side (hidraw): none for $VID:$PID; bridge: $(bridge_err bhid)"
  bridge_stop
  exit 0
fi

# The descriptor as the host side parsed it off the bus (sysfs), not as we sent it.
desc=$(od -An -v -tx1 "/sys/class/hidraw/$(basename "$raw")/device/report_descriptor" | tr -s ' \n' ' ')
case $desc in
  *" 85 01 "*" 85 02 "*) pass "hid-bridge: kernel's report descriptor has reports 1 and 2" ;;
  *) fail "hid-bridge: kernel's report descriptor has reports 1 and 2: $desc" ;;
esac

# Nobody reads for 2 s: the host does not poll, f_hid refuses writes; the bridge
# must keep producing poses rather than block.
n0=$(json_count /tmp/bhid.jsonl)
sleep 2
n1=$(json_count /tmp/bhid.jsonl)
if pid_alive $BRIDGE_PID && [ $((n1 - n0)) -ge 75 ]; then
  pass "hid-bridge: bridge keeps running with nobody reading ($((n1 - n0)) poses in 2 s)"
else
  fail "hid-bridge: bridge keeps running with nobody reading: $((n1 - n0)) poses in 2 s; $(bridge_err bhid)"
fi

# hidraw hands out one report per read; dd keeps the short blocks as they come.
read_reports() { timeout 10 dd if="$raw" of="$1" bs=64 count="$2" 2>/dev/null; }
read_reports /tmp/bhid.bin 120
od -An -v -tu1 /tmp/bhid.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/bhid.recv 2>/tmp/bhid.recv.err

if need_bin glovectl && glovectl hid --help >/dev/null 2>&1; then
  timeout 20 glovectl hid --count 50 --json >/tmp/bhid-ctl.jsonl 2>/tmp/bhid-ctl.err
  ctl_rc=$?
else
  ctl_rc=none
fi

gadget_unbind glovebridge 2>/dev/null || echo "" >"$G/UDC"
sleep 1
if pid_alive $BRIDGE_PID; then pass "hid-bridge: bridge survives UDC unbind"; else fail "hid-bridge: bridge died on UDC unbind: $(bridge_err bhid)"; fi
echo dummy_udc.0 >"$G/UDC"
if wait_for 10 hidraw_present $VID $PID; then
  raw=$(hidraw_for $VID $PID)
  n_before=$(json_count /tmp/bhid.jsonl)
  read_reports /tmp/bhid2.bin 20
  od -An -v -tu1 /tmp/bhid2.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/bhid2.recv 2>/dev/null
  # The reports after the rebind must be poses made after it (seq beyond the old ones).
  last_old=$(tail -n1 /tmp/bhid.recv | cut -d' ' -f1)
  first_new=$(head -n1 /tmp/bhid2.recv | cut -d' ' -f1)
  if [ "$(wc -l </tmp/bhid2.recv)" -ge 5 ] && [ "${first_new:-0}" -gt "${last_old:-0}" ]; then
    pass "hid-bridge: streaming resumes after UDC rebind (seq $last_old -> $first_new)"
  else
    fail "hid-bridge: streaming resumes after UDC rebind: $(wc -l </tmp/bhid2.recv) poses, seq $last_old -> $first_new"
  fi
else
  fail "hid-bridge: streaming resumes after UDC rebind: no hidraw after rebind"
fi

bridge_stop
if [ "$BRIDGE_RC" = 0 ] && wait_gone 5 test -d "$G"; then
  pass "hid-bridge: gadget removed on SIGTERM"
else
  fail "hid-bridge: gadget removed on SIGTERM: exit $BRIDGE_RC, $G $(test -d "$G" && echo still there)"
fi

awk -v from=json -f /vmtests/poses.awk /tmp/bhid.jsonl >/tmp/bhid.sent
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/bhid.sent /tmp/bhid.recv)
set -- $res
if [ "$2" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
  pass "hid-bridge: hidraw reports decode to the poses sent ($res, $(cat /tmp/bhid.recv.err))"
else
  fail "hid-bridge: hidraw reports decode to the poses sent: $res; $(cat /tmp/bhid.recv.err)"
fi

case $ctl_rc in
  none) skip "hid-bridge: glovectl hid reads the poses and checks the descriptor (binary glovectl hid missing)" ;;
  0)
    awk -v from=json -f /vmtests/poses.awk /tmp/bhid-ctl.jsonl >/tmp/bhid-ctl.poses
    res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/bhid.sent /tmp/bhid-ctl.poses)
    set -- $res
    if [ "$2" -ge 40 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
      pass "hid-bridge: glovectl hid reads the poses and checks the descriptor ($res)"
    else
      fail "hid-bridge: glovectl hid reads the poses: $res"
    fi
    ;;
  *) fail "hid-bridge: glovectl hid exited $ctl_rc: $(tr '\n' '|' </tmp/bhid-ctl.err | cut -c1-300)" ;;
esac
