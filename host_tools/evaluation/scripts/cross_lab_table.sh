#!/usr/bin/env bash
# Reproduces docs/ACCURACY.md's "Across labs" table: every method fitted on all
# of west-hogan-r2g (as `glovectl fit` with the same options) and scored on the
# second lab's graspdb14-cyberglove, without and with a user range calibration
# from each person's first trial (its first 2 s of sensor readings; never its
# angles). One JSON per run in OUT, a Markdown table on stdout. Under a minute.
#
#   host_tools/evaluation/scripts/cross_lab_table.sh [GLOVECTL] [FIT] [TEST] [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
glovectl=${1:-$top/build/sim-release/host_tools/glovectl/glovectl}
fit=${2:-$top/../shared/data/west-hogan-r2g}
test=${3:-$top/../shared/data/graspdb14-cyberglove}
out=${4:-$top/build/accuracy-cross-lab}
mkdir -p "$out"
echo "| method | calibration | 14 joints | 15 joints | MCP | PIP | DIP | thumb |"
echo "|---|---|---|---|---|---|---|---|"
for method in equal-split linear paper default; do
  for cal in none open open-span; do
    case $cal in
      none) extra=() ;;
      open) extra=(--user-range 2) ;;
      open-span) extra=(--user-range 2 --user-range-gain) ;;
    esac
    # --clamp: the paper's cubics held inside their fitted range, as shipped;
    # the default with one trajectory per object, as shipped (PROVENANCE.md).
    # The others with one trajectory per motion label, as measured before
    # glovectl's default became the shipped one (issue 25 must-hold 4).
    if [ "$method" = default ]; then extra+=(--label-source variant); else extra+=(--label-source column); fi
    "$glovectl" eval --fit-data "$fit" --data "$test" --method "$method" --clamp \
      "${extra[@]}" --json > "$out/$method-$cal.json"
    python3 - "$out/$method-$cal.json" "$method" "$cal" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); g = d["group_rms_deg"]
print(f"| `{sys.argv[2]}` | {sys.argv[3]} | {d['rms14_deg']:.2f} | {d['overall_rms_deg']:.2f} | "
      f"{g['mcp']:.2f} | {g['pip']:.2f} | {g['dip']:.2f} | {g['thumb']:.2f} |")
PY
  done
done
