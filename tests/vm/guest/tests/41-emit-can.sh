# The CAN pose sink (hal/outputs) driven by glovebridge-emit, which publishes a
# deterministic pose sequence and prints each pose: frames seen by candump are
# decoded from the documented layout and with the DBC file and compared to the
# poses printed; vcan0 goes down and up in the middle of the stream.
. /vmtests/lib.sh
. /vmtests/bridge.sh

CHECKS="can-sink: candump sees every pose, layout decode equal to the poses sent
can-sink: DBC decode equal to the poses sent
can-sink: emitter survives vcan0 down and streams again after up"
skip_unless_built "$CHECKS" glovebridge-emit || exit 0
DBC=$VMT_SRC/hal/outputs/can/glovebridge.dbc
ip link show vcan0 >/dev/null 2>&1 || ip link add dev vcan0 type vcan
ip link set vcan0 up

# 1. A clean run: every one of 200 poses must arrive whole and equal.
candump -L vcan0 >/tmp/ecan.log 2>&1 &
dump=$!
bg_track $dump
wait_for 10 can_listening vcan0
glovebridge-emit --sink "can iface=vcan0 base=0x300" --count 200 --rate 200 --json >/tmp/ecan.sent.jsonl 2>/tmp/ecan.err
rc=$?
sleep 0.3
kill $dump
wait $dump 2>/dev/null
awk -v from=json -f /vmtests/poses.awk /tmp/ecan.sent.jsonl >/tmp/ecan.sent
awk -v from=candump -v base=300 -f /vmtests/poses.awk /tmp/ecan.log >/tmp/ecan.recv 2>/tmp/ecan.torn
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/ecan.sent /tmp/ecan.recv)
set -- $res
if [ $rc = 0 ] && [ "$2" = 200 ] && [ "$4" = 0 ] && [ "$6" = 0 ] && [ ! -s /tmp/ecan.torn ]; then
  pass "can-sink: candump sees every pose, layout decode equal to the poses sent ($res)"
else
  fail "can-sink: candump sees every pose, layout decode equal to the poses sent: exit $rc, $res, $(cat /tmp/ecan.torn); $(tr '\n' '|' </tmp/ecan.err)"
fi
if [ -f "$DBC" ]; then
  awk -f /vmtests/dbc-decode.awk "$DBC" /tmp/ecan.log >/tmp/ecan.dec
  awk -v from=dbc -v base=300 -f /vmtests/poses.awk /tmp/ecan.dec >/tmp/ecan.dbc 2>/tmp/ecan.dbc.torn
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/ecan.sent /tmp/ecan.dbc)
  set -- $res
  if [ "$2" = 200 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
    pass "can-sink: DBC decode equal to the poses sent ($res)"
  else
    fail "can-sink: DBC decode equal to the poses sent: $res $(cat /tmp/ecan.dbc.torn)"
  fi
else
  skip "can-sink: DBC decode equal to the poses sent (hal/outputs/can/glovebridge.dbc missing)"
fi

# 2. Down for 0.5 s in the middle of a 3 s stream. candump itself exits when its
# interface goes down (read: Network is down), so a second one listens after up.
candump -L vcan0 >/tmp/ecan2a.log 2>&1 &
bg_track $!
wait_for 10 can_listening vcan0
glovebridge-emit --sink "can iface=vcan0 base=0x300" --count 300 --rate 100 --json >/tmp/ecan2.sent.jsonl 2>/tmp/ecan2.err &
emit=$!
bg_track $emit
sleep 1
ip link set vcan0 down
sleep 0.5
ip link set vcan0 up
candump -L vcan0 >/tmp/ecan2b.log 2>&1 &
dump=$!
bg_track $dump
wait_for 10 can_listening vcan0
wait $emit
rc=$?
sleep 0.3
kill $dump
wait $dump 2>/dev/null
cat /tmp/ecan2a.log /tmp/ecan2b.log | grep ' vcan0 ' >/tmp/ecan2.log
awk -v from=candump -v base=300 -f /vmtests/poses.awk /tmp/ecan2.log >/tmp/ecan2.recv 2>/dev/null
before=$(awk -v from=candump -v base=300 -f /vmtests/poses.awk /tmp/ecan2a.log 2>/dev/null | wc -l)
after=$(awk -v from=candump -v base=300 -f /vmtests/poses.awk /tmp/ecan2b.log 2>/dev/null | wc -l)
last=$(tail -n1 /tmp/ecan2.recv | cut -d' ' -f1)
awk -v from=json -f /vmtests/poses.awk /tmp/ecan2.sent.jsonl >/tmp/ecan2.sent
res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/ecan2.sent /tmp/ecan2.recv)
set -- $res
# Poses before the drop and after it, the last one (seq 299) among them, all equal
# to what was sent, and fewer than all 300 (the ones while down are not queued up).
if [ $rc = 0 ] && [ "$before" -ge 50 ] && [ "$after" -ge 100 ] && [ "$last" = 299 ] &&
  [ "$4" = 0 ] && [ "$6" = 0 ] && [ "$2" -lt 300 ]; then
  pass "can-sink: emitter survives vcan0 down and streams again after up ($before before, $after after, $res)"
else
  fail "can-sink: emitter survives vcan0 down and streams again after up: exit $rc, $before before, $after after, last seq $last, $res; $(tr '\n' '|' </tmp/ecan2.err)"
fi
