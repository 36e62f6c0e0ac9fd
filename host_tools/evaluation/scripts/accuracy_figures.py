#!/usr/bin/python3
"""The figures of docs/ACCURACY.md's "Figures" section, from glovectl and glovebridge.

  error_per_joint.svg  RMS error per joint of equal-split, linear, paper (clamped) and
                       default, new user: `glovectl eval --cross-validate subject
                       --calibration-trial 1 --json`, the fold mean of each joint.
  heldout_trial.svg    true and estimated angles over one trial of a held-out subject:
                       the default model fitted (`glovectl fit`, shipped options) on the
                       six other subjects with the held-out subject's trial 1 as its user
                       calibration (the fold's own model), played through the simulated
                       glove by `glovebridge --play` (the shipped core at 75 Hz); linear
                       as glovectl fits it (affine least squares on the 100 Hz resampled
                       training frames), computed here because it is no core model.

`glovectl eval` reports no per-frame angles, hence the second path; the script checks it
against eval: the refitted model scored by `glovectl eval --model` on the held-out
subject's trials 2-4 must give the fold's RMS, and the linear map here the linear fold's.

Deterministic output (svg.hashsalt, no date) so that a rerun rewrites the same files.
Run through host_tools/evaluation/scripts/accuracy_figures.sh.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

JOINTS = ["thumb_cmc", "thumb_mcp", "thumb_ip",
          "index_mcp", "index_pip", "index_dip",
          "middle_mcp", "middle_pip", "middle_dip",
          "ring_mcp", "ring_pip", "ring_dip",
          "little_mcp", "little_pip", "little_dip"]
# The simulated glove's sensors (sim::sensors_from_joints): thumb MCP + IP, finger MCP + PIP.
SENSORS = [("thumb_mcp", "thumb_ip"), ("index_mcp", "index_pip"), ("middle_mcp", "middle_pip"),
           ("ring_mcp", "ring_pip"), ("little_mcp", "little_pip")]
# name, eval arguments, label in the figure
METHODS = [("equal-split", ["--method", "equal-split", "--label-source", "column"],
            "equal split (no fit)"),
           ("linear", ["--method", "linear", "--label-source", "column"], "linear"),
           # One trajectory per motion label, as measured before glovectl's
           # default became the shipped model's (issue 25 must-hold 4).
           ("paper", ["--method", "paper", "--clamp", "--label-source", "column"],
            "paper (clamped cubics)"),
           # The shipped configuration: one trajectory per object (PROVENANCE.md).
           ("default", ["--method", "default", "--label-source", "variant"],
            "default (shipped natural method)")]
PROTOCOL = ["--cross-validate", "subject", "--calibration-trial", "1"]
COLOURS = {"equal-split": "#9e9e9e", "linear": "#e69f00", "paper": "#56b4e9",
           "default": "#0a5fa8", "true": "#000000"}
PLAY_RATE_HZ = 75.0  # boards/sim.board: the simulated glove's rate
FIT_RATE_HZ = 100.0  # glovectl's --rate: trials resampled to 100 Hz for fitting and eval


def setup_matplotlib():
    plt.rcParams.update({
        "svg.fonttype": "none",        # text stays text: small files, no glyph paths
        "svg.hashsalt": "glovebridge",  # fixed element ids: a rerun gives the same file
        "font.size": 9,
        "axes.grid": True,
        "grid.alpha": 0.3,
    })


PREVIEW_DIR = None  # --png: also a PNG of each figure there, to look at


def save(fig, path):
    fig.savefig(path, format="svg", metadata={"Date": None, "Creator": None})
    if PREVIEW_DIR:
        base = os.path.splitext(os.path.basename(path))[0]
        fig.savefig(os.path.join(PREVIEW_DIR, base + ".png"), format="png", dpi=110)
    plt.close(fig)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), file=sys.stderr)
    return subprocess.run(cmd, check=True, **kw)


def eval_json(glovectl, data, args, out):
    """Always run (no cache: a figure never shows an older build's numbers); the JSON is
    kept in --work for reading."""
    res = run([glovectl, "eval", "--data", data] + args + ["--json"], stdout=subprocess.PIPE)
    with open(out + ".tmp", "wb") as f:
        f.write(res.stdout)
    os.replace(out + ".tmp", out)
    return json.loads(res.stdout)


# ---- recordings ---------------------------------------------------------------------

def read_csv(path):
    """Rows of a joint CSV as (header, list of dicts)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def trials_of(rows):
    """{trial number: (t array, joints array [n, 15])} of one file's rows."""
    out = {}
    for r in rows:
        out.setdefault(int(r["trial"]), []).append(r)
    res = {}
    for k, rs in out.items():
        t = np.array([float(r["t"]) for r in rs])
        j = np.array([[float(r[name]) for name in JOINTS] for r in rs])
        res[k] = (t, j)
    return res


def resample(t, joints, rate_hz, start=None):
    """Linear interpolation at start + k / rate (start: the trial's first time)."""
    t0 = t[0] if start is None else start
    n = int(math.floor((t[-1] - t0) * rate_hz + 1e-9)) + 1
    ts = t0 + np.arange(n) / rate_hz
    return ts, np.column_stack([np.interp(ts, t, joints[:, i]) for i in range(joints.shape[1])])


def sensors(joints):
    idx = {n: i for i, n in enumerate(JOINTS)}
    return np.column_stack([joints[:, idx[a]] + joints[:, idx[b]] for a, b in SENSORS])


def fit_linear(trials):
    """glovectl's `linear`: the 15 joints as an affine map of the 5 sensor sums, least
    squares over every training trial resampled to 100 Hz."""
    a, b = [], []
    for t, j in trials:
        _, js = resample(t, j, FIT_RATE_HZ)
        a.append(np.column_stack([sensors(js), np.ones(len(js))]))
        b.append(js)
    w, *_ = np.linalg.lstsq(np.vstack(a), np.vstack(b), rcond=None)
    return w


def apply_linear(w, joints):
    return np.column_stack([sensors(joints), np.ones(len(joints))]) @ w


def rms(err):
    return float(np.sqrt(np.mean(np.square(err))))


# ---- figure (a) -----------------------------------------------------------------------

def figure_error_per_joint(results, data_name, path):
    fig, ax = plt.subplots(figsize=(8.0, 7.4))
    n = len(METHODS)
    height = 0.8 / n
    y = np.arange(len(JOINTS))
    for i, (name, _, label) in enumerate(METHODS):
        r = results[name]
        vals = [r["joint_rms_deg"][j] for j in JOINTS]
        ax.barh(y + (i - (n - 1) / 2) * height, vals, height=height, color=COLOURS[name],
                label=f"{label}: {r['overall_rms_deg']:.2f} over 15 joints, "
                      f"{r['rms14_deg']:.2f} over 14")
    ax.set_yticks(y, JOINTS)
    ax.invert_yaxis()
    ax.set_xlabel("RMS joint-angle error (degrees), mean over the 7 held-out subjects")
    ax.set_title(f"Error per joint for a new user: {data_name}, leave-one-subject-out,\n"
                 "user calibration from trial 1, scored on trials 2-4, no sensor noise",
                 fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, fontsize=8,
              title="method: overall RMS (degrees)", title_fontsize=8)
    ax.grid(axis="y", visible=False)
    fig.tight_layout()
    save(fig, path)


# ---- figure (b) -----------------------------------------------------------------------

def play(glovebridge, board, model, recording, out):
    res = run([glovebridge, "--board", board, "--model", model, "--play", recording,
               "--fast", "--noise", "0", "--view", "json"],
              stdout=subprocess.PIPE)
    frames = [json.loads(line) for line in res.stdout.decode().splitlines() if line.strip()]
    if not frames:
        raise SystemExit("glovebridge --play gave no frames")
    with open(out, "w") as f:
        f.write(res.stdout.decode())
    return frames


def figure_trace(t, true, estimates, rms_of, joints, ratios, title, path, every):
    """One panel per joint (true, default, linear) and one of the default's motion mix."""
    fig, axes = plt.subplots(len(joints) + 1, 1, figsize=(8.0, 2.0 * len(joints) + 2.6),
                             sharex=True,
                             gridspec_kw={"height_ratios": [3] * len(joints) + [2]})
    idx = {n: i for i, n in enumerate(JOINTS)}
    sl = slice(None, None, every)
    x = t[sl] - t[0]
    for ax, joint in zip(axes, joints):
        k = idx[joint]
        ax.plot(x, true[sl, k], color=COLOURS["true"], lw=1.6, label="true (recorded)")
        for name, label, style, est in estimates:
            ax.plot(x, est[sl, k], color=COLOURS[name], lw=1.2, ls=style,
                    label=f"{label}: RMS {rms_of[name][joint]:.1f}")
        ax.set_ylabel(f"{joint}\n(degrees)")
        ax.legend(loc="lower right", fontsize=7)
    ax = axes[-1]
    styles = ["-", "--", "-.", ":"]
    for i, (motion, r) in enumerate(sorted(ratios.items())):
        ax.plot(x, np.asarray(r)[sl], lw=1.2, ls=styles[i % len(styles)], label=motion)
    ax.set_ylim(-0.05, 1.05)
    ax.set_ylabel("default's\nmotion mix\n(ratio)")
    ax.legend(loc="center right", fontsize=7, ncol=2)
    ax.set_xlabel("time from the trial's start (s)")
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    save(fig, path)


def heldout(args, results):
    data = args.data
    work = os.path.join(args.work, "heldout")
    shutil.rmtree(work, ignore_errors=True)
    for d in ("train", "calibration", "rest"):
        os.makedirs(os.path.join(work, d))
    folds = {f["name"]: f for f in results["default"]["folds"]}
    subject = args.subject
    if not subject:  # the subject whose default fold RMS is the median: a typical new user
        order = sorted(folds, key=lambda s: folds[s]["overall_rms_deg"])
        subject = order[len(order) // 2]
    files = sorted(f for f in os.listdir(data) if f.endswith(".csv"))
    train_trials, rest_trials = [], []
    test_file = f"{subject}_{args.object}.csv"
    if test_file not in files:
        raise SystemExit(f"{os.path.join(data, test_file)}: no such recording")
    for f in files:
        path = os.path.join(data, f)
        header, rows = read_csv(path)
        if not f.startswith(subject + "_"):
            os.symlink(os.path.abspath(path), os.path.join(work, "train", f))
            train_trials += list(trials_of(rows).values())
            continue
        write_csv(os.path.join(work, "calibration", f), header,
                  [r for r in rows if int(r["trial"]) == 1])
        rest = [r for r in rows if int(r["trial"]) != 1]
        write_csv(os.path.join(work, "rest", f), header, rest)
        rest_trials += list(trials_of(rest).values())
        if f == test_file:
            test_rows = [r for r in rows if int(r["trial"]) == args.trial]
            if not test_rows:
                raise SystemExit(f"{path}: no trial {args.trial}")
            write_csv(os.path.join(work, "trial.csv"), header, test_rows)
    # The default model of this fold, fitted with the shipped options
    # (firmware/model/default/PROVENANCE.md: glovectl fit's defaults, one
    # trajectory per object, --clamp).
    model = os.path.join(work, "model.gbm")
    run([args.glovectl, "fit", "--data", os.path.join(work, "train"), "--calibration-data",
         os.path.join(work, "calibration"), "--label-source", "variant", "--clamp", "--out", model,
         "--name", f"without-{subject}"], stdout=subprocess.DEVNULL)
    check = eval_json(args.glovectl, os.path.join(work, "rest"), ["--model", model],
                      os.path.join(work, "check-default.json"))
    fold_rms = folds[subject]["overall_rms_deg"]
    if abs(check["overall_rms_deg"] - fold_rms) > 0.05:
        raise SystemExit(f"refitted model gives {check['overall_rms_deg']:.3f} on {subject}'s "
                         f"trials 2-4, the eval fold {fold_rms:.3f}: not the fold's model")
    w = fit_linear(train_trials)
    lin_rest = rms(np.vstack([apply_linear(w, js) - js for js in
                              (resample(t, j, FIT_RATE_HZ)[1] for t, j in rest_trials)]))
    lin_fold = {f["name"]: f for f in results["linear"]["folds"]}[subject]["overall_rms_deg"]
    if abs(lin_rest - lin_fold) > 0.05:
        raise SystemExit(f"linear map here gives {lin_rest:.3f} on {subject}'s trials 2-4, "
                         f"glovectl eval's fold {lin_fold:.3f}")
    frames = play(args.glovebridge, args.board, model, os.path.join(work, "trial.csv"),
                  os.path.join(work, "trial-default.jsonl"))
    _, rows = read_csv(os.path.join(work, "trial.csv"))
    (t_rec, j_rec), = trials_of(rows).values()
    # The simulated glove plays the recording at 75 Hz from its first time stamp.
    t = t_rec[0] + np.arange(len(frames)) / PLAY_RATE_HZ
    t = t[t <= t_rec[-1] + 1e-9]
    frames = frames[:len(t)]
    true = np.column_stack([np.interp(t, t_rec, j_rec[:, i]) for i in range(len(JOINTS))])
    est_default = np.array([[fr["angles"][n] for n in JOINTS] for fr in frames])
    est_linear = apply_linear(w, true)
    estimates = [("default", "default", "-", est_default), ("linear", "linear", "--", est_linear)]
    rms_of = {name: {j: rms(e[:, i] - true[:, i]) for i, j in enumerate(JOINTS)}
              for name, _, _, e in estimates}
    overall = {name: rms(e - true) for name, _, _, e in estimates}
    motion = rows[0].get("motion", "?")
    ratios = {m: [fr["ratios"][m] for fr in frames] for m in frames[0]["ratios"]}
    title = (f"{os.path.basename(data.rstrip('/'))}, held-out subject {subject}: "
             f"{args.object} ({motion}) trial {args.trial}, simulated 5-sensor glove, 75 Hz, "
             f"no noise\nmodels fitted on the other 6 subjects (default: with {subject}'s "
             f"trial-1 sensor readings as its user calibration)\nRMS in degrees; over the 15 "
             f"joints on this trial: default {overall['default']:.1f}, "
             f"linear {overall['linear']:.1f}")
    figure_trace(t, true, estimates, rms_of, args.joints, ratios,
                 title, os.path.join(args.out, "heldout_trial.svg"), args.every)
    summary = {"subject": subject, "object": args.object, "trial": args.trial,
               "frames": len(t), "fold_rms_default": fold_rms,
               "refit_rms_default_trials_2_4": check["overall_rms_deg"],
               "fold_rms_linear": lin_fold, "python_linear_rms_trials_2_4": lin_rest,
               "trial_rms": overall, "trial_joint_rms": rms_of}
    with open(os.path.join(args.work, "heldout_summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps({k: v for k, v in summary.items() if k != "trial_joint_rms"}),
          file=sys.stderr)


def main():
    top = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    build = os.path.join(top, "build", "sim-release")
    p.add_argument("--glovectl", default=os.path.join(build, "host_tools/glovectl/glovectl"))
    p.add_argument("--glovebridge", default=os.path.join(build, "firmware/bridge/glovebridge"))
    p.add_argument("--board", default=os.path.join(top, "boards/sim.board"))
    p.add_argument("--data", default=os.path.join(top, "..", "shared", "data", "west-hogan-r2g"))
    p.add_argument("--out", default=os.path.join(top, "docs", "figures"))
    p.add_argument("--work", default=os.path.join(top, "build", "accuracy-figures"),
                   help="eval JSON and the held-out fold's files (rewritten on every run)")
    p.add_argument("--subject", default="", help="held-out subject (default: the median fold)")
    p.add_argument("--object", default="screwdriver", help="recording of the held-out trial")
    p.add_argument("--trial", type=int, default=2, help="trial number (not 1: the calibration)")
    p.add_argument("--joints", default="index_mcp,index_pip,thumb_ip",
                   type=lambda s: s.split(","))
    p.add_argument("--every", type=int, default=3, help="plot every Nth frame (75 Hz / N)")
    p.add_argument("--png", default="", help="also write PNG previews into this folder")
    args = p.parse_args()
    global PREVIEW_DIR
    PREVIEW_DIR = args.png or None
    if args.trial == 1:
        p.error("trial 1 is the user calibration, not held out")
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.work, exist_ok=True)
    setup_matplotlib()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:  # 2 cores
        futures = {name: pool.submit(eval_json, args.glovectl, args.data, extra + PROTOCOL,
                                     os.path.join(args.work, name + ".json"))
                   for name, extra, _ in METHODS}
        results = {name: f.result() for name, f in futures.items()}
    figure_error_per_joint(results, os.path.basename(args.data.rstrip("/")),
                           os.path.join(args.out, "error_per_joint.svg"))
    heldout(args, results)


if __name__ == "__main__":
    main()
