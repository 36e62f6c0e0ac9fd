#!/usr/bin/env bash
# CI stage: the inputs and outputs suites 20 times in a row under stress-ng load
# (scripts/stress_suites.sh), so a test that needs an idle machine fails here
# rather than at random later. Uses the sim-release build scripts/test.sh made.
# Time bound: 600 s (enforced by `timeout`; measured about 5-8 min on the busy
# 2-core CI host; one round is 3-5 s on an idle machine).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
t0=$(date +%s)
cmake --preset sim-release >/dev/null
cmake --build build/sim-release -j "$(nproc)"
timeout --kill-after=10 600 "$top/scripts/stress_suites.sh" 20 "$top/build/sim-release"
echo "--- 40-stress: $(($(date +%s) - t0)) s"
