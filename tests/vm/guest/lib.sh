# Sourced by every guest test. Each check ends in exactly one of pass, fail or skip;
# /init counts the lines in $VMT_RESULTS. A skip is never a pass: it is printed and
# counted on its own so a missing binary cannot look like a working one.

pass() {
  echo "PASS: $*"
  echo pass >>"$VMT_RESULTS"
}

fail() {
  echo "FAIL: $*"
  echo fail >>"$VMT_RESULTS"
}

skip() {
  echo "skipped: $*"
  echo skip >>"$VMT_RESULTS"
}

# check NAME CMD...: runs CMD, passes or fails NAME by its exit status.
check() {
  local name=$1
  shift
  if "$@"; then pass "$name"; else fail "$name"; fi
}

# need_bin NAME: true if NAME is on PATH; otherwise false, the caller skips.
need_bin() {
  command -v "$1" >/dev/null 2>&1
}

# wait_for SECONDS CMD...: polls CMD every 0.1 s until it succeeds or time runs out.
wait_for() {
  local n=$(($1 * 10))
  shift
  while [ $n -gt 0 ]; do
    "$@" && return 0
    sleep 0.1
    n=$((n - 1))
  done
  return 1
}

# wait_gone SECONDS CMD...: polls until CMD fails (the thing went away).
wait_gone() {
  local n=$(($1 * 10))
  shift
  while [ $n -gt 0 ]; do
    "$@" || return 0
    sleep 0.1
    n=$((n - 1))
  done
  return 1
}

# pid_alive PID: true while PID runs (a zombie, exited but not yet reaped, is not).
pid_alive() {
  [ -e "/proc/$1/stat" ] && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$1/stat" 2>/dev/null
}

# can_listening IFACE: true once a CAN_RAW socket has a filter on IFACE. The receive
# lists name every interface ("(vcan0: no entry)" when empty); a real entry is a
# table row starting with the interface name.
can_listening() {
  grep -q "^ *$1  *[0-9A-Fa-f]" /proc/net/can/rcvlist_all /proc/net/can/rcvlist_fil 2>/dev/null
}

# Background processes a test started; killed on exit so none outlives its test.
VMT_PIDS=""
bg_track() { VMT_PIDS="$VMT_PIDS $1"; }
bg_cleanup() {
  local p
  for p in $VMT_PIDS; do kill "$p" 2>/dev/null; done
  for p in $VMT_PIDS; do wait "$p" 2>/dev/null; done
  VMT_PIDS=""
}
trap bg_cleanup EXIT
