# The bridge's real USB glove source reading the fake 5DT glove (fake5dt.sh) on
# dummy_udc.1, through hidraw and through libusb; the glove is unplugged (UDC
# unbind) and replugged while the bridge runs.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/fake5dt.sh
. /vmtests/bridge.sh

LINKS="5dt-usb-hidraw 5dt-usb-libusb"
checks_for() {
  echo "5dt-bridge[$1]: poses from the fake glove"
  echo "5dt-bridge[$1]: a bent glove changes the angles"
  echo "5dt-bridge[$1]: unplug reported as source lost, bridge keeps running"
  echo "5dt-bridge[$1]: replug resumes the stream"
}
if b=$(missing_bin glovebridge); then
  for l in $LINKS; do
    checks=$(checks_for $l)
    IFS='
'
    skip_all "binary $b missing" $checks
    unset IFS
  done
  exit 0
fi

# Flat hand and fist: low and high counts on all five sensors.
fake5dt_report /tmp/flat.bin 600 600 600 600 600
fake5dt_report /tmp/fist.bin 3400 3400 3400 3400 3400
gadget_remove $FAKE5DT
fake5dt_plug dummy_udc.1 || { fail "5dt-bridge: fake glove would not plug in"; exit 0; }
wait_for 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID || { fail "5dt-bridge: fake glove did not enumerate"; exit 0; }

# last_field FILE KEY: value of "KEY":N in the last JSON line.
last_json() { tail -n1 "$1" | sed -n "s/.*\"$2\":\([-0-9.]*\).*/\1/p"; }
# status bit 4 (kStatusSourceLost) in the newest pose, or no new pose for 1 s.
source_lost() {
  local s
  s=$(last_json "$1" status)
  [ -n "$s" ] && [ $((s & 4)) -ne 0 ]
}

for link in $LINKS; do
  name=b5dt-${link##*-}
  fake5dt_stream /tmp/flat.bin &
  feeder=$!
  bg_track $feeder
  bridge_start $name "board vm-5dt
description qemu guest: fake 5DT USB glove via $link
source $link vendor=0x5d70 product=0x0010 silence_ms=500 retry_ms=200
sink json"
  if wait_for 20 more_than /tmp/$name.jsonl 50; then
    pass "5dt-bridge[$link]: poses from the fake glove ($(json_count /tmp/$name.jsonl))"
  else
    fail "5dt-bridge[$link]: poses from the fake glove: $(json_count /tmp/$name.jsonl); $(bridge_err $name)"
  fi
  flat=$(last_json /tmp/$name.jsonl index_mcp)

  kill $feeder
  fake5dt_stream /tmp/fist.bin &
  feeder=$!
  bg_track $feeder
  sleep 1
  fist=$(last_json /tmp/$name.jsonl index_mcp)
  # Any calibration maps 600 and 3400 counts at least 10 degrees apart.
  if [ -n "$flat" ] && [ -n "$fist" ] && awk -v a="$flat" -v b="$fist" 'BEGIN { d = a - b; exit !(d > 10 || d < -10) }'; then
    pass "5dt-bridge[$link]: a bent glove changes the angles (index_mcp $flat -> $fist deg)"
  else
    fail "5dt-bridge[$link]: a bent glove changes the angles: index_mcp '$flat' -> '$fist'"
  fi

  fake5dt_unplug
  sleep 1.5
  if pid_alive $BRIDGE_PID && source_lost /tmp/$name.jsonl; then
    pass "5dt-bridge[$link]: unplug reported as source lost, bridge keeps running"
  elif pid_alive $BRIDGE_PID; then
    fail "5dt-bridge[$link]: unplug not reported: last status $(last_json /tmp/$name.jsonl status)"
  else
    fail "5dt-bridge[$link]: bridge died on unplug: $(bridge_err $name)"
  fi
  n=$(json_count /tmp/$name.jsonl)
  fake5dt_plug dummy_udc.1
  ok_again() { ! source_lost /tmp/$name.jsonl && more_than /tmp/$name.jsonl $((n + 20)); }
  if wait_for 10 ok_again; then
    pass "5dt-bridge[$link]: replug resumes the stream"
  else
    fail "5dt-bridge[$link]: replug resumes the stream: status $(last_json /tmp/$name.jsonl status); $(bridge_err $name)"
  fi
  bridge_stop
  kill $feeder
  wait $feeder 2>/dev/null
done
gadget_remove $FAKE5DT
