#!/usr/bin/env bash
# Instructions per whole frame of the bridge (tests/bridge/frame_rig.hpp: the
# shipped model, every sink: JSON lines, HID, CAN log, OpenGloves on a PTY),
# counted by callgrind in user space (the kernel's side of each write is not
# counted: valgrind sees only the process), in total and by stage (inclusive).
# Usage: benchmarks/callgrind_frame.sh [BUILD_DIR [FRAMES]]
set -euo pipefail
build=${1:-build/sim-release}
n=${2:-2000}
runner="$build/benchmarks/frame_runner"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/out" --toggle-collect='measured_turns*' \
  "$runner" "$work" "$n" >/dev/null 2>&1
callgrind_annotate --inclusive=yes --threshold=100 "$work/out" 2>/dev/null > "$work/annotated"
total=$(awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}' "$work/annotated")
echo "instructions per frame, all sinks: $((total / n))"
# stage LABEL FUNCTION: FUNCTION's inclusive count per frame (its lines in
# callgrind_annotate read "COUNT (PCT)  FILE:FUNCTION(ARGS) [OBJECT]").
stage() {
  local label=$1 fn=$2 c
  c=$(awk -v fn=":$fn(" 'index($0, fn) { gsub(",", "", $1); s += $1 } END { print s + 0 }' "$work/annotated")
  printf '  %-48s %8d\n' "$label" $((c / n))
}
stage "source read (frames from memory)" "glovebridge::bridge::testing::(anonymous namespace)::SweepSource::read"
stage "Estimator::step (shipped model)" "glovebridge::core::Estimator::step"
stage "pose conversion (to_pose)" "glovebridge::bridge::to_pose"
stage "JSON lines sink: publish" "glovebridge::hal::outputs::JsonLinesSink::publish"
stage "HID sink: publish" "glovebridge::hal::outputs::HidSink::publish"
stage "HID sink: poll" "glovebridge::hal::outputs::HidSink::poll"
stage "CAN sink: publish" "glovebridge::hal::outputs::CanSink::publish"
stage "CAN sink: poll" "glovebridge::hal::outputs::CanSink::poll"
stage "OpenGloves sink: publish" "glovebridge::hal::outputs::OpenGlovesSink::publish"
stage "OpenGloves sink: poll" "glovebridge::hal::outputs::OpenGlovesSink::poll"
