#!/usr/bin/env bash
# docs/ACCURACY.md's "Off the training lab" table (issue 28): every method
# scored on sources it was not fitted on. Fitted on west-hogan-r2g (as
# `glovectl fit` with the same options: glovectl's defaults are the shipped
# model's), scored on graspdb14-cyberglove (another lab's CyberGlove) and on
# manipnet-mocap read from its BVH originals (optical markers, the BVH reader);
# then leave one source out: fitted on the other two together. West's own row
# is leave-one-subject-out, the held-out subject's trial 1 its calibration.
# RMS degrees over 14 joints (thumb CMC left out) and 15. One JSON per run in
# OUT, the Markdown tables on stdout. About 40 s on 2 cores.
#
#   host_tools/evaluation/scripts/cross_source_table.sh [GLOVECTL] [DATA] [OUT] [-- EXTRA...]
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
glovectl=${1:-$top/build/sim-release/host_tools/glovectl/glovectl}
data=${2:-$top/../shared/data}
out=${3:-$top/build/accuracy-cross-source}
shift $(($# < 3 ? $# : 3))
[ "${1:-}" = -- ] && shift
extra=("$@")  # options for every run (the default's, when choosing them)
mkdir -p "$out"
wh=$data/west-hogan-r2g gd=$data/graspdb14-cyberglove mn=$data/manipnet-mocap/source
methods=(default equal-split paper linear)
ev() {  # name, then glovectl eval arguments
  local name=$1
  shift
  timeout 600 "$glovectl" eval "$@" "${extra[@]}" --json > "$out/$name.json"
}
for m in "${methods[@]}"; do
  ev "$m-west" --data "$wh" --method "$m" --cross-validate subject --calibration-trial 1 &
  ev "$m-graspdb14" --fit-data "$wh" --data "$gd" --method "$m"
  wait
  ev "$m-mocap" --fit-data "$wh" --data "$mn" --method "$m" &
  ev "$m-graspdb14-loso" --fit-data "$wh" --fit-data "$mn" --data "$gd" --method "$m"
  wait
  ev "$m-mocap-loso" --fit-data "$wh" --fit-data "$gd" --data "$mn" --method "$m"
done
python3 - "$out" "${methods[@]}" <<'PY'
import json, math, os, sys
out, methods = sys.argv[1], sys.argv[2:]
def load(name):
    return json.load(open(os.path.join(out, name + ".json")))
def rms(j, names):
    v = [j["joint_rms_deg"][n] for n in names]
    return math.sqrt(sum(x * x for x in v) / len(v))
F = ["index", "middle", "ring", "little"]
groups = [("finger MCP/PIP", [f + s for f in F for s in ("_mcp", "_pip")]),
          ("DIP", [f + "_dip" for f in F]), ("thumb MCP/IP", ["thumb_mcp", "thumb_ip"])]
rows = [("west-hogan-r2g, new user (by subject, calibration trial 1)", "west"),
        ("graspdb14-cyberglove, fitted on west-hogan-r2g", "graspdb14"),
        ("manipnet-mocap (BVH reader), fitted on west-hogan-r2g", "mocap"),
        ("graspdb14-cyberglove, fitted on west-hogan-r2g + manipnet-mocap", "graspdb14-loso"),
        ("manipnet-mocap (BVH reader), fitted on west-hogan-r2g + graspdb14", "mocap-loso")]
print("| scored on | " + " | ".join(f"`{m}`" for m in methods) + " |")
print("|---|" + "---|" * len(methods))
for label, key in rows:
    cells = []
    for m in methods:
        j = load(f"{m}-{key}")
        cells.append(f"{j['rms14_deg']:.2f} ({j['overall_rms_deg']:.2f})")
    print(f"| {label} | " + " | ".join(cells) + " |")
print()
print("| source, group (14 joints) | " + " | ".join(f"`{m}`" for m in methods) + " |")
print("|---|" + "---|" * len(methods))
for label, key in rows[1:3]:
    for g, names in groups:
        print(f"| {key}, {g} | " + " | ".join(f"{rms(load(f'{m}-{key}'), names):.2f}" for m in methods) + " |")
PY
