#!/usr/bin/env bash
# Runs the bridge as a user would and checks what it prints.
set -euo pipefail
bin=$1 board=$2 data=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bin" --board "$board" --frames 150 --fast --view json > "$tmp/out.jsonl"
python3 - "$tmp/out.jsonl" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
assert len(lines) == 150, f"expected 150 poses, got {len(lines)}"
poses = [json.loads(l) for l in lines]
assert [p["seq"] for p in poses] == list(range(150)), "frame counter is not consecutive"
for p in poses:
    assert len(p["angles"]) == 15, p
    # The shipped model: one trajectory per object, MOTION/OBJECT (PROVENANCE.md).
    assert set(p["ratios"]) == {"grip/screwdriver", "harness/harness_tied",
                                "harness/harness_untied", "pinch/ziptie",
                                "scissors/scissors"}, p["ratios"]
    assert abs(sum(p["ratios"].values()) - 1) < 1e-3, p["ratios"]
# The synthetic hand closes into a grip during the first second.
assert max(p["angles"]["index_pip"] for p in poses[:75]) > 40, "the hand never closed"
print("main job: 150 poses, consecutive, 15 angles and 5 ratios each")
PY

# A bad model file is refused with its line, and nothing runs.
printf 'glovebridge-model 1\nname x\nmethod sideways\n' > "$tmp/bad.gbm"
if "$bin" --board "$board" --model "$tmp/bad.gbm" --frames 1 --fast 2> "$tmp/err"; then
  echo "a bad model was accepted"; exit 1
fi
grep -q "bad.gbm:3: method must be mixed, baseline or natural" "$tmp/err" || { cat "$tmp/err"; exit 1; }

# --play a real recording when the shared data is there.
if [ -f "$data/S1_screwdriver.csv" ]; then
  "$bin" --board "$board" --play "$data/S1_screwdriver.csv" --fast --view json > "$tmp/play.jsonl"
  n=$(wc -l < "$tmp/play.jsonl")
  [ "$n" -gt 500 ] || { echo "--play produced only $n poses"; exit 1; }
  echo "--play S1_screwdriver.csv: $n poses"
fi
echo "main job checks passed"
