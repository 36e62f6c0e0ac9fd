#!/bin/sh
# Issue 25 must-hold 4: glovectl fit's defaults are the shipped model's
# options, so the command of firmware/model/default/PROVENANCE.md, run from
# the repository root with no option but --data and --out, writes
# firmware/model/default/default.gbm byte for byte. Skipped (77) without the
# recordings beside the checkout. The fit takes 0.8 s on 2 cores; bounded at 300 s.
# usage: fit_writes_shipped_model.sh GLOVECTL SOURCE_DIR OUT_FILE
set -eu
glovectl=$1 src=$2 out=$3
cd "$src"
[ -d ../shared/data/west-hogan-r2g ] || { echo "no ../shared/data/west-hogan-r2g: skipped"; exit 77; }
rm -f "$out"
timeout 300 "$glovectl" fit --data ../shared/data/west-hogan-r2g --out "$out"
cmp "$out" firmware/model/default/default.gbm
echo "$out equals firmware/model/default/default.gbm"
