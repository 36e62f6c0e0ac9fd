#!/usr/bin/env bash
# Boots the SD-card image (packaging/image/build-image.sh) under
# qemu-system-aarch64 (virt, TCG) with the image's own kernel and initramfs and
# its partitions as the disk; systemd is PID 1. The checks run inside the booted
# system (guest/checks.sh), on two boots of the same disk. See tests/image/README.md.
#
# Usage: tests/image/run.sh --image DIR [--work DIR] [--timeout SEC]
#   --image DIR    build-image.sh's --out (glovebridge-arm64.img, kernel/)
#   --work DIR     scratch space for the test copy (default DIR/test)
#   --timeout SEC  bound of each boot (default 600)
# Exit status 0 if both boots reported "N passed, 0 failed" with N > 0.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
image='' work='' limit=600
while [ $# -gt 0 ]; do
  case $1 in
    --image) image=$(realpath "$2"); shift 2 ;;
    --work) work=$2; shift 2 ;;
    --timeout) limit=$2; shift 2 ;;
    -h | --help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "image-test: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
die() { echo "image-test: error: $*" >&2; exit 1; }
. "$here/lib/test-copy.sh"
[ -n "$image" ] || die "--image DIR is needed (try --help)"
work=$(realpath -m "${work:-$image/test}")
rm -rf "$work" && mkdir -p "$work"

# The test copy (lib/test-copy.sh); the checks go in ci/.
tc_prepare "$image" "$work"
tc_ci_files "$here/guest/checks.sh" "$here/guest/waits.sh" "$repo/tests/vm/guest/lib.sh" \
  "$repo/tests/vm/guest/usb.sh" "$repo/tests/vm/guest/poses.awk"

# The checks' unit, a fail-fast emergency mode and the bridge's JSON lines in
# the journal (guest/*.conf say why), written into the test copy's root.
tc_root_edit <<EOD
cd /etc/systemd/system
write $here/guest/imagetest.service imagetest.service
cd multi-user.target.wants
symlink imagetest.service /etc/systemd/system/imagetest.service
cd ..
mkdir emergency.service.d
cd emergency.service.d
write $here/guest/emergency-imagetest.conf imagetest.conf
cd /etc/systemd/system/glovebridge.service.d
write $here/guest/glovebridge-imagetest.conf zz-imagetest.conf
EOD

total_p=0 total_f=0
for phase in 1 2; do
  log=$work/boot$phase.log
  t0=$(date +%s)
  tc_boot "$log" "$limit" "imagetest.phase=$phase"
  rc=$IMG_QEMU_RC
  grep -E '^(PASS|FAIL|skipped|imagetest|IMAGETEST)' "$log" || true
  echo "image-test: boot $phase: $(($(date +%s) - t0)) s (log: $log)"
  [ "$rc" -eq 124 ] && echo "image-test: boot $phase killed after $limit s"
  line=$(grep -E "^IMAGETEST PHASE $phase: [0-9]+ passed, [0-9]+ failed" "$log" | tail -n1 || true)
  [ -n "$line" ] || { tail -n 30 "$log"; die "boot $phase: no summary line (a hang, a panic, emergency mode, or the checks never started)"; }
  read -r p f < <(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed.*/\1 \2/')
  total_p=$((total_p + p)) total_f=$((total_f + f))
done
echo "image: $total_p passed, $total_f failed"
[ "$total_f" -eq 0 ] && [ "$total_p" -gt 0 ]
