# shellcheck shell=bash
# The emulated arm64 board of the build guest (build-image.sh) and of the boot
# test (tests/image/run.sh): qemu's virt machine with a Cortex-A72 (the Pi 4's
# core), 2 CPUs on multi-threaded TCG (no KVM for arm64 here), each DISK as a
# virtio disk, no network, the serial console to LOG (CRs dropped, unbuffered so
# the log can be followed), under nice -n 10 and a hard time bound.
#
# img_qemu LOG LIMIT MEM_MIB KERNEL INITRD APPEND DISK...
# Sets IMG_QEMU_RC (124: killed at LIMIT seconds); the caller judges the log.
# The boot test's web view sets two more (tests/image/run.sh):
#   IMG_QEMU_NIC    qemu's -nic (default none), e.g. user networking with a
#                   port forwarded from 127.0.0.1 (a wired Ethernet to the guest)
#   IMG_QEMU_INPUT  what the guest's console reads (default /dev/null), e.g. a
#                   FIFO through which the host answers the guest's checks
img_qemu() {
  local log=$1 limit=$2 mem=$3 kernel=$4 initrd=$5 append=$6 disk n=0
  local drives=()
  shift 6
  for disk in "$@"; do
    drives+=(-drive "file=$disk,if=none,format=raw,id=d$n,cache=unsafe" -device "virtio-blk-device,drive=d$n")
    n=$((n + 1))
  done
  set +e
  timeout -k 10 "$limit" nice -n 10 qemu-system-aarch64 \
    -M virt -cpu cortex-a72 -smp 2 -m "$mem" -accel tcg,thread=multi \
    -nographic -no-reboot -nodefaults -serial stdio -nic "${IMG_QEMU_NIC:-none}" \
    -kernel "$kernel" -initrd "$initrd" -append "$append" "${drives[@]}" \
    <"${IMG_QEMU_INPUT:-/dev/null}" 2>&1 | stdbuf -o0 tr -d '\r' >"$log"
  # shellcheck disable=SC2034 # read by the caller
  IMG_QEMU_RC=${PIPESTATUS[0]}
  set -e
}
