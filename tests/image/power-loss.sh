#!/usr/bin/env bash
# Power loss (issue 26, must-hold 3): the SD-card image's test copy is killed
# (SIGKILL to qemu, no shutdown) KILLS times while it stores calibrations and
# writes recordings on its state partition, and every next boot checks what the
# kill left: fsck repaired nothing, gb-state mounted read-write, the model in
# use parses and is the old or the new one, recordings whole, the bridge active
# (guest/power-loss.sh). KILLS kills, KILLS + 1 boots. See tests/image/README.md.
#
# Usage: tests/image/power-loss.sh --image DIR [--work DIR] [--kills N]
#                                  [--timeout SEC] [--seed N]
#   --image DIR    build-image.sh's --out (glovebridge-arm64.img, kernel/)
#   --work DIR     scratch space for the test copy (default DIR/power-loss)
#   --kills N      kills (default 20, as the issue asks)
#   --timeout SEC  bound of each boot (default 600)
#   --seed N       seed of the random delays (default: the time)
# Exit status 0 if every boot reported "N passed, 0 failed" with N > 0 and a
# full e2fsck of the state partition after every kill repaired nothing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
image='' work='' kills=20 limit=600 seed=$(date +%s)
while [ $# -gt 0 ]; do
  case $1 in
    --image) image=$(realpath "$2"); shift 2 ;;
    --work) work=$2; shift 2 ;;
    --kills) kills=$2; shift 2 ;;
    --timeout) limit=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h | --help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "power-loss: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
die() { echo "power-loss: error: $*" >&2; exit 1; }
. "$here/lib/test-copy.sh"
[ -n "$image" ] || die "--image DIR is needed (try --help)"
[[ $kills =~ ^[0-9]+$ ]] || die "--kills N: '$kills' is not a count"
work=$(realpath -m "${work:-$image/power-loss}")
rm -rf "$work" && mkdir -p "$work"

tc_prepare "$image" "$work" "$here/guest/power-loss.board"
tc_ci_files "$here/guest/power-loss.sh" "$here/guest/waits.sh" "$repo/tests/vm/guest/lib.sh"
tc_test_unit powerloss.service

# qemu's process, under the boot's subshell (img_qemu's pipeline: timeout, nice
# exec'd into qemu): the one to kill, by its id.
qemu_pid() {
  local p q
  for p in $(pgrep -P "$1"); do
    for q in $(pgrep -P "$p"); do
      case $(cat "/proc/$q/comm" 2>/dev/null) in qemu-system-*) echo "$q"; return 0 ;; esac
    done
  done
  return 1
}

# A full check of what the kill left on gb-state, on a copy of the partition
# (the next boot gets the disk as the kill left it): the guest's own fsck only
# replays the journal and trusts a file system marked clean, this one reads
# every inode (e2fsck -f). Expected after a kill, and no repair: the journal
# replayed, and the superblock's free inode and block counts set (the kernel
# writes them only at unmount); any other line is a repair.
state_fsck() {
  local k=$1 part out=$work/state.img rc=0 extra
  part=$(tc_partition "$TC_DISK" 3)
  [ -n "$part" ] || die "no third partition in $TC_DISK"
  # shellcheck disable=SC2086 # two numbers
  set -- $part # the start and the size, in sectors
  dd if="$TC_DISK" of="$out" bs=1M iflag=skip_bytes,count_bytes skip=$(($1 * 512)) count=$(($2 * 512)) \
    conv=sparse status=none
  timeout 120 e2fsck -fy "$out" >"$work/fsck$k.log" 2>&1 || rc=$?
  rm -f "$out"
  extra=$(grep -vE '^(e2fsck [0-9.]+ \(.*\)|gb-state: recovering journal|Pass [1-5]: .*|Free (blocks|inodes) count wrong \([0-9]+, counted=[0-9]+\)\.|Fix\? yes|gb-state: \*+ FILE SYSTEM WAS MODIFIED \*+|gb-state: [0-9]+/[0-9]+ files .*|)$' \
    "$work/fsck$k.log" | tr '\n' '|' || true)
  if [ "$rc" -le 1 ] && [ -z "$extra" ]; then
    echo "power-loss: after kill $k: e2fsck -f of gb-state: no repair ($(grep -c 'recovering journal' "$work/fsck$k.log") journal replay, exit $rc)"
  else
    echo "power-loss: after kill $k: e2fsck -f of gb-state repaired (exit $rc): $extra (log: $work/fsck$k.log)"
    return 1
  fi
}

# The stores a boot's log announces (0 before the log exists).
stores_in() {
  local n
  n=$(grep -c 'POWERLOSS STORING ' "$1" 2>/dev/null) || true
  echo "${n:-0}"
}

RANDOM=$seed
echo "power-loss: $kills kills, $((kills + 1)) boots, seed $seed, each boot bounded at $limit s"
expect='' failures=0 start=$(date +%s)
for ((k = 0; k <= kills; k++)); do
  log=$work/boot$k.log
  last=0 killed=""
  [ "$k" -eq "$kills" ] && last=1
  t0=$(date +%s)
  # systemd waits 90 s for a disk by default, which a guest starved by a busy
  # host has missed (udev's coldplug alone took 90 s at load 12): the boot's
  # own bound instead. (bash's "Killed" notice of qemu's pipeline is dropped.)
  (
    tc_boot "$log" "$limit" "systemd.default_device_timeout_sec=$limit powerloss.boot=$k powerloss.expect=$expect powerloss.last=$last"
    echo "$IMG_QEMU_RC" >"$work/rc$k"
  ) 2>/dev/null &
  bg=$!
  if [ "$last" -eq 0 ]; then
    # The Nth store this boot announces (N from 1 to 3), then a random delay of
    # 0 to 3.999 s (a turn of the guest's loop, a store and a recording, takes
    # 1.4 s under TCG when the host is idle, longer when it is not), so the
    # kill falls before, during and after a rename, whatever the host's speed.
    nth=$((1 + RANDOM % 3))
    until [ "$(stores_in "$log")" -ge "$nth" ]; do
      kill -0 "$bg" 2>/dev/null || break
      sleep 0.2
    done
    t_store=$(date +%s)
    delay_ms=$((RANDOM % 4000))
    sleep "$((delay_ms / 1000)).$(printf %03d $((delay_ms % 1000)))"
    if pid=$(qemu_pid "$bg"); then
      kill -KILL "$pid" 2>/dev/null
      killed="killed $delay_ms ms after store $nth was announced ($((t_store - t0)) s after the start)"
    else
      killed="not killed: qemu had ended"
    fi
  fi
  wait "$bg" || true
  # (not anchored at the line's start: systemd's status lines share the console)
  line=$(grep -oE "POWERLOSS BOOT $k: [0-9]+ passed, [0-9]+ failed" "$log" | tail -n1 || true)
  stores=$(stores_in "$log")
  grep -oE '(FAIL:|POWERLOSS:) .*' "$log" || true
  echo "power-loss: boot $k: ${line#"POWERLOSS BOOT $k: "}; $stores stores; ${killed:-powered off}; $(($(date +%s) - t0)) s (log: $log)"
  if [ -z "$line" ]; then
    tail -n 30 "$log"
    die "boot $k: no summary line (a hang, a panic, emergency mode, or the checks never started)"
  fi
  read -r p f < <(echo "$line" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed.*/\1 \2/')
  [ "$f" -eq 0 ] && [ "$p" -gt 0 ] || failures=$((failures + 1))
  if [ "$last" -eq 0 ]; then
    # The hashes of the store the kill cut (the last one the guest announced).
    expect=$(grep 'POWERLOSS STORING ' "$log" | tail -n1 | sed -E 's/.* old=([0-9a-f]*) new=([0-9a-f]*).*/\1,\2/')
    [ "$stores" -gt 0 ] && [ "$killed" != "not killed: qemu had ended" ] ||
      die "boot $k: the guest never reached its stores"
    state_fsck "$k" || failures=$((failures + 1))
  fi
done
total=$(($(date +%s) - start))
echo "power-loss: $kills kills, $((kills + 1)) boots, $failures failed; $total s in all ($((total / (kills + 1))) s a boot)"
[ "$failures" -eq 0 ]
