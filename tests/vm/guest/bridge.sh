# Sourced by guest tests of the project's binaries: glovebridge --board FILE and
# glovectl, staged under /opt/glovebridge/bin when they were built.

# skip_all REASON CHECK...: reports each planned check as skipped, so the count of
# skips says how much was not tested.
skip_all() {
  local why=$1 c
  shift
  for c in "$@"; do skip "$c ($why)"; done
}

# need_bins NAME...: prints the first missing binary; false if one is missing.
missing_bin() {
  local b
  for b in "$@"; do
    need_bin "$b" || { echo "$b"; return 0; }
  done
  return 1
}

# skip_unless_built CHECKS NAME...: true when every binary is staged; else each
# check of CHECKS (one per line) is reported as skipped, naming the missing
# binary, and false, for `skip_unless_built "$CHECKS" glovebridge || exit 0`.
skip_unless_built() {
  local checks=$1 b
  shift
  b=$(missing_bin "$@") || return 0
  local IFS='
'
  # shellcheck disable=SC2086
  skip_all "binary $b missing" $checks
  return 1
}

# bridge_start NAME BOARD_TEXT: writes /tmp/NAME.board and runs the bridge on it,
# JSON lines to /tmp/NAME.jsonl, messages to /tmp/NAME.err; sets BRIDGE_PID.
bridge_start() {
  printf '%s\n' "$2" >"/tmp/$1.board"
  glovebridge --board "/tmp/$1.board" >"/tmp/$1.jsonl" 2>"/tmp/$1.err" &
  BRIDGE_PID=$!
  bg_track $BRIDGE_PID
}

# bridge_stop: SIGTERM, then the exit status (0 = clean shutdown) in BRIDGE_RC.
bridge_stop() {
  kill -TERM "$BRIDGE_PID" 2>/dev/null
  wait "$BRIDGE_PID"
  BRIDGE_RC=$?
}

# json_count FILE: poses the bridge has written so far.
# (A missing file is 0 lines, quietly: the redirection is inside the braces.)
json_count() { { wc -l <"$1"; } 2>/dev/null || echo 0; }
# more_than FILE N: FILE has more than N lines.
more_than() { [ "$(json_count "$1")" -gt "$2" ]; }

# bridge_err NAME: the bridge's messages, one line, for a failure report.
bridge_err() { tr '\n' '|' <"/tmp/$1.err" | cut -c1-400; }
