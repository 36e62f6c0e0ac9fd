#!/usr/bin/env bash
# Round trip of glovectl record (issue 13):
#  1. real recordings played through the estimator are recorded as joint CSV;
#  2. glovectl fit reads those files and writes a model; glovectl eval scores it on them;
#  3. glovebridge --play plays a recorded file with that model;
#  4. its JSON lines recorded again give the same angles (within the JSON's 0.005 degrees),
#     and a recording with a bad line still writes the good ones and names the bad line.
set -euo pipefail
glovectl=$1 glovebridge=$2 board=$3 data=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir "$work/rec"
for s in S1 S2; do
  for pair in screwdriver:grip ziptie:pinch scissors:scissors harness_tied:harness; do
    "$glovectl" record --from play "$data/${s}_${pair%%:*}.csv" --out "$work/rec/${s}_${pair%%:*}.csv" \
      --motion "${pair##*:}" --frames 600
  done
done
head -1 "$work/rec/S1_scissors.csv" | grep -qx 't,thumb_cmc,thumb_mcp,thumb_ip,index_mcp,index_pip,index_dip,middle_mcp,middle_pip,middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip,trial,motion' \
  || fail "header is not the joint CSV format's"
[ "$(wc -l < "$work/rec/S1_scissors.csv")" -eq 601 ] || fail "600 frames expected"
"$glovectl" fit --data "$work/rec" --out "$work/m.gbm"
"$glovectl" eval --data "$work/rec" --model "$work/m.gbm" > "$work/eval.txt"
grep -q "dominant motion" "$work/eval.txt" || fail "eval did not score the recordings"
"$glovebridge" --board "$board" --play "$work/rec/S1_scissors.csv" --model "$work/m.gbm" --view json --fast \
  > "$work/play.jsonl" 2>/dev/null
n=$(wc -l < "$work/play.jsonl")
[ "$n" -gt 500 ] || fail "glovebridge --play gave $n poses"
# The JSON lines recorded again: same angles.
{ head -3 "$work/play.jsonl"; echo 'not json'; tail -n +4 "$work/play.jsonl"; } \
  | "$glovectl" record --from json - --out "$work/again.csv" 2> "$work/err.txt"
grep -q "stdin:4: not a JSON object (skipped)" "$work/err.txt" || fail "bad line not named: $(cat "$work/err.txt")"
python3 - "$work/play.jsonl" "$work/again.csv" <<'PY'
import csv, json, sys
names = ["thumb_cmc","thumb_mcp","thumb_ip","index_mcp","index_pip","index_dip","middle_mcp","middle_pip",
         "middle_dip","ring_mcp","ring_pip","ring_dip","little_mcp","little_pip","little_dip"]
poses = [json.loads(l) for l in open(sys.argv[1])]
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == len(poses), (len(rows), len(poses))
worst = max(abs(float(r[n]) - p["angles"][n]) for r, p in zip(rows, poses) for n in names)
t_err = max(abs(float(r["t"]) - (p["t"] - poses[0]["t"])) for r, p in zip(rows, poses))
assert worst < 0.005, worst
assert t_err < 1e-5, t_err
print(f"round trip: {len(rows)} poses, worst angle difference {worst:.4f} deg")
PY
echo "record round trip: ok"
