#!/usr/bin/env bash
# Boots the SD-card image (packaging/image/build-image.sh) under
# qemu-system-aarch64 (virt, TCG) with the image's own kernel and initramfs and
# its partitions as the disk; systemd is PID 1. The checks run inside the booted
# system (guest/checks.sh), on two boots of the same disk. See tests/image/README.md.
#
# Usage: tests/image/run.sh --image DIR [--work DIR] [--timeout SEC] [--ko-cache DIR]
#   --image DIR    build-image.sh's --out (glovebridge-arm64.img, kernel/)
#   --work DIR     scratch space for the test copy (default DIR/test)
#   --timeout SEC  bound of each boot (default 600)
#   --ko-cache DIR where gpio-sim.ko for the image's kernel is built and kept
#                  (default build/gpio-sim-arm64; lib/gpio-sim-arm64.sh)
# Exit status 0 if both boots reported "N passed, 0 failed" with N > 0.
# Needs chromium and web/node_modules (scripts/setup-web.sh) for the web view,
# and apt for can-utils:arm64 (tests/image/candump-arm64.sh) for CAN.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
image='' work='' limit=600 ko_cache=$repo/build/gpio-sim-arm64
. "$repo/scripts/lib/args.sh"
args_parse image-test --image=image --work=work --timeout=limit --ko-cache=ko_cache -- "$@"
[ -z "$image" ] || image=$(realpath "$image")
ko_cache=$(realpath -m "$ko_cache")
die() { echo "image-test: error: $*" >&2; exit 1; }
. "$here/lib/test-copy.sh"
[ -n "$image" ] || die "--image DIR is needed (try --help)"
work=$(realpath -m "${work:-$image/test}")
rm -rf "$work" && mkdir -p "$work"

# The test copy (lib/test-copy.sh), edited as a user edits the card on a PC:
# glovebridge.txt names the CI board (copied next to it) and a host name; the
# checks go in ci/.
tc_prepare "$image" "$work"
fat=$TC_FAT
# The calibration button's gpio-sim chip needs the module built for the image's kernel.
vm_log() { echo "image-test: $*" >&2; }
vm_die() { die "$@"; }
. "$here/lib/gpio-sim-arm64.sh"
img_gpio_sim_ko "$ko_cache" "${TC_KERNEL##*/vmlinuz-}"
tc_ci_files "$here/guest/checks.sh" "$here/guest/waits.sh" "$repo/tests/vm/guest/lib.sh" \
  "$repo/tests/vm/guest/usb.sh" "$repo/tests/vm/guest/poses.awk"
# The web view and CAN checks (guest/web.sh, guest/can.sh): the DBC file and
# its independent decoder, and Debian's arm64 candump.
[ -f "$repo/web/node_modules/puppeteer-core/package.json" ] || die "no web/node_modules/puppeteer-core: run scripts/setup-web.sh"
candump=$("$here/candump-arm64.sh") || die "no arm64 candump (tests/image/candump-arm64.sh)"
tc_ci_files "$here/guest/web.sh" "$here/guest/can.sh" "$here/guest/bridge-poses.sh" \
  "$repo/tests/vm/guest/dbc-decode.awk" "$repo/hal/outputs/can/glovebridge.dbc" "$candump"
tc_ci_files "$here/guest/opengloves.sh" "$repo/tests/vm/guest/opengloves.awk"
tc_ci_files "$IMG_GPIO_SIM_KO" "$repo/tests/vm/guest/gpio.sh" "$here/guest/button-chip.sh" "$here/guest/button.sh"

# The checks' unit, a fail-fast emergency mode and the bridge's JSON lines in
# the journal (guest/*.conf say why), written into the test copy's root.
tc_test_unit imagetest.service
tc_root_edit <<EOD
cd /etc/systemd/system/glovebridge.service.d
write $here/guest/glovebridge-imagetest.conf zz-imagetest.conf
cd /etc/systemd/system
write $here/guest/imagetest-vcan.service imagetest-vcan.service
write $here/guest/button-chip.service button-chip.service
mkdir glovebridge.service.wants
cd glovebridge.service.wants
symlink imagetest-vcan.service /etc/systemd/system/imagetest-vcan.service
symlink button-chip.service /etc/systemd/system/button-chip.service
EOD

. "$here/web-host.sh"
web_host_setup
total_p=0 total_f=0
for phase in 1 2; do
  log=$work/boot$phase.log
  web_host_config $phase
  # The guest's console input: a FIFO the host answers through (held open
  # here, so qemu never reads an end of file).
  IMG_QEMU_INPUT=$work/console$phase.in
  rm -f "$IMG_QEMU_INPUT" && mkfifo "$IMG_QEMU_INPUT"
  exec 7<>"$IMG_QEMU_INPUT"
  t0=$(date +%s)
  (
    tc_boot "$log" "$limit" "imagetest.phase=$phase"
    echo "$IMG_QEMU_RC" >"$work/boot$phase.rc"
  ) &
  qemu=$!
  [ "$phase" = 1 ] && web_host_serve "$log" "$qemu" 7
  wait "$qemu" || true
  exec 7>&-
  rc=$(cat "$work/boot$phase.rc")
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
