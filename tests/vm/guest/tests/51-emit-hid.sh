# The HID pose sink and its gadget (hal/outputs) driven by glovebridge-emit on
# dummy_udc.0, seen from the host side of the same kernel: enumeration, the
# descriptor the kernel read off the bus, reports on /dev/hidrawN decoded from the
# documented layout, nobody reading, UDC unbind/rebind, gadget removal at exit.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/bridge.sh

CHECKS="hid-sink: gadget enumerates on the host side (hidraw)
hid-sink: descriptor read by the host equals glovebridge-gadget descriptor
hid-sink: emitter keeps running with nobody reading
hid-sink: hidraw reports decode to the poses sent
hid-sink: emitter survives UDC unbind
hid-sink: streaming resumes after UDC rebind
hid-sink: gadget removed when the emitter exits"
skip_unless_built "$CHECKS" glovebridge-emit || exit 0
VID=1D6B
PID=0104
G=$GADGETS/glovebridge

glovebridge-emit --sink "hid-gadget udc=dummy_udc.0" --count 1000 --rate 100 --json >/tmp/ehid.jsonl 2>/tmp/ehid.err &
emit=$!
bg_track $emit
if wait_for 15 hidraw_present $VID $PID; then
  raw=$(hidraw_for $VID $PID)
  pass "hid-sink: gadget enumerates on the host side (hidraw) as $raw"
else
  fail "hid-sink: gadget enumerates on the host side (hidraw): none for $VID:$PID; $(tr '\n' '|' </tmp/ehid.err)"
  exit 0
fi

# Both as bare lower-case hex, whatever spacing each tool uses.
hex() { od -An -v -tx1 | tr -d ' \n'; }
kernel_desc=$(hex <"/sys/class/hidraw/$(basename "$raw")/device/report_descriptor")
if need_bin glovebridge-gadget; then
  ours=$(glovebridge-gadget descriptor | tr 'A-F' 'a-f' | tr -d ' \n')
  if [ -n "$ours" ] && [ "$kernel_desc" = "$ours" ]; then
    pass "hid-sink: descriptor read by the host equals glovebridge-gadget descriptor ($((${#ours} / 2)) bytes)"
  else
    fail "hid-sink: descriptor read by the host: '$kernel_desc'; glovebridge-gadget descriptor: '$ours'"
  fi
else
  skip "hid-sink: descriptor read by the host equals glovebridge-gadget descriptor (binary glovebridge-gadget missing)"
fi

# Nobody has the hidraw node open: the host does not poll and f_hid refuses
# writes. The emitter prints each pose before publishing it, so its count only
# grows if publishing never blocks.
n0=$(json_count /tmp/ehid.jsonl)
sleep 2
n1=$(json_count /tmp/ehid.jsonl)
if pid_alive $emit && [ $((n1 - n0)) -ge 150 ]; then
  pass "hid-sink: emitter keeps running with nobody reading ($((n1 - n0)) poses in 2 s)"
else
  fail "hid-sink: emitter keeps running with nobody reading: $((n1 - n0)) poses in 2 s"
fi

# hidraw gives one report per read; dd keeps the short blocks as they come.
read_reports() { timeout 10 dd if="$raw" of="$1" bs=64 count="$2" 2>/dev/null; }
read_reports /tmp/ehid.bin 100
od -An -v -tu1 /tmp/ehid.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/ehid.recv 2>/tmp/ehid.recv.err

gadget_unbind glovebridge
sleep 1
if pid_alive $emit; then pass "hid-sink: emitter survives UDC unbind"; else fail "hid-sink: emitter died on UDC unbind: $(tr '\n' '|' </tmp/ehid.err)"; fi
gadget_bind glovebridge dummy_udc.0
if wait_for 10 hidraw_present $VID $PID; then
  raw=$(hidraw_for $VID $PID)
  read_reports /tmp/ehid2.bin 20
  od -An -v -tu1 /tmp/ehid2.bin | awk -v from=hid -f /vmtests/poses.awk >/tmp/ehid2.recv 2>/dev/null
  last_old=$(tail -n1 /tmp/ehid.recv | cut -d' ' -f1)
  first_new=$(head -n1 /tmp/ehid2.recv | cut -d' ' -f1)
  if [ "$(wc -l </tmp/ehid2.recv)" -ge 5 ] && [ "${first_new:-0}" -gt "${last_old:-0}" ]; then
    pass "hid-sink: streaming resumes after UDC rebind (seq $last_old -> $first_new)"
  else
    fail "hid-sink: streaming resumes after UDC rebind: $(wc -l </tmp/ehid2.recv) poses, seq $last_old -> $first_new"
  fi
else
  fail "hid-sink: streaming resumes after UDC rebind: no hidraw after rebind"
fi

wait_gone 15 pid_alive $emit
wait $emit
rc=$?
if [ $rc = 0 ] && wait_gone 5 test -d "$G" && wait_gone 5 hidraw_present $VID $PID; then
  pass "hid-sink: gadget removed when the emitter exits"
else
  fail "hid-sink: gadget removed when the emitter exits: exit $rc, $(ls "$G" 2>&1 | head -n1)"
fi

awk -v from=json -f /vmtests/poses.awk /tmp/ehid.jsonl >/tmp/ehid.sent
cat /tmp/ehid2.recv >>/tmp/ehid.recv
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/ehid.sent /tmp/ehid.recv)
set -- $res
if [ "$2" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
  pass "hid-sink: hidraw reports decode to the poses sent ($res, $(cat /tmp/ehid.recv.err))"
else
  fail "hid-sink: hidraw reports decode to the poses sent: $res; $(cat /tmp/ehid.recv.err)"
fi
