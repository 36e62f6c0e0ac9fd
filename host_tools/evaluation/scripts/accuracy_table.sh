#!/usr/bin/env bash
# Reproduces every figure of docs/ACCURACY.md: leave-one-subject-out on the
# West/Hogan recordings, every method, sensor noise 0 and 2 degrees, then the
# pairing and labelling comparisons. Writes one JSON file per run into OUT and
# prints the Markdown tables. Takes about 6 minutes on this 2-core machine (release build).
#
#   host_tools/evaluation/scripts/accuracy_table.sh [GLOVECTL] [DATA] [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
glovectl=${1:-$top/build/sim-release/host_tools/glovectl/glovectl}
data=${2:-$top/../shared/data/west-hogan-r2g}
out=${3:-$top/build/accuracy}
mkdir -p "$out"

# The options the shipped default model is fitted with (firmware/model/default/PROVENANCE.md).
default_options=(--paper-model --clamp)  # the shipped model before the natural method

run() {  # name, then glovectl eval arguments
  local name=$1
  shift
  # These figures were measured with one trajectory per motion label and the
  # cubics unclamped, glovectl's defaults before issue 25 must-hold 4: said
  # here where a run does not choose them itself.
  [[ " $* " == *" --label-source "* ]] || set -- "$@" --label-source column
  [[ " $* " == *" --clamp "* ]] || set -- "$@" --no-clamp
  if [ ! -s "$out/$name.json" ]; then
    echo "glovectl eval --data DATA $* --cross-validate subject --json" >&2
    "$glovectl" eval --data "$data" "$@" --cross-validate subject --json > "$out/$name.json.tmp"
    mv "$out/$name.json.tmp" "$out/$name.json"
  fi
}

for noise in 0 2; do
  for method in equal-split baseline linear paper paper-points default; do
    extra=()
    [ "$method" = default ] && extra=("${default_options[@]}")
    run "$method-noise$noise" --method "$method" --noise "$noise" "${extra[@]}"
  done
done
# The reference (double) beside the core, and the open choices of METHOD.md.
run paper-reference --method paper --reference
run paper-time-reference --method paper --pairing time --reference
run paper-file-labels --method paper --label-source file
run baseline-file-labels --method baseline --label-source file
run linear-file-labels --method linear --label-source file
run default-clamp-time --method default --paper-model --clamp --pairing time --reference
run default-clamp --method default --paper-model --clamp
run default-dipfit --method default --paper-model --dip fit
run default-dipfit-clamp --method default --paper-model --dip fit --clamp
run paper-noise2-gain --method paper --noise 2 --gain-error 0.05 --offset-error 3
run linear-noise2-gain --method linear --noise 2 --gain-error 0.05 --offset-error 3

python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def load(name):
    with open(os.path.join(out, name + ".json")) as f:
        return json.load(f)
def num(v, pct=False):
    if v is None:
        return "-"
    return f"{100 * v:.1f} %" if pct else f"{v:.2f}"
methods = ["equal-split", "baseline", "linear", "paper", "paper-points", "default"]
for noise in (0, 2):
    print(f"\n#### Sensor noise {noise} degrees\n")
    first = load(f"linear-noise{noise}")
    motions = sorted(first["motion_rms_deg"])
    head = ["method", "overall RMS", "overall MAE", "MCP", "PIP", "DIP", "thumb"] + motions + ["dominant"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for m in methods:
        r = load(f"{m}-noise{noise}")
        g = r["group_rms_deg"]
        row = [f"`{m}`", num(r["overall_rms_deg"]), num(r["overall_mae_deg"]), num(g["mcp"]),
               num(g["pip"]), num(g["dip"]), num(g["thumb"])]
        row += [num(r["motion_rms_deg"].get(k)) for k in motions]
        row.append(num(r["dominant_motion_accuracy"], pct=True))
        print("| " + " | ".join(row) + " |")
print("\n#### Per joint, RMS, no noise\n")
names = ["thumb_cmc", "thumb_mcp", "thumb_ip", "index_mcp", "index_pip", "index_dip", "middle_mcp",
         "middle_pip", "middle_dip", "ring_mcp", "ring_pip", "ring_dip", "little_mcp", "little_pip",
         "little_dip"]  # the joint CSV order
print("| joint | " + " | ".join(methods) + " |")
print("|" + "---|" * (len(methods) + 1))
for j in names:
    print(f"| {j} | " + " | ".join(num(load(f"{m}-noise0")["joint_rms_deg"][j]) for m in methods) + " |")
print("\n#### Per fold (held-out subject), overall RMS, no noise\n")
folds = [f["name"] for f in load("linear-noise0")["folds"]]
print("| method | " + " | ".join(folds) + " | mean |")
print("|" + "---|" * (len(folds) + 2))
for m in methods:
    r = load(f"{m}-noise0")
    print(f"| `{m}` | " + " | ".join(num(f["overall_rms_deg"]) for f in r["folds"]) +
          f" | {num(r['overall_rms_deg'])} |")
print("\n#### Variants (no noise unless named)\n")
print("| run | overall RMS | MCP | PIP | DIP | thumb | dominant |")
print("|---|---|---|---|---|---|---|")
for name in ["paper-noise0", "paper-reference", "paper-time-reference", "paper-file-labels",
             "baseline-file-labels", "linear-file-labels", "default-clamp", "default-clamp-time",
             "default-dipfit", "default-dipfit-clamp", "paper-noise2-gain", "linear-noise2-gain"]:
    r = load(name)
    g = r["group_rms_deg"]
    print(f"| {name} | {num(r['overall_rms_deg'])} | {num(g['mcp'])} | {num(g['pip'])} | "
          f"{num(g['dip'])} | {num(g['thumb'])} | {num(r['dominant_motion_accuracy'], pct=True)} |")
PY
