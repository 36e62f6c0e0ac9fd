#!/usr/bin/env bash
# Runs the inputs and outputs test suites ROUNDS times in a row (default 20)
# while stress-ng loads every CPU, the disk and memory, and counts the rounds
# that passed. A test that only passes on an idle machine (a sleep instead of an
# event, a short deadline) fails here. Exit 0 only if every round passed.
# usage: scripts/stress_suites.sh [ROUNDS] [BUILD_DIR]   (BUILD_DIR is built already)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-20}
build=${2:-$top/build/sim-release}
jobs=$(nproc)
command -v stress-ng >/dev/null || { echo "stress_suites: stress-ng missing (scripts/install-deps.sh)"; exit 2; }
log=$(mktemp -d)
keep=$build/stress-logs  # the logs of failed rounds stay here
rm -rf "$keep" && mkdir -p "$keep"
# One CPU hog per core, one sync-heavy I/O worker and one memory worker: the
# suites' threads, PTYs and sockets then get the CPU late, as on a busy CI host.
stress-ng --cpu "$jobs" --io 1 --vm 1 --vm-bytes 64M --timeout "$((rounds * 120))s" --quiet &  # a backstop if this script is killed hard
load=$!
trap 'kill "$load" 2>/dev/null; wait "$load" 2>/dev/null; rm -rf "$log"' EXIT
trap 'exit 143' TERM INT  # so the EXIT trap stops the load when `timeout` ends us
passed=0
t0=$(date +%s)
for ((i = 1; i <= rounds; i++)); do
  # The gtest cases of tests/inputs carry the label "inputs"; the outputs suite
  # and the inputs CLI check are named by prefix.
  if ctest --test-dir "$build" -j "$jobs" -L '^inputs$' --output-on-failure >"$log/in.$i" 2>&1 &&
    ctest --test-dir "$build" -j "$jobs" -R '^(outputs\.|inputs_)' --output-on-failure >"$log/out.$i" 2>&1; then
    passed=$((passed + 1))
    echo "stress round $i: pass ($(($(date +%s) - t0)) s so far)"
  else
    echo "stress round $i: FAIL (logs: $keep/round-$i.*)"
    cp "$log/in.$i" "$keep/round-$i.inputs.log"
    [ -f "$log/out.$i" ] && cp "$log/out.$i" "$keep/round-$i.outputs.log"
    grep -h -E "Failed|\*\*\*|Failure|Expected|Which is|Actual" "$log/in.$i" "$log/out.$i" 2>/dev/null | head -40 || true
  fi
done
echo "stress: $passed/$rounds rounds of the inputs and outputs suites passed under stress-ng in $(($(date +%s) - t0)) s"
[ "$passed" -eq "$rounds" ]
