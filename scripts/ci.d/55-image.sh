#!/usr/bin/env bash
# CI stage: the SD-card image (issue 26). Builds it (packaging/image/build-image.sh)
# from the arm64 package that 32-package-arm.sh leaves in build/package-arm64,
# then boots it twice with systemd as PID 1 under qemu-system-aarch64 and
# checks it from inside (tests/image/run.sh). The image is cached outside the
# clone by its inputs (the package's files, packaging/image/ but its README, and the state of
# the Debian archive it comes from), in $GB_IMAGE_CACHE (default
# /var/cache/glovebridge/image/KEY), so a warm run only boots it; the two newest
# images are kept.
# TIME BOUND: the image build 2700 s (its build guest 2100 s), each boot 750 s
# (the two and gpio-sim.ko 1650 s), the stage 3200 s in all (it runs itself under timeout), so
# that CI's cold run stays under 75 min with the other stages' 20 min. Measured
# on the shared 2-core machine (docs/FLASHING.md, "Figures"): cold 1056 s (load
# 2 to 6; the build 861 s, the two boots 195 s), warm 52 s (idle), before the
# web view and CAN checks; with them the first boot (chromium from the host)
# took 605 s and the second 188 s at load 12 to 16, hence 700 s a boot. The
# same build took 1615 s at load 7 to 12 before its assembly's discard fix.
set -euo pipefail
[ -n "${GB_IMAGE_STAGE_BOUNDED:-}" ] || GB_IMAGE_STAGE_BOUNDED=1 exec timeout -k 30 3200 bash "$0" "$@"
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
stage_start=$(date +%s)
cache_root=${GB_IMAGE_CACHE:-/var/cache/glovebridge/image}
deb=$(ls build/package-arm64/glovebridge_*_arm64.deb 2>/dev/null | head -n1 || true)
[ -n "$deb" ] || { echo "55-image: no build/package-arm64/glovebridge_*_arm64.deb (32-package-arm.sh)"; exit 1; }

# The key: what goes into the image. The .deb itself carries build times, so
# its files' contents and its control fields are hashed instead.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "$deb" "$scratch/deb"
# The Debian archive's state: the hashes of the package lists debootstrap reads
# (from the signed InRelease it fetches too), so a point release (a new kernel,
# systemd, raspi-firmware) makes a new image.
mirror=${GB_IMAGE_MIRROR:-http://deb.debian.org/debian}
archive=$(timeout 60 wget -q -O - "$mirror/dists/bookworm/InRelease" |
  grep -E '^ [0-9a-f]{64} +[0-9]+ (main|non-free-firmware)/binary-(arm64|all)/Packages.xz$') ||
  { echo "55-image: cannot read $mirror/dists/bookworm/InRelease (the image's packages come from there)"; exit 1; }
key=$({
  (cd "$scratch/deb" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
  dpkg-deb -f "$deb" Package Version Depends
  (cd packaging/image && find . -type f ! -name "*.md" -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
  sha256sum firmware/model/default/default.gbm
  echo "$archive"
} | sha256sum | cut -c1-16)
image=$cache_root/$key
if [ -s "$image/glovebridge-arm64.img" ] && [ -s "$image/SIZES" ]; then
  echo "--- 55-image: cached image $image"
else
  echo "--- 55-image: building the image (key $key)"
  mkdir -p "$cache_root"
  rm -rf "$image.tmp"
  timeout -k 30 2700 packaging/image/build-image.sh --deb "$deb" --out "$image.tmp" --mirror "$mirror" --timeout 2100
  rm -rf "$image" && mv "$image.tmp" "$image"
  # Keep the two newest images.
  ls -1dt "$cache_root"/*/ 2>/dev/null | tail -n +3 | xargs -r rm -rf
fi
cat "$image/SIZES"
echo "$image" >"$top/build/image-path" # for 56-power-loss.sh
t1=$(date +%s)
echo "--- 55-image: image ready after $((t1 - stage_start)) s"
# The boot test's web view check drives Debian's chromium from the host
# (puppeteer-core from web/node_modules, as 40-web.sh) and its CAN check takes
# Debian's arm64 candump (tests/image/candump-arm64.sh, cached by its version).
timeout -k 10 300 "$top/scripts/setup-web.sh"
# The button calibration's gpio-sim.ko for the image's kernel, cached by its
# inputs beside the images (tests/image/lib/gpio-sim-arm64.sh): cold 40-65 s,
# hence 1650 s for the two boots of 750 s and that build.
timeout -k 30 1650 tests/image/run.sh --image "$image" --work "$top/build/image-test" --timeout 750 \
  --ko-cache "${GB_GPIO_SIM_CACHE:-$(dirname "$cache_root")/gpio-sim-arm64}"
echo "--- 55-image: boots $(($(date +%s) - t1)) s, $(($(date +%s) - stage_start)) s in all"
