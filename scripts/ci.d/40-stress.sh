#!/usr/bin/env bash
# CI stage: the inputs and outputs suites 10 times in a row under stress-ng load
# (scripts/stress_suites.sh), so a test that needs an idle machine fails here
# rather than at random later. Uses the sim-release build scripts/test.sh made.
# Time bound: 600 s (enforced by `timeout`; measured about 5 min for 20 rounds on the busy
# 2-core CI host; one round is 3-5 s on an idle machine).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
t0=$(date +%s)
cmake --preset sim-release >/dev/null
cmake --build build/sim-release -j "$(nproc)"
# 10 rounds in CI keep the busy run inside its budget; the script default (20)
# is what docs/RELIABILITY.md reports, run by hand.
timeout --kill-after=10 600 "$top/scripts/stress_suites.sh" 10 "$top/build/sim-release"
echo "--- 40-stress: $(($(date +%s) - t0)) s"
