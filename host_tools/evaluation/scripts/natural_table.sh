#!/usr/bin/env bash
# Reproduces the figures of docs/ACCURACY.md's "The natural method" section:
# new user (leave-one-subject-out with a user calibration from trial 1, scored
# on trials 2-4), personal models (leave-one-trial-out within each subject),
# ablations, and the still-hand / movement response. One JSON per run in OUT,
# Markdown tables on stdout. About 12 minutes on this 2-core machine.
#
#   host_tools/evaluation/scripts/natural_table.sh [GLOVECTL] [DATA] [OUT]
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
glovectl=${1:-$top/build/sim-release/host_tools/glovectl/glovectl}
data=${2:-$top/../shared/data/west-hogan-r2g}
out=${3:-$top/build/accuracy-natural}
mkdir -p "$out"

run() {  # name, then glovectl eval arguments
  local name=$1
  shift
  if [ ! -s "$out/$name.json" ]; then
    echo "glovectl eval --data DATA $* --json" >&2
    "$glovectl" eval --data "$data" "$@" --json > "$out/$name.json.tmp"
    mv "$out/$name.json.tmp" "$out/$name.json"
  fi
}

# Issue 8's protocols. Motions come from the `motion` column with each object
# as a variant of its motion (--label-source variant: the harness tied and
# untied are two trajectories of `harness`), and every score is by motion.
# --prior-blend 0.2: the tables of docs/ACCURACY.md's "The natural method" were
# measured with the default of 2026-12-23; the shipped blend is 0.85 since
# issue 28 ("Off the training lab"; a personal model is not blended).
new_user=(--cross-validate subject --calibration-trial 1 --label-source variant --prior-blend 0.2)
personal=(--cross-validate trial --label-source variant --prior-blend 0.2)
jobs=()
batch() {  # runs its jobs two at a time (the machine has two cores); any failure stops it
  local pids=() job pid
  for job in "${jobs[@]}"; do
    eval "run $job" &
    pids+=($!)
    if [ ${#pids[@]} -eq 2 ]; then
      for pid in "${pids[@]}"; do wait "$pid"; done
      pids=()
    fi
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
  jobs=()
}
for noise in 0 2; do
  for method in baseline linear paper default; do
    # paper unclamped, as measured before --clamp became glovectl's default.
    clamp=; [ "$method" = paper ] && clamp=--no-clamp
    jobs+=("user-$method-noise$noise --method $method --noise $noise $clamp ${new_user[*]}")
  done
  for method in linear paper default; do
    clamp=; [ "$method" = paper ] && clamp=--no-clamp
    jobs+=("personal-$method-noise$noise --method $method --noise $noise $clamp ${personal[*]}")
  done
done
# Nested cross-validation (the grid of default_tune_grid), by the inner RMS
# and by the inner share of late frames naming the wrong motion.
jobs+=("user-default-tuned --method default --tune ${new_user[*]}")
jobs+=("personal-default-tuned --method default --tune ${personal[*]}")
jobs+=("user-default-tuned-dominant --method default --tune --tune-by dominant ${new_user[*]}")
jobs+=("personal-default-tuned-dominant --method default --tune --tune-by dominant ${personal[*]}")
# A session: each subject's trials back to back without a reset.
jobs+=("user-default-continuous --method default --continuous ${new_user[*]}")
jobs+=("personal-default-continuous --method default --continuous ${personal[*]}")
jobs+=("user-default-tuned-dominant-continuous --method default --tune --tune-by dominant --continuous ${new_user[*]}")
# Without the user calibration (the population's trajectories), every trial scored.
jobs+=("user-default-nocal --method default --cross-validate subject --label-source variant --prior-blend 0.2")
jobs+=("user-linear-nocal --method linear --cross-validate subject --label-source column")
# Ablations: what each part adds (no noise; smoothing also with 2 degrees).
for p in user personal; do
  if [ "$p" = user ]; then cv="${new_user[*]}"; else cv="${personal[*]}"; fi
  jobs+=("$p-no-smooth --method default --no-smooth $cv")
  jobs+=("$p-no-smooth-noise2 --method default --no-smooth --noise 2 $cv")
  jobs+=("$p-no-mix-filter --method default --no-mix-filter $cv")
  jobs+=("$p-no-range --method default --no-range $cv")
  jobs+=("$p-one-map --method default --lambda-motion 1e6 $cv")
  jobs+=("$p-no-reset --method default --mix-reset 0 $cv")
  jobs+=("$p-no-reset-continuous --method default --mix-reset 0 --continuous $cv")
  jobs+=("$p-fast-filter --method default --mix-sigma 50 --mix-stay 0.99 --mix-reset 0 $cv")
  jobs+=("$p-fast-filter-continuous --method default --mix-sigma 50 --mix-stay 0.99 --mix-reset 0 --continuous $cv")
  jobs+=("$p-no-squares --method default --no-squares $cv")
  jobs+=("$p-variant-maps --method default --variant-maps $cv")
  jobs+=("$p-reference --method default --reference $cv")
done
jobs+=("user-default-column --method default --cross-validate subject --calibration-trial 1 --label-source column --prior-blend 0.2")
jobs+=("personal-default-column --method default --cross-validate trial --label-source column")
batch
if [ ! -s "$out/response.json" ]; then
  "$glovectl" response --data "$data" --json > "$out/response.json"
fi

python3 - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]
def load(name):
    with open(os.path.join(out, name + ".json")) as f:
        return json.load(f)
def no_cmc(j):  # RMS over the 14 joints but thumb_cmc, from the fold-mean joint RMS
    v = [r for k, r in j["joint_rms_deg"].items() if k != "thumb_cmc"]
    return math.sqrt(sum(x * x for x in v) / len(v))
def num(v, pct=False):
    if v is None:
        return "-"
    return f"{100 * v:.1f} %" if pct else f"{v:.2f}"
def row(label, j):
    g = j["group_rms_deg"]
    return (f"| {label} | {num(j['overall_rms_deg'])} | {num(no_cmc(j))} | {num(g['mcp'])} | "
            f"{num(g['pip'])} | {num(g['dip'])} | {num(g['thumb'])} | "
            f"{num(j.get('dominant_motion_accuracy'), True)} |")
head = "| method | 15 joints | 14 (no thumb_cmc) | MCP | PIP | DIP | thumb | dominant |\n|---|---|---|---|---|---|---|---|"
# The runs without noise beyond the methods: (label, name after "user-" or
# "personal-"); the tuned session is run for the new user only (the jobs above).
extra_rows = [("`default --tune`", "default-tuned"),
              ("`default --tune --tune-by dominant`", "default-tuned-dominant"),
              ("`default --continuous`", "default-continuous"),
              ("`default --tune --tune-by dominant --continuous`", "default-tuned-dominant-continuous"),
              ("`default`, motions without variants", "default-column")]
def table(scheme, title, methods, noise):
    print(f"\n#### {title}, noise {noise} deg\n")
    print(head)
    for m in methods:
        print(row(f"`{m}`", load(f"{scheme}-{m}-noise{noise}")))
    if noise == 0:
        for label, name in extra_rows:
            if scheme == "user" or name != "default-tuned-dominant-continuous":
                print(row(label, load(f"{scheme}-{name}")))
for noise in (0, 2):
    table("user", "New user (leave-one-subject-out, calibration trial 1, scored on trials 2-4)",
          ("baseline", "linear", "paper", "default"), noise)
    table("personal", "Personal model (leave-one-trial-out within each subject)",
          ("linear", "paper", "default"), noise)
print("\n#### Without the user calibration (leave-one-subject-out, every trial scored), noise 0\n")
print(head)
print(row("`linear`", load("user-linear-nocal")))
print(row("`default`", load("user-default-nocal")))
print("\n#### Ablations of `default` (no noise unless named)\n")
print("| variant | new user | personal |\n|---|---|---|")
for name, label in [("noise0", "the method as shipped"), ("no-smooth", "no smoothing"),
                    ("no-smooth-noise2", "no smoothing, 2 deg noise"),
                    ("no-mix-filter", "inverse-distance mix (eq. 5), no filter"),
                    ("no-range", "no fitted ranges (anatomical limits only)"),
                    ("one-map", "one map for every motion (lambda-motion 1e6)"),
                    ("no-reset", "no open-hand reset"),
                    ("no-reset-continuous", "no open-hand reset, in a session (--continuous)"),
                    ("fast-filter", "the filter before (sigma 50, stay 0.99, no reset)"),
                    ("fast-filter-continuous", "the filter before, in a session"),
                    ("no-squares", "affine maps (--no-squares)"),
                    ("variant-maps", "a map per variant (--variant-maps)"),
                    ("reference", "the double reference instead of the core")]:
    u = load("user-default-noise0" if name == "noise0" else f"user-{name}")
    p = load("personal-default-noise0" if name == "noise0" else f"personal-{name}")
    print(f"| {label} | {num(u['overall_rms_deg'])} ({num(u.get('dominant_motion_accuracy'), True)}) "
          f"| {num(p['overall_rms_deg'])} ({num(p.get('dominant_motion_accuracy'), True)}) |")
for name in ("user-default-tuned", "personal-default-tuned", "user-default-tuned-dominant",
             "personal-default-tuned-dominant"):
    from collections import Counter
    c = Counter(f["tuned"].split(" (")[0] for f in load(name)["folds"])
    print(f"\n{name}: " + "; ".join(f"{k} x{v}" for k, v in c.most_common()))
r = load("response")
print("\n#### Natural output (the shipped model, 75 Hz, 2 deg noise on a still hand)\n")
print("| figure | value |\n|---|---|")
for k in ("jitter_rms_deg", "jitter_rms_unsmoothed_deg", "step_frames_median", "step_frames_worst",
          "step_frames_whole_median", "step_frames_whole_worst", "movement_lag_frames"):
    print(f"| {k} | {r[k]:.3f} |" if isinstance(r[k], float) else f"| {k} | {r[k]} |")
PY
