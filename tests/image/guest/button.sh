# Sourced by checks.sh: a button calibration made on the booted image, stored
# on the state partition and in use after the reboot (issue 26). The button is
# GPIO17 of the gpio-sim chip that button-chip.service made before the bridge
# started (button-chip.sh); a bt_press is the line pulled down and released, as
# tests/vm/guest/tests/72-bridge-calibrate.sh does. The bridge runs under the
# image's own unit throughout, the glove is ci.board's simulated hand.
#   phase 1: the ten steps of docs/PERSONAL_MODEL.md, each taken when the
#            bridge's prompt for it is in the journal; the result stored in
#            right.gbm on gb-state, differing from the seeded model, and
#            loading again (systemctl reload: the bridge re-reads it).
#   phase 2: the bridge started on the stored file (its log line, the hash of
#            phase 1); then a calibration with a sensor that never moves (a
#            board whose glove's ring finger is still) fails and leaves the
#            stored model as it was.
. $CI/gpio.sh
BT_DIR=/run/imagetest-button
mkdir -p $BT_DIR
chmod 0755 $BT_DIR
MODEL=$STATE/right.gbm
SEED=/usr/share/glovebridge-image/default.gbm

# The bridge's own messages (not its JSON lines), gathered from the journal as
# they come (a cursor, so each poll reads only what is new).
bt_gather() {
  journalctl -b -u glovebridge.service -o cat --no-pager --cursor-file=$BT_DIR/cursor 2>/dev/null |
    grep -v '^{' >>$BT_DIR/said
  return 0
}
bt_said() {
  bt_gather
  grep -qF -- "$1" $BT_DIR/said
}
bt_last_said() { tail -n 5 $BT_DIR/said | tr '\n' '|' | cut -c1-600; }
# bt_press: the button held down until the bridge says it saw the press (at
# most 30 s), then released, as a user holds it until the LED answers. A fixed
# short press is lost when the emulated board is slow: the bridge reads both
# edges in one late turn, and its debouncer then finds the line released.
bt_presses() { grep -c 'button pressed' $BT_DIR/said; }
bt_pressed_since() {
  bt_gather
  [ "$(bt_presses)" -gt "$1" ]
}
bt_press() {
  bt_gather
  bt_n=$(bt_presses)
  sim_pull 17 pull-down
  sleep 0.1
  wait_for 30 bt_pressed_since "$bt_n"
  sim_pull 17 pull-up
}
# bt_at_phase K: waits (at most 4 s) until the guest's clock is (K - 1) x 0.6 s
# into a 3 s period. ci.board's hand performs one motion every 3 s, so eq. 4's
# five poses, taken 0.6 s apart in that period, are five different hand shapes
# however long the steps between them took (else, taken a whole period apart,
# they could be one shape: a sensor that "did not move").
bt_at_phase() {
  at_target=$((($1 - 1) * 60 % 300))
  at_end=$(($(uptime_s) + 4))
  while [ "$(uptime_s)" -lt "$at_end" ]; do
    at_t=$(cut -d' ' -f1 /proc/uptime)
    at_t=${at_t%.*}${at_t#*.} # centiseconds
    [ $(((at_t % 300 - at_target + 300) % 300)) -lt 15 ] && return 0
    sleep 0.05
  done
}
# bt_calibrate LAST: presses through the steps up to LAST (10: all), each when its
# prompt is said; sets BT_STEPS to the last step taken.
bt_calibrate() {
  BT_STEPS=0
  bt_press # starts the flow
  for k in 1 2 3 4 5 6 7 8 9 10; do
    [ $k -le "$1" ] || break
    wait_for 120 bt_said "calibration: step $k/10: " || return 1
    [ $k -le 5 ] && bt_at_phase $k
    bt_press
    BT_STEPS=$k
  done
}
bt_gains() { grep '^calibration ' "$1" | awk '{ printf "%s %.4g %.4g; ", $2, $3, $4 }'; }

if ! sim_chip_find gb-header; then
  fail "button: gpio-sim chip (button-chip.service: $(systemctl is-active button-chip.service); $(journalctl -b -u button-chip.service -o cat --no-pager | tail -n 5 | tr '\n' '|'))"
elif [ "$phase" = 1 ]; then
  check "button: the bridge holds GPIO17 of $SIM_CHIP as its button ($(bt_gather; grep -m1 'button on' $BT_DIR/said))" \
    grep -q "button on button $SIM_CHIP line 17 " $BT_DIR/said
  check "button: $MODEL is the seeded model before the calibration" cmp -s $SEED $MODEL
  bt_t0=$(cut -d' ' -f1 /proc/uptime)
  if bt_calibrate 10; then
    pass "button: the 10 steps asked for and taken on the button"
  else
    fail "button: the 10 steps asked for and taken: stopped after $BT_STEPS; $(bt_last_said)"
  fi
  if wait_for 90 bt_said "motions: grip/screwdriver harness/harness_tied harness/harness_untied pinch/ziptie scissors/scissors) applied and stored in $MODEL"; then
    pass "button: eq. 4 and the 5 motions applied and stored in $MODEL"
  else
    fail "button: eq. 4 and the 5 motions applied and stored in $MODEL: $(bt_last_said)"
  fi
  echo "imagetest: button calibration (TCG): first press at $bt_t0 s, stored at $(cut -d' ' -f1 /proc/uptime) s"
  check "button: the stored model differs from the seeded one (eq. 4 now: $(bt_gains $MODEL))" \
    sh -c "! cmp -s $SEED $MODEL && [ \"\$(grep '^calibration ' $SEED)\" != \"\$(grep '^calibration ' $MODEL)\" ]"
  check "button: the stored model is the bridge's user's, on gb-state" \
    sh -c "[ \"\$(stat -c %U $MODEL)\" = glovebridge ] && [ \"\$(findmnt -no LABEL -T $MODEL)\" = gb-state ]"
  # Valid: the bridge itself loads it again (SIGHUP re-reads the model file;
  # a file it cannot use is refused, and it says so).
  systemctl reload glovebridge.service
  if wait_for 60 bt_said "model reloaded" && ! bt_said "new model refused"; then
    pass "button: the stored model loads (systemctl reload: model reloaded)"
  else
    fail "button: the stored model loads: $(bt_last_said)"
  fi
  sha256sum $MODEL | cut -d' ' -f1 >$STATE/button-phase1.sum
else
  sum1=$(cat $STATE/button-phase1.sum 2>/dev/null)
  check "button: the bridge started on the stored model ($(bt_gather; grep -m1 'model: ' $BT_DIR/said | cut -c1-200))" \
    grep -q "model: $MODEL," $BT_DIR/said
  check "button: $MODEL is phase 1's calibration (sha256 ${sum1:-none})" \
    sh -c "[ -n '$sum1' ] && [ \"\$(sha256sum $MODEL | cut -d' ' -f1)\" = '$sum1' ] && ! cmp -s $SEED $MODEL"

  # A glove whose ring sensor never moves: the same board with the simulator
  # playing a hand that opens and closes every 20 s but the ring finger (held
  # at 20/15/10 degrees), for an hour; the bridge restarted on it under the
  # same unit (a runtime drop-in: only the board changes).
  awk 'BEGIN {
    print "t,thumb_cmc,thumb_mcp,thumb_ip,index_mcp,index_pip,index_dip,middle_mcp,middle_pip,middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip"
    for (t = 0; t <= 3600; t++) {
      u = t % 20; u = (u < 10 ? u : 20 - u) / 10
      m = 55 * u; p = 45 * u; d = 30 * u
      printf "%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,20,15,10,%.2f,%.2f,%.2f\n", t, 0.8 * m, m, p, m, p, d, m, p, d, m, p, d
    }
  }' >$BT_DIR/ring-still.csv
  sed "s|^source .*|source sim-play file=$BT_DIR/ring-still.csv rate_hz=75|" \
    /run/glovebridge-image/board >$BT_DIR/ring-still.board
  chmod 0644 $BT_DIR/ring-still.csv $BT_DIR/ring-still.board
  dropin=/run/systemd/system/glovebridge.service.d
  mkdir -p $dropin
  printf '[Service]\nExecStart=\nExecStart=/usr/bin/glovebridge --board %s --view json --stats $GLOVEBRIDGE_ARGS\n' \
    $BT_DIR/ring-still.board >$dropin/zzz-imagetest-ring-still.conf
  systemctl daemon-reload
  bt_gather
  : >$BT_DIR/said
  systemctl restart glovebridge.service
  if wait_for 120 bt_said "board ci, " && wait_for 60 unit_active glovebridge.service; then
    bt_calibrate 5
    if wait_for 60 bt_said "calibration failed, nothing changed: " && bt_said "ring: the sensor moved only"; then
      pass "button: a calibration with the ring sensor still fails ($(grep -m1 'calibration failed' $BT_DIR/said | cut -c1-200))"
    else
      fail "button: a calibration with the ring sensor still fails: steps taken $BT_STEPS; $(bt_last_said)"
    fi
  else
    fail "button: the bridge on the still-ring board: $(systemctl is-active glovebridge.service); $(bt_last_said)"
  fi
  check "button: the stored model is untouched by the failed calibration" \
    sh -c "[ \"\$(sha256sum $MODEL | cut -d' ' -f1)\" = '$sum1' ]"
  # Back to the image's board, for the checks after these.
  rm -f $dropin/zzz-imagetest-ring-still.conf
  systemctl daemon-reload
  systemctl restart glovebridge.service
  wait_for 120 unit_active glovebridge.service
fi
