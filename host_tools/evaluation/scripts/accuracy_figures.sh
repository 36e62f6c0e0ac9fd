#!/usr/bin/env bash
# Writes docs/figures/error_per_joint.svg and docs/figures/heldout_trial.svg
# (docs/ACCURACY.md, "Figures"): four `glovectl eval --json` runs and one held-out
# fold refitted and played through glovebridge. About 15 s on 2 cores. Options: see
# accuracy_figures.py --help. Debian's own python3, where apt puts python3-matplotlib.
exec /usr/bin/python3 "$(dirname "$0")/accuracy_figures.py" "$@"
