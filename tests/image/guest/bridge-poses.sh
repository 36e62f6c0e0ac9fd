# bridge_poses OUT SINCE SEQ (sourced by checks.sh; for its HID check, web.sh
# and can.sh): the bridge's own JSON lines that reached this boot's journal
# since SINCE (seconds since the epoch, guest clock: 2 s before the outputs
# were read, so that the whole second counts), in poses.awk's form, written to
# OUT once the journal has pose SEQ (its seq mod 65536, as poses.awk prints it;
# the bridge runs well under the 14 minutes after which it wraps). On a loaded
# emulated board the journal is seconds to a minute behind the outputs
# (journald reads the bridge's stdout after the frames went out on CAN, HID and
# the web), so the wait is on that pose, bounded by the guest's clock (120 s);
# each poll reads only the journal's last lines.
bridge_last_seq() {
  journalctl -b -u glovebridge.service -o cat -n 5 --no-pager | grep '^{"' | tail -n1 |
    awk -v from=json -f $CI/poses.awk | cut -d' ' -f1
}
bridge_reached() {
  _last=$(bridge_last_seq)
  [ -n "$_last" ] && [ "$_last" -ge "$1" ]
}
bridge_poses() {
  [ -n "$3" ] && wait_for 120 bridge_reached "$3"
  journalctl -b -u glovebridge.service --since "@$2" -o cat --no-pager | grep '^{"' |
    awk -v from=json -f $CI/poses.awk >"$1"
}

# poses_equal WHAT SENT RECEIVED MIN: passes WHAT if at least MIN of the poses
# in RECEIVED are among those in SENT and none differs or is unknown there
# (poses.awk's compare: 1 centidegree), else fails it with the counts (and
# returns 1, so a caller can add what it knows).
poses_equal() {
  _what=$1 _min=$4
  _res=$(awk -v from=compare -f $CI/poses.awk "$2" "$3" 2>/tmp/poses.mismatch)
  set -- $_res
  if [ "${2:-0}" -ge "$_min" ] && [ "$4" = 0 ] && [ "$6" = 0 ]; then
    pass "$_what ($_res)"
  else
    fail "$_what: $_res (at least $_min wanted); $(head -c 300 /tmp/poses.mismatch)"
    return 1
  fi
}
