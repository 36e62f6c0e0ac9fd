# CAN (sourced by checks.sh): ci.board's `sink can iface=vcan0`, under the
# shipped unit (AF_CAN is among its address families). vcan0 is made before the
# bridge starts by imagetest-vcan.service (beside this file). The frames are
# read by can-utils' candump (Debian's arm64 binary, which run.sh puts in ci/;
# the image has no can-utils), decoded against the DBC file by an independent
# decoder (tests/vm/guest/dbc-decode.awk) and compared with the bridge's JSON
# lines in the journal, as the x86 kernel tests do (tests/vm/guest/tests/40-bridge-can.sh).
install -m 0755 $CI/candump /tmp/candump  # the boot partition's files are not executable
check "can: vcan0 is up (imagetest-vcan.service: $(systemctl is-active imagetest-vcan.service))" \
  sh -c 'ip -br link show vcan0 | grep -qw UP'
# The bridge's unit as it runs lets it use CAN whatever glovebridge.txt says.
check "can: the bridge's unit allows AF_CAN ($(systemctl show -p RestrictAddressFamilies --value glovebridge.service))" \
  sh -c 'systemctl show -p RestrictAddressFamilies --value glovebridge.service | grep -qw AF_CAN'
since=$(($(date +%s) - 2))
echo "imagetest: CAN check at $(cut -d' ' -f1 /proc/uptime) s"
/tmp/candump -L vcan0 >/tmp/can.log 2>/tmp/can.err &
dump=$!
can_status() { grep -c ' vcan0 300#' /tmp/can.log; }
more_can() { [ "$(can_status)" -gt "$1" ]; }
if wait_for 60 more_can 150; then
  pass "can: candump reads the bridge's frames on vcan0 ($(can_status) poses in $(wc -l </tmp/can.log) frames)"
else
  fail "can: candump reads the bridge's frames on vcan0: $(can_status) poses; $(head -c 200 /tmp/can.err); $(journalctl -b -u glovebridge.service -o cat --no-pager | grep -iv '^{' | tail -n 3 | tr '\n' '|')"
fi
kill $dump
wait $dump 2>/dev/null
awk -f $CI/dbc-decode.awk $CI/glovebridge.dbc /tmp/can.log >/tmp/can.dec 2>/tmp/can.dec.err
awk -v from=dbc -v base=300 -f $CI/poses.awk /tmp/can.dec >/tmp/can.recv
bridge_poses /tmp/can.sent "$since" "$(tail -n1 /tmp/can.recv | cut -d' ' -f1)"
echo "imagetest: CAN frames decoded and the journal caught up at $(cut -d' ' -f1 /proc/uptime) s"
poses_equal "can: the DBC decode of the bus equals the bridge's JSON poses" /tmp/can.sent /tmp/can.recv 100
