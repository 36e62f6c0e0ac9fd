#!/usr/bin/env bash
# The soak and fault runs of issue 18 (docs/RELIABILITY.md has the results):
#
#   scripts/soak.sh [--frames N] [--build DIR] [--faults N] [--kills N] [--no-soak]
#
# 1. Soak: N frames (default 10,000,000) from the unpaced simulated glove,
#    lost at random points (loss_rate), through the whole bridge into every
#    sink: JSON lines (stdout, a FIFO), HID reports (sink hid-file on a FIFO),
#    CAN (sink can-log, a candump log on a FIFO) and OpenGloves (a PTY, with
#    (SEQ)N on each line). tests/soak/soak_check reads each one and checks the
#    sequence numbers: none repeated or going back, and the missing ones at
#    most what the bridge counted as dropped or failed for that sink (JSON:
#    none missing). The bridge's RSS and open descriptors are sampled from
#    /proc every second: flat means the last sample's RSS within 1 MiB of the
#    one at 20 % of the run, and one descriptor count from half the run on
#    (under ASan only the descriptors: its quarantine keeps freed memory).
# 2. Faults (with --faults N frames per run, default 20,000): EAGAIN, EIO,
#    ENOSPC and EPIPE on each of the four sinks in turn (tests/soak/fault_shim,
#    LD_PRELOAD, every 7th write to that sink fails), and the JSON sink on
#    /dev/full: the bridge ends normally, the faults were injected and counted,
#    and the other sinks' sequences still check.
# 3. kill -9 during model writes (--kills N, default 1000): tests/soak's model
#    writer rewrites a model file in a loop, alternating two models, and is
#    killed with SIGKILL after a random 0-30 ms; the file must be one of the
#    two whole models every time.
# SOAK_SKIP_FAULTS (e.g. "opengloves-EAGAIN") leaves fault runs out, each said.
# Exit 0 when every check passed. With the ASan build (--build build/sim-asan)
# the faults need the shim, which cannot load before ASan's runtime: run
# them with the release build.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
frames=10000000 build=$top/build/sim-release fault_frames=20000 kills=1000 soak=1
. "$top/scripts/lib/args.sh"
args_parse soak --frames=frames --build=build --faults=fault_frames --kills=kills --no-soak=soak:0 -- "$@"
build=$(cd "$build" && pwd) || exit 2
bridge=$build/firmware/bridge/glovebridge
check_bin=$build/tests/soak/soak_check
writer=$build/tests/soak/soak_model_writer
shim=$build/tests/soak/libsoak_fault_shim.so
for f in "$bridge" "$check_bin" "$writer"; do
  [ -x "$f" ] || { echo "soak: $f is not built (cmake --build $build --target glovebridge soak_check soak_model_writer soak_fault_shim)"; exit 2; }
done
work=$(mktemp -d /tmp/gb-soak-XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
fail=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }

# write_board FILE LOSS_RATE: the soak board, every sink into $run.
write_board() {
  cat > "$1" <<B
board soak
source sim-synthetic rate_hz=75 noise_deg=0.5 cycle=model period_s=3.0 seed=7 loss_rate=$2 loss_frames=5
sink json
sink hid-file path=$run/hid.fifo curl=yes
sink can-log path=$run/can.fifo iface=can0
sink opengloves pty=yes link=$run/og.pty seq=yes pace=no
B
}

# sink_stat ERRFILE KIND FIELD: a number from the bridge's --stats line of a sink,
# "sink KIND ...: sent N, dropped N, errors N". KIND is the line's first word
# after "sink" and FIELD is read from the counters at its end only: the run's
# folder (fault-opengloves-EIO/...) is in every sink's description, so matching
# anywhere in the line read the hid sink's counters as OpenGloves' (that was
# the "uncounted loss" of the OpenGloves fault runs).
sink_stat() {
  grep -E "^sink $2 " "$1" | head -1 |
    sed -n -E "s/.*: sent ([0-9]+), dropped ([0-9]+), errors ([0-9]+)\$/sent \\1 dropped \\2 errors \\3/p" |
    sed -n -E "s/.*$3 ([0-9]+).*/\\1/p" | grep . || echo 0
}
field() { sed -E "s/.* $2 ([0-9]+).*/\\1/" <<<"$1"; }

# judge NAME CHECKLINE SENT DROPPED ERRORS EXACT: the sequence checks of one sink.
# EXACT=1: every pose sent must arrive (a FIFO or pipe: nothing is lost after a
# successful write); the PTY may lose the lines its reader had not read at the end.
judge() {
  local name=$1 line=$2 sent=$3 dropped=$4 errors=$5 exact=$6
  local rec miss rep back mal
  rec=$(field "$line" received) miss=$(field "$line" missing) rep=$(field "$line" repeated)
  back=$(field "$line" backwards) mal=$(field "$line" malformed)
  echo "  $name: $line; bridge: sent $sent dropped $dropped errors $errors"
  [ "$rep" = 0 ] && [ "$back" = 0 ] || bad "$name: $rep repeated, $back backwards"
  [ "$miss" -le $((dropped + errors)) ] || bad "$name: $miss missing but only $((dropped + errors)) counted"
  if [ "$exact" = 1 ]; then
    [ "$rec" = "$sent" ] || bad "$name: received $rec of $sent sent"
    [ "$mal" = 0 ] || bad "$name: $mal malformed"
  else
    # A PTY drops what its reader has not read yet when the bridge closes it
    # (the hangup): a few KiB of its buffers, well under 1000 lines.
    [ "$rec" -le "$sent" ] && [ $((sent - rec)) -le $((1000 + ${7:-0})) ] || bad "$name: received $rec, sent $sent"
    [ "$mal" -le 2 ] || bad "$name: $mal malformed lines (a torn line is at most the first, from before the reader)"
  fi
}

# run_bridge N LOSS_RATE [ENV...]: one bridge run into every sink; leaves the
# checkers' lines in $run/*.out and the bridge's stderr in $run/err.
run_bridge() {
  local n=$1 loss=$2; shift 2
  rm -rf "$run" && mkdir -p "$run"
  mkfifo "$run/hid.fifo" "$run/can.fifo" "$run/json.fifo"
  write_board "$run/board" "$loss"
  "$check_bin" hid "$run/hid.fifo" > "$run/hid.out" & local c1=$!
  "$check_bin" can "$run/can.fifo" > "$run/can.out" & local c2=$!
  "$check_bin" json "$run/json.fifo" > "$run/json.out" & local c3=$!
  # The FIFOs' readers are waiting in open(): the bridge's non-blocking opens find them.
  sleep 0.2
  env "$@" "$bridge" --board "$run/board" --fast --frames "$n" --view json --stats \
    > "$run/json.fifo" 2> "$run/err" &
  bpid=$!
  "$check_bin" opengloves "$run/og.pty" > "$run/og.out" & local c4=$!
  if [ "${sample:-0}" = 1 ]; then
    : > "$run/samples"
    while kill -0 $bpid 2>/dev/null; do
      r=$(sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\).*/\1/p' /proc/$bpid/status 2>/dev/null)
      d=$(ls /proc/$bpid/fd 2>/dev/null | wc -l)
      [ -n "$r" ] && echo "$(date +%s.%N) $r $d" >> "$run/samples"
      sleep 1
    done
  fi
  wait $bpid; brc=$?
  wait $c1 $c2 $c3 $c4
}

judge_all() {
  local e=$run/err
  judge json "$(cat "$run/json.out")" "$(sink_stat "$e" JSON sent)" \
    "$(sink_stat "$e" JSON dropped)" "$(sink_stat "$e" JSON errors)" "${1:-1}"
  judge hid "$(cat "$run/hid.out")" "$(sink_stat "$e" hid sent)" "$(sink_stat "$e" hid dropped)" \
    "$(sink_stat "$e" hid errors)" 1
  judge can "$(cat "$run/can.out")" "$(sink_stat "$e" can sent)" \
    "$(sink_stat "$e" can dropped)" "$(sink_stat "$e" can errors)" 1
  # Lines the sink flushed from the PTY unread (it saw no reader) count as dropped.
  local og_discarded
  og_discarded=$(grep -E '^sink opengloves' "$e" | sed -n -E 's/.*\(([0-9]+) unread lines discarded\).*/\1/p' | grep . || echo 0)
  judge opengloves "$(cat "$run/og.out")" "$(sink_stat "$e" opengloves sent)" \
    "$(($(sink_stat "$e" opengloves dropped) + og_discarded))" "$(sink_stat "$e" opengloves errors)" 0 "$og_discarded"
}

if [ $soak = 1 ]; then
  echo "=== soak: $frames frames, every sink ($build)"
  run=$work/soak sample=1
  t0=$(date +%s.%N)
  run_bridge "$frames" 0.0001
  t1=$(date +%s.%N)
  sample=0
  [ $brc = 0 ] || bad "bridge exit $brc: $(tail -3 "$run/err")"
  grep -E '^(source|sink|pipeline)' "$run/err"
  judge_all
  poses=$(sed -n -E 's/^pipeline: poses ([0-9]+).*/\1/p' "$run/err")
  [ "$poses" = "$frames" ] || bad "pipeline made $poses poses, not $frames"
  losses=$(sed -n -E 's/^source: .*losses ([0-9]+).*/\1/p' "$run/err")
  [ "${losses:-0}" -gt 0 ] || bad "the glove was never lost"
  awk -v t="$(echo "$t1 - $t0" | bc)" -v n="$frames" 'BEGIN { printf "  %d frames in %.1f s: %.0f frames/s\n", n, t, n / t }'
  nsamp=$(wc -l < "$run/samples")
  if [ "$nsamp" -ge 5 ]; then
    # From 20 % of the run on (the sinks and the OpenGloves reader are all open by then).
    # Under ASan freed memory stays in its quarantine (256 MiB by default), so
    # RSS grows without a leak: there only the descriptors are judged.
    asan=0; ldd "$bridge" | grep -q libasan && asan=1
    # Descriptors from half the run on (a slow ASan start opens the sinks late).
    awk -v asan=$asan -v n="$nsamp" 'NR == int(n * 0.2) + 1 { r0 = $2 } NR == int(n * 0.5) + 1 { dmin = dmax = $3 }
      NR > int(n * 0.5) { if ($3 < dmin) dmin = $3; if ($3 > dmax) dmax = $3 }
      NR > int(n * 0.2) { if ($2 > rmax) rmax = $2; rl = $2 }
      END { printf "  RSS at 20%%: %d KiB, last: %d KiB, max: %d KiB; fds %d..%d (%d samples)\n", r0, rl, rmax, dmin, dmax, n;
            exit !((asan || rl - r0 <= 1024) && dmin == dmax) }' "$run/samples" &&
      ok "RSS and fds flat" || bad "RSS or fds grew (samples above)"
  else
    echo "  (only $nsamp RSS samples: the run was too short to judge growth)"
  fi
  [ $fail = 0 ] && ok "soak: every sink's sequence checks"
fi

if [ "$fault_frames" -gt 0 ]; then
  if [ ! -f "$shim" ] || ldd "$bridge" | grep -q libasan; then
    echo "=== faults: skipped (no shim, or an ASan build: run them with build/sim-release)"
  else
    echo "=== faults: $fault_frames frames per run, every 7th write fails"
    declare -A errno_of=([EAGAIN]=11 [EIO]=5 [ENOSPC]=28 [EPIPE]=32)
    # How each sink's descriptor shows in /proc/self/fd.
    declare -A match_of=([json]=json.fifo [hid]=hid.fifo [can]=can.fifo [opengloves]=/dev/ptmx)
    for sink in json hid can opengloves; do
      for e in EAGAIN EIO ENOSPC EPIPE; do
        # SOAK_SKIP_FAULTS="opengloves-EAGAIN ...": runs left out, said as such.
        case " ${SOAK_SKIP_FAULTS:-} " in *" $sink-$e "*) echo "skipped: $sink $e (SOAK_SKIP_FAULTS)"; continue ;; esac
        run=$work/fault-$sink-$e
        before=$fail
        run_bridge "$fault_frames" 0.001 LD_PRELOAD="$shim" GB_FAULT_MATCH="${match_of[$sink]}" \
          GB_FAULT_ERRNO="${errno_of[$e]}" GB_FAULT_EVERY=7 > "$run.log" 2>&1
        n=$(sed -n -E 's/^fault_shim: ([0-9]+) faults.*/\1/p' "$run/err")
        {
          [ $brc = 0 ] || bad "$sink $e: bridge exit $brc: $(tail -2 "$run/err")"
          [ "${n:-0}" -gt 0 ] || bad "$sink $e: no fault injected"
          # EIO and EPIPE close the JSON sink (stdout is gone); the rest go on.
          if [ $sink = json ] && { [ $e = EIO ] || [ $e = EPIPE ]; }; then
            grep -q "stdout is closed" "$run/err" || bad "json $e: the sink did not say it stops"
          fi
          judge_all 0
        } > "$run.judge"
        if [ $fail = $before ]; then ok "$sink $e: $n faults, every sequence checks"; else cat "$run.judge"; fi
      done
    done
  fi
  # ENOSPC for real: stdout on /dev/full (counted, retried; the other sinks go on).
  run=$work/full
  rm -rf "$run" && mkdir -p "$run" && mkfifo "$run/hid.fifo" "$run/can.fifo"
  write_board "$run/board" 0
  "$check_bin" hid "$run/hid.fifo" > "$run/hid.out" & c1=$!
  "$check_bin" can "$run/can.fifo" > "$run/can.out" & c2=$!
  sleep 0.2
  "$bridge" --board "$run/board" --fast --frames 5000 --view json --stats > /dev/full 2> "$run/err"
  brc=$?
  wait $c1 $c2
  errs=$(sink_stat "$run/err" JSON errors)
  if [ $brc = 0 ] && [ "${errs:-0}" -ge 5000 ] && grep -q "received 5000 " "$run/hid.out"; then
    ok "stdout on /dev/full: $errs errors counted, hid still got 5000"
  else
    bad "stdout on /dev/full: exit $brc, json errors ${errs:-?}, hid: $(cat "$run/hid.out")"
  fi
fi

if [ "$kills" -gt 0 ]; then
  echo "=== kill -9 during $kills model writes"
  m=$work/model/m.gbm
  mkdir -p "$work/model"
  "$writer" "$m" once || bad "model writer failed"
  torn=0 a=0 b=0
  for ((i = 0; i < kills; i++)); do
    "$writer" "$m" loop & w=$!
    sleep "0.0$((RANDOM % 30))"
    kill -9 $w; wait $w 2>/dev/null
    if cmp -s "$m" "$m.a"; then a=$((a + 1))
    elif cmp -s "$m" "$m.b"; then b=$((b + 1))
    else torn=$((torn + 1)); cp "$m" "$work/torn-$i"; fi
  done
  left=$(find "$work/model" -name '.m.gbm.*' | wc -l)
  echo "  $kills kills: file was model A $a times, model B $b times, torn $torn; temp files left by the kills: $left"
  [ $torn = 0 ] && [ $a -gt 0 ] && [ $b -gt 0 ] && ok "never a torn model file" || bad "torn model files (or the writer never got to write)"
  "$bridge" --board "$top/boards/sim.board" --model "$m" --frames 10 --fast --view none ||
    bad "the bridge does not load the last model written"
fi

[ $fail = 0 ] && echo "soak: all checks passed" || echo "soak: FAILURES above"
exit $fail
