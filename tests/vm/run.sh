#!/usr/bin/env bash
# Real-kernel integration tests: boots Debian 12's own kernel under qemu (TCG, no KVM)
# with a small initramfs and runs tests/vm/guest/tests/*.sh inside it against vcan,
# a USB gadget on dummy_hcd and gpio-sim. See tests/vm/README.md.
#
# Usage: tests/vm/run.sh [--build DIR] [--cache DIR] [--timeout SEC] [--strict] [--only NAMES]
#   --build DIR    build tree with the project's binaries (default build/sim-release)
#   --cache DIR    kernel, gpio-sim.ko and initramfs cache (default build/vm)
#   --timeout SEC  hard limit for the whole guest run (default 300)
#   --strict       also fail when a test was skipped (a binary is missing)
#   --only NAMES   run only these guest tests (comma-separated script names
#                  without .sh, e.g. 52-emit-joystick), to debug one quickly
# Exit status: 0 if the guest reported "N passed, 0 failed" with N > 0, 1 otherwise.
set -euo pipefail
VM_HERE=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$VM_HERE/../.." && pwd)
build=$repo/build/sim-release
cache=$repo/build/vm
timeout=300
strict=0
only=
. "$repo/scripts/lib/args.sh"
args_parse run.sh --build=build --cache=cache --timeout=timeout --strict=strict:1 --only=only -- "$@"
build=$(realpath -m "$build") cache=$(realpath -m "$cache")

vm_log() { echo "vm: $*" >&2; }
vm_die() { echo "vm: error: $*" >&2; exit 1; }

. "$VM_HERE/lib/kernel.sh"
. "$VM_HERE/lib/gpio-sim.sh"
. "$VM_HERE/lib/initramfs.sh"

command -v qemu-system-x86_64 >/dev/null ||
  vm_die "qemu-system-x86_64 missing (apt-get install --no-install-recommends qemu-system-x86)"
mkdir -p "$cache"
t0=$(date +%s)
abi=$(vm_kernel_abi)
vm_fetch_kernel "$cache" "$abi"
vm_build_gpio_sim "$cache" "$abi"

# The project's binaries, found by name in the build tree (each part's CMake
# decides where it lands); a missing one is left out and its guest tests skip.
bins=()
for name in glovebridge glovectl glovebridge-emit glovebridge-gadget glovebridge-probe; do
  b=$(find "$build" -name "$name" -type f -perm -u+x -not -path '*/CMakeFiles/*' 2>/dev/null | head -n1)
  if [ -n "$b" ]; then bins+=("$b"); else vm_log "not built: $name (its guest tests will be skipped)"; fi
done
vm_build_initramfs "$cache/initramfs.cpio" "$cache/root" "$abi" "$VM_MODDIR" \
  "$VM_GPIO_SIM_KO" "$repo" ${bins[@]+"${bins[@]}"}
t1=$(date +%s)
vm_log "kernel $abi, initramfs $(($(stat -c %s "$cache/initramfs.cpio") / 1048576)) MiB, prepared in $((t1 - t0)) s"

# qemu exits 0 whatever happened in the guest, so the verdict comes only from the
# summary line; panic=-1 plus -no-reboot turns a guest panic into a prompt exit.
log=$cache/last-run.log
set +e
timeout -k 5 "$timeout" qemu-system-x86_64 \
  -m 512 -smp 2 -nographic -no-reboot -nodefaults -serial stdio -nic none \
  -kernel "$VM_VMLINUX" -initrd "$cache/initramfs.cpio" \
  -append "console=ttyS0 panic=-1 loglevel=3 rdinit=/init${only:+ vmtests.only=$only}" \
  </dev/null 2>&1 | tr -d '\r' | tee "$log"
qrc=${PIPESTATUS[0]}
set -e
t2=$(date +%s)
vm_log "guest ran $((t2 - t1)) s (log: $log)"
[ "$qrc" -eq 124 ] && vm_log "qemu killed after ${timeout} s: the guest hung"

summary=$(grep -E '^VMTEST SUMMARY: [0-9]+ passed, [0-9]+ failed, [0-9]+ skipped$' "$log" | tail -n1 || true)
if [ -z "$summary" ]; then
  vm_log "FAILED: no summary line from the guest (panic, hang or crash of /init)"
  exit 1
fi
read -r passed failed skipped < <(echo "$summary" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed, ([0-9]+) skipped/\1 \2 \3/')
if [ "$failed" -ne 0 ] || [ "$passed" -eq 0 ]; then
  vm_log "FAILED: $passed passed, $failed failed, $skipped skipped"
  exit 1
fi
if [ "$skipped" -ne 0 ]; then
  grep '^skipped: ' "$log" | sed 's/^/vm:   /' >&2
  if [ "$strict" = 1 ]; then
    vm_log "FAILED (--strict): $skipped skipped"
    exit 1
  fi
fi
vm_log "OK: $passed passed, $failed failed, $skipped skipped"
