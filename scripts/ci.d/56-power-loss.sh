#!/usr/bin/env bash
# CI stage: power loss on the SD-card image (issue 26, must-hold 3). The image
# 55-image.sh built or found in its cache (it leaves the path in
# build/image-path) is killed (SIGKILL to qemu) 20 times while it stores
# calibrations and writes recordings, and every next boot checks that nothing
# needed a repair and the model in use is the old or the new one
# (tests/image/power-loss.sh). GB_POWER_LOSS_KILLS sets the count (default 20,
# as the issue asks).
# TIME BOUND: each boot 450 s (as 55-image.sh's), the stage 1800 s in all (it
# runs itself under timeout), so that CI's cold run stays under 75 min with the
# other stages' 25. Measured on the shared 2-core machine (docs/FLASHING.md,
# "Power loss"): a boot to its first store 42 s at load 0.4, 74 to 146 s at
# load 8 to 12, 229 to 476 s at load 10 to 13 (four other guests beside it);
# and 51 s a boot (2 kills, 3 boots, 153 s, load 5), so 21 boots are about
# 15 to 20 min on a quiet machine and over an hour on a loaded one, past this
# bound: lower GB_POWER_LOSS_KILLS there. The CI rehearsal of 5452b3f: 20 kills,
# 21 boots, 738 s (27 to 38 s a boot, load 1 to 3).
set -euo pipefail
[ -n "${GB_POWER_LOSS_STAGE_BOUNDED:-}" ] || GB_POWER_LOSS_STAGE_BOUNDED=1 exec timeout -k 30 1800 bash "$0" "$@"
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
image=$(cat build/image-path 2>/dev/null || true)
[ -n "$image" ] && [ -s "$image/glovebridge-arm64.img" ] ||
  { echo "56-power-loss: no image (build/image-path names '${image:-nothing}'; 55-image.sh leaves it)"; exit 1; }
tests/image/power-loss.sh --image "$image" --work "$top/build/power-loss" \
  --kills "${GB_POWER_LOSS_KILLS:-20}" --timeout 450
