#!/usr/bin/env bash
# CI stage: the libFuzzer targets of tests/fuzz/ (model file, joint CSV, serial
# framer with every layout, candump lines, OpenGloves command lines), built with
# clang under ASan+UBSan and run 10 s each on seeds from the project's files
# (scripts/fuzz.sh). A crash or sanitizer report fails the stage.
# Time bound: 360 s in all, clang builds included (enforced by `timeout`;
# measured: the five clang builds take about 4 min on the busy 2-core host).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
t0=$(date +%s)
timeout --kill-after=10 360 "$top/scripts/fuzz.sh" 10
echo "--- 45-fuzz: $(($(date +%s) - t0)) s"
