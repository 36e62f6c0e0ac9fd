#!/usr/bin/env bash
# The figures a refactor must not change (docs/CONTRIBUTING.md): runs the same
# `glovectl eval --json` commands with the glovectl built in TREE and writes
# their JSON into OUT. Run it on the tree before a change and after, then
# `diff -r OUT_BEFORE OUT_AFTER`: a behaviour-free change leaves every file
# byte for byte the same. Issue 16 (2026-12-20): the vocab2 merge (1a85c26)
# against its first parent, 10 of 10 files equal. Issue 25 (2026-12-24): the
# second renovation (branch reno, every step) against main, 10 of 10 equal. The
# two trees must read the same data folder: the noise of cv-paper-noise2 is
# seeded from each trial's file path (evaluation/src/playback.cpp trial_seed),
# so /work/shared/data and /work/wt/shared/data give other noise. About 30 s
# on 2 cores.
# usage: scripts/eval-snapshot.sh TREE OUT   (TREE built with the sim-release preset)
set -euo pipefail
tree=$(cd "$1" && pwd) out=$2
g=$tree/build/sim-release/host_tools/glovectl/glovectl
[ -x "$g" ] || { echo "eval-snapshot: $g is not built (cmake --build --preset sim-release --target glovectl)" >&2; exit 2; }
data=$(cd "$tree/.." && pwd)/shared/data
wh=$data/west-hogan-r2g
gd=$data/graspdb14-cyberglove
mkdir -p "$out"
failed=0
run() {
  local name=$1
  shift
  if ! (cd "$tree" && "$g" eval "$@" --json) >"$out/$name.json" 2>"$out/$name.err"; then
    echo "eval-snapshot: $name failed: $(tail -1 "$out/$name.err")" >&2
    failed=1
  fi
}
for m in paper paper-points baseline linear equal-split default; do
  run "cv-$m" --data "$wh" --method "$m" --cross-validate subject
done
run cv-paper-noise2 --data "$wh" --method paper --noise 2 --cross-validate subject
run cv-default-calib --data "$wh" --method default --cross-validate subject --calibration-trial 1
run cross-default --fit-data "$wh" --data "$gd" --method default
run model-default --model firmware/model/default/default.gbm --data "$wh"
exit $failed
