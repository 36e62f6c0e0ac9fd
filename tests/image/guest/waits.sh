# Sourced by the image's guest scripts (checks.sh, power-loss.sh) after
# tests/vm/guest/lib.sh. The emulated board is slow and its speed varies with
# the host's load, so their waits are bounded by the guest's clock (lib.sh's
# wait_for counts polls, and a poll of systemctl takes a good part of a second
# under TCG).
uptime_s() { cut -d. -f1 /proc/uptime; }
# wait_for SECONDS CMD...: CMD every half second until it succeeds, or false
# once SECONDS of the guest's uptime have passed.
wait_for() {
  wait_end=$(($(uptime_s) + $1))
  shift
  until "$@"; do
    [ "$(uptime_s)" -lt "$wait_end" ] || return 1
    sleep 0.5
  done
}
unit_active() { [ "$(systemctl is-active "$1")" = active ]; }
