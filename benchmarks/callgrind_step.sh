#!/usr/bin/env bash
# Instructions per estimator step, counted by callgrind (repeatable, unlike time).
# Usage: benchmarks/callgrind_step.sh BUILD_DIR [MOTIONS POINTS [clamp|noclamp [uniform|hand [paper|natural]]]]
set -euo pipefail
build=${1:-build/sim-release}
motions=${2:-3} points=${3:-32} clamp=${4:-noclamp} inputs=${5:-uniform} method=${6:-paper}
runner="$build/benchmarks/step_runner"
n=2000
out=$(mktemp)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" \
  --toggle-collect='glovebridge::core::Estimator::step*' \
  "$runner" "$n" "$motions" "$points" "$clamp" "$inputs" "$method" >/dev/null 2>&1
total=$(callgrind_annotate "$out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
echo "instructions per step ($method, $motions motions x $points points, $clamp, $inputs inputs): $((total / n))"
