# The bridge's CAN sink on vcan0: frames seen by candump and by `glovectl can`,
# decoded with the DBC file by an independent decoder and compared to the poses
# the bridge reports on stdout; vcan0 down and up while streaming.
. /vmtests/lib.sh
. /vmtests/bridge.sh

CHECKS="can-bridge: bridge streams frames on vcan0
can-bridge: DBC decode of the bus equals the poses sent
can-bridge: glovectl can decodes the poses sent
can-bridge: bridge survives vcan0 down
can-bridge: streaming resumes after vcan0 up
can-bridge: clean exit on SIGTERM"
skip_unless_built "$CHECKS" glovebridge || exit 0
DBC=$VMT_SRC/hal/outputs/can/glovebridge.dbc

ip link show vcan0 >/dev/null 2>&1 || ip link add dev vcan0 type vcan
ip link set vcan0 up
candump -L vcan0 >/tmp/bcan.log 2>&1 &
bg_track $!
wait_for 10 can_listening vcan0

bridge_start bcan "board vm-can
description qemu guest: synthetic hand to vcan0
source sim-synthetic rate_hz=75 noise_deg=0.5 period_s=2.0
sink json
sink can iface=vcan0 base=0x300"

status_frames() { grep -c ' vcan0 300#' /tmp/bcan.log; }
more_status() { [ "$(status_frames)" -gt "$1" ]; }
if wait_for 20 more_status 100; then
  pass "can-bridge: bridge streams frames on vcan0 ($(status_frames) poses in $(wc -l </tmp/bcan.log) frames)"
else
  fail "can-bridge: bridge streams frames on vcan0: $(status_frames) status frames; bridge: $(bridge_err bcan)"
fi

# Down for a second: the sink must wait, not die; after up the bus carries new poses.
ip link set vcan0 down
sleep 1
if pid_alive $BRIDGE_PID; then pass "can-bridge: bridge survives vcan0 down"; else fail "can-bridge: bridge died with vcan0 down: $(bridge_err bcan)"; fi
before=$(status_frames)
ip link set vcan0 up
# candump exits when its interface goes down; listen again.
candump -L vcan0 >>/tmp/bcan.log 2>&1 &
bg_track $!
wait_for 10 can_listening vcan0
if wait_for 10 more_status $((before + 30)); then
  pass "can-bridge: streaming resumes after vcan0 up"
else
  fail "can-bridge: streaming resumes after vcan0 up: $before -> $(status_frames) status frames"
fi

if need_bin glovectl && glovectl can --help >/dev/null 2>&1; then
  glovectl can --iface vcan0 --count 50 --json >/tmp/bcan-ctl.jsonl 2>/tmp/bcan-ctl.err &
  ctl=$!
  bg_track $ctl
  wait_gone 20 pid_alive $ctl
  awk -v from=json -f /vmtests/poses.awk /tmp/bcan-ctl.jsonl >/tmp/bcan-ctl.poses
else
  ctl=""
fi

bridge_stop
if [ "$BRIDGE_RC" = 0 ]; then pass "can-bridge: clean exit on SIGTERM"; else fail "can-bridge: exit status $BRIDGE_RC on SIGTERM: $(bridge_err bcan)"; fi
sleep 0.2

awk -v from=json -f /vmtests/poses.awk /tmp/bcan.jsonl >/tmp/bcan.sent
if [ -f "$DBC" ]; then
  awk -f /vmtests/dbc-decode.awk "$DBC" /tmp/bcan.log >/tmp/bcan.dec
  awk -v from=dbc -v base=300 -f /vmtests/poses.awk /tmp/bcan.dec >/tmp/bcan.recv
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/bcan.sent /tmp/bcan.recv)
  set -- $res
  # Nearly every pose the bridge printed went out; every one received must match.
  if [ "$2" -ge 100 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
    pass "can-bridge: DBC decode of the bus equals the poses sent ($res)"
  else
    fail "can-bridge: DBC decode of the bus equals the poses sent: $res, $(wc -l </tmp/bcan.sent) sent"
  fi
else
  skip "can-bridge: DBC decode of the bus equals the poses sent (hal/outputs/can/glovebridge.dbc missing)"
fi

if [ -n "$ctl" ]; then
  res=$(awk -v from=compare -f /vmtests/poses.awk /tmp/bcan.sent /tmp/bcan-ctl.poses)
  set -- $res
  if [ "$2" -ge 40 ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
    pass "can-bridge: glovectl can decodes the poses sent ($res)"
  else
    fail "can-bridge: glovectl can decodes the poses sent: $res; $(tr '\n' '|' </tmp/bcan-ctl.err | cut -c1-300)"
  fi
else
  skip "can-bridge: glovectl can decodes the poses sent (binary glovectl can missing)"
fi
