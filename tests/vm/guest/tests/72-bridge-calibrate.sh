# The board's calibration end to end on real kernel interfaces (issue 15): the
# button on a gpio-sim line, the glove the fake 5DT USB glove (hidraw). Ten
# presses take the shipped model to a calibrated one: eq. 4's five poses, then
# one capture of each of the model's five motions, stored in the model file the
# board names, and the bridge runs on with it. Each step waits on the bridge's
# own prompt, never on a fixed time alone, so a slow guest only takes longer
# (hence its own limit: about 60 s on an idle machine).
# vmtest-timeout: 240
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/fake5dt.sh
. /vmtests/gpio.sh
. /vmtests/bridge.sh

CHECKS="calibrate: each of the 10 steps asked for and taken on the button
calibrate: eq. 4 and 5 motions applied and stored in the board's model file
calibrate: the stored eq. 4 line is the poses' and each trajectory its capture
calibrate: the bridge runs on with the calibrated model"
skip_unless_built "$CHECKS" glovebridge || exit 0

sim_chip_remove vmt-c
sim_chip vmt-c button led || { fail "calibrate: gpio-sim chip did not come up"; exit 0; }
sim_pull 0 pull-up
gadget_remove $FAKE5DT
fake5dt_plug dummy_udc.1 || { fail "calibrate: fake glove would not plug in"; exit 0; }
wait_for 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID || { fail "calibrate: fake glove did not enumerate"; exit 0; }

# The pose of step k: for the eq. 4 steps every finger f reads 600 + 10 f + 25 x
# angle counts (the grip 3400); motion m (1..5) a steady 1400 + 200 m + 10 f.
pose_counts() {
  case $1 in
    1) a=0 ;; 2) a=30 ;; 3) a=60 ;; 4) a=90 ;;
    5) echo "3400 3400 3400 3400 3400"; return ;;
    *) m=$(($1 - 5)); echo "$((1400 + 200 * m)) $((1410 + 200 * m)) $((1420 + 200 * m)) $((1430 + 200 * m)) $((1440 + 200 * m))"; return ;;
  esac
  echo "$((600 + 25 * a)) $((610 + 25 * a)) $((620 + 25 * a)) $((630 + 25 * a)) $((640 + 25 * a))"
}
feeder=
hold_pose() {
  [ -n "$feeder" ] && kill $feeder 2>/dev/null
  # shellcheck disable=SC2046
  fake5dt_report /tmp/cal-pose.bin $(pose_counts "$1")
  fake5dt_stream /tmp/cal-pose.bin &
  feeder=$!
  bg_track $feeder
}
press() {
  sim_pull 0 pull-down
  sleep 0.15
  sim_pull 0 pull-up
}
said() { grep -q -- "$1" /tmp/bcal.err; }
# The bridge's last messages, one line, for a failure report.
last_said() { tail -n 4 /tmp/bcal.err | tr '\n' '|' | cut -c1-600; }

cp /opt/glovebridge/src/firmware/model/default/default.gbm /tmp/cal.gbm
hold_pose 1
bridge_start bcal "board vm-calibrate
description qemu guest: fake 5DT USB glove, button on gpio-sim, the model in a file
source 5dt-usb-hidraw vendor=0x5d70 product=0x0010 silence_ms=2000 retry_ms=200
sink json
gpio button chip=$SIM_CHIP line=button active_low=yes bias=pull-up debounce_ms=20
set model=/tmp/cal.gbm"
wait_for 30 more_than /tmp/bcal.jsonl 30 || { fail "calibrate: no poses: $(bridge_err bcal)"; exit 0; }

steps_ok=0
press  # starts the flow
for k in 1 2 3 4 5 6 7 8 9 10; do
  wait_for 30 said "calibration: step $k/10: " || break
  hold_pose $k
  sleep 1  # the new reports reach the bridge (about 60 a second)
  press
  if [ $k -lt 10 ]; then
    # The next step's prompt (a motion's capture is 4 s from the press).
    wait_for 40 said "calibration: step $((k + 1))/10: " || break
  fi
  steps_ok=$k
done
if [ $steps_ok = 10 ]; then
  pass "calibrate: each of the 10 steps asked for and taken on the button"
else
  fail "calibrate: each of the 10 steps asked for and taken on the button: stopped after $steps_ok; $(last_said)"
fi

if wait_for 40 said "calibration (eq. 4 and 5 motions: grip/screwdriver harness/harness_tied harness/harness_untied pinch/ziptie scissors/scissors) applied and stored in /tmp/cal.gbm"; then
  pass "calibrate: eq. 4 and 5 motions applied and stored in the board's model file"
else
  fail "calibrate: eq. 4 and 5 motions applied and stored: $(last_said)"
fi

# Eq. 4 from the poses: S = count / 25 - (600 + 10 f) / 25, so gain 0.04 and
# offset -24 - 0.4 f; each motion's 32 points are its steady counts through it.
if awk '
  function near(a, b) { return a - b < 0.01 && b - a < 0.01 }
  $1 == "calibration" { f = n_cal++; if (!near($3, 0.04) || !near($4, -24 - 0.4 * f)) bad = bad " cal" f }
  $1 == "motion" { m++; pts = 0 }
  $1 == "point" && m > 0 {
    pts++
    for (f = 0; f < 5; f++) {
      want = 0.04 * (1400 + 200 * m + 10 * f) - 24 - 0.4 * f
      if (!near($(f + 2), want)) { bad = bad " m" m "p" pts; break }
    }
  }
  END { if (n_cal != 5 || m != 5 || bad != "") { print "calibration lines " n_cal ", motions " m ":" bad; exit 1 } }
' /tmp/cal.gbm >/tmp/cal.check 2>&1; then
  pass "calibrate: the stored eq. 4 line is the poses' and each trajectory its capture"
else
  fail "calibrate: the stored model: $(head -c 300 /tmp/cal.check)"
fi

before=$(json_count /tmp/bcal.jsonl)
if wait_for 20 more_than /tmp/bcal.jsonl $((before + 30)) && pid_alive $BRIDGE_PID; then
  pass "calibrate: the bridge runs on with the calibrated model"
else
  fail "calibrate: the bridge runs on: $(last_said)"
fi
bridge_stop
[ -n "$feeder" ] && kill $feeder 2>/dev/null
gadget_remove $FAKE5DT
sim_chip_remove vmt-c
