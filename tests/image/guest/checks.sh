#!/bin/sh
# The checks made inside the booted image (systemd as PID 1), run from the
# test copy's boot partition. Phase 1 on the first boot, phase 2 on
# the next boot of the same disk. Reports through tests/vm/guest/lib.sh.
# Started by imagetest.service (beside this file) once multi-user.target is
# reached; the phase is imagetest.phase=N on the kernel command line.
exec >/dev/ttyAMA0 2>&1
phase=$(sed -n 's/.*imagetest\.phase=\([0-9]*\).*/\1/p' /proc/cmdline)
CI=/boot/firmware/ci
export VMT_RESULTS=/run/imagetest-results
: >"$VMT_RESULTS"
. $CI/lib.sh
. $CI/usb.sh
. $CI/waits.sh # wait_for, bounded by the guest's clock
. $CI/bridge-poses.sh
STATE=/var/lib/glovebridge
echo "imagetest: phase $phase, kernel $(uname -r), up $(cut -d' ' -f1 /proc/uptime) s"

check "image: PID 1 is systemd" [ "$(readlink /proc/1/exe)" = /usr/lib/systemd/systemd ]
for u in glovebridge-image-config.service glovebridge-gadget.service glovebridge.service; do
  if wait_for 180 unit_active $u; then pass "image: $u active"; else
    fail "image: $u active: $(systemctl is-active $u); $(journalctl -b -u $u -o cat --no-pager | tail -n 12 | tr '\n' '|')"
  fi
done
check "image: root file system read-only" sh -c 'findmnt -no OPTIONS / | grep -Eq "^ro(,|$)"'
check "image: state partition (gb-state) on $STATE, writable" \
  sh -c "[ \"\$(findmnt -no LABEL $STATE)\" = gb-state ] && findmnt -no OPTIONS $STATE | grep -Eq '^rw(,|$)'"
failed=$(systemctl list-units --state=failed --no-legend --plain | cut -d' ' -f1 | tr '\n' ' ')
check "image: no failed units (${failed:-none})" [ -z "$failed" ]
check "image: host name from glovebridge.txt ($(hostname))" [ "$(hostname)" = gb-ci ]

# The bridge reads the simulator board that glovebridge.txt names; its JSON
# lines (the board's sink json) go to the journal.
poses() { journalctl -b -u glovebridge.service -o cat --no-pager | grep -c '^{"'; }
more_poses() { [ "$(poses)" -gt "$1" ]; }
# json_has SEQ: the bridge's JSON line of pose SEQ is in the journal.
json_has() { journalctl -b -u glovebridge.service -o cat --no-pager | grep -q "^{\"seq\":$1,"; }
if wait_for 60 more_poses 150; then pass "image: the bridge streams poses ($(poses) in the journal)"; else
  fail "image: the bridge streams poses: $(poses)"
fi

# The HID gadget on dummy_udc.0, enumerated by the same kernel's host side.
VID=1D6B PID=0104
if wait_for 60 hidraw_present $VID $PID; then
  raw=$(hidraw_for $VID $PID)
  # The emulated board's boot to its first HID report (docs/FLASHING.md).
  timeout 20 dd if="$raw" of=/dev/null bs=64 count=1 2>/dev/null
  enum=$(dmesg | grep -m1 "$VID:$PID.*hidraw" | sed -n 's/^\[ *\([0-9.]*\)\].*/\1/p')
  echo "imagetest: boot $phase (TCG): gadget enumerated as hidraw ${enum:-?} s after the kernel started; a report read at $(cut -d' ' -f1 /proc/uptime) s (when the checks got there)"
  pass "image: HID gadget enumerates as $raw"
  since=$(($(date +%s) - 2))
  timeout 20 dd if="$raw" of=/tmp/reports.bin bs=64 count=120 2>/dev/null
  od -An -v -tu1 /tmp/reports.bin | awk -v from=hid -f $CI/poses.awk >/tmp/recv 2>/tmp/recv.err
  # The journal lags the reports on a loaded emulated board (bridge-poses.sh).
  bridge_poses /tmp/sent "$since" "$(tail -n1 /tmp/recv | cut -d' ' -f1)"
  poses_equal "image: hidraw reports equal the JSON poses" /tmp/sent /tmp/recv 50 ||
    echo "imagetest: the HID decoder said: $(cat /tmp/recv.err)"
else
  fail "image: HID gadget enumerates: no hidraw for $VID:$PID; $(ls /sys/class/udc 2>&1)"
fi
. $CI/opengloves.sh

# The web view from the host (on in phase 1, off in phase 2), and CAN.
. $CI/web.sh
. $CI/can.sh

# A button calibration stored on gb-state and in use after the reboot (button.sh).
. $CI/button.sh

# The models on the state partition: seeded on the first boot, and a file
# written there in phase 1 (by the bridge's user, as a calibration is) is still
# there, unchanged, after the reboot.
check "image: each hand's model on the state partition" test -s $STATE/right.gbm -a -s $STATE/left.gbm
if [ "$phase" = 1 ]; then
  sum=$(sha256sum $STATE/right.gbm | cut -d' ' -f1)
  check "image: the bridge's user can store a file on the state partition" \
    setpriv --reuid=glovebridge --regid=glovebridge --clear-groups sh -c "echo $sum >$STATE/phase1.sum"
else
  check "image: a file stored in phase 1 survived the reboot" \
    sh -c "[ \"\$(cat $STATE/phase1.sum)\" = \"\$(sha256sum $STATE/right.gbm | cut -d' ' -f1)\" ]"
fi

sec() { systemd-analyze security --no-pager "$1" 2>/dev/null | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p'; }
for u in glovebridge.service glovebridge-gadget.service; do
  s=$(sec $u)
  check "image: systemd-analyze security $u as it runs: ${s:-?} (at most 2.0)" awk -v s="${s:-99}" 'BEGIN { exit !(s <= 2.0) }'
done

passed=$(grep -c '^pass$' "$VMT_RESULTS")
failed=$(grep -c '^fail$' "$VMT_RESULTS")
skipped=$(grep -c '^skip$' "$VMT_RESULTS")
[ "$failed" -ne 0 ] && journalctl -b --no-pager -p warning | tail -n 30
echo "IMAGETEST PHASE $phase: $passed passed, $failed failed, $skipped skipped"
sync
