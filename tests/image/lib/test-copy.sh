# shellcheck shell=bash
# The test copy of the SD-card image, shared by the boot test (run.sh) and the
# power-loss test (power-loss.sh): a sparse copy of the image edited as a user
# edits the card on a PC (mtools on the FAT partition, debugfs on the root, no
# mount), and its boot under qemu (packaging/image/lib/qemu.sh). Sourced after
# `die` is defined; `repo` and `here` (tests/image) are the caller's.
#
# tc_prepare IMAGE WORK [BOARD]  the copy in WORK/disk.img: glovebridge.txt
#                         names ci.board (BOARD, default guest/ci.board, copied
#                         beside it) and the host name gb-ci; an empty ci/
#                         folder on the boot partition. Sets TC_*.
# tc_ci_files FILE...     copies FILEs into the boot partition's ci/.
# tc_root_edit < CMDS     runs debugfs commands on the copy's root partition.
# tc_test_unit UNIT       writes the test's unit (guest/UNIT) into the copy's
#                         root, wanted by multi-user.target, with the fail-fast
#                         emergency mode (guest/emergency-imagetest.conf).
# tc_boot LOG LIMIT ARGS  boots the copy (the image's own kernel, initramfs and
#                         cmdline.txt, ARGS appended); sets IMG_QEMU_RC.

# shellcheck disable=SC2154 # repo and here are the caller's
. "$repo/packaging/image/lib/qemu.sh"

# tc_partition DISK N: partition N's first sector and its size in sectors;
# tc_partition_start DISK N: its first sector.
tc_partition() {
  sfdisk -d "$1" | sed -n "s/^[^ ]*$2 : start= *\([0-9]*\), size= *\([0-9]*\).*/\1 \2/p"
}
tc_partition_start() {
  tc_partition "$1" "$2" | cut -d' ' -f1
}

tc_prepare() {
  local image=$1 start board=${3:-$here/guest/ci.board}
  TC_WORK=$2
  [ -f "$image/glovebridge-arm64.img" ] || die "--image DIR: no glovebridge-arm64.img in '$image'"
  TC_KERNEL=$(ls "$image"/kernel/vmlinuz-* | head -n1)
  TC_INITRD=$(ls "$image"/kernel/initrd.img-* | head -n1)
  # The image's own kernel command line (cmdline.txt), with qemu's console for
  # the Pi's; dummy_hcd gives the gadget a UDC (two, as on the x86 tests).
  TC_CMDLINE="console=ttyAMA0 $(sed 's/console=[^ ]*//g' "$image/kernel/cmdline.txt" | tr -s ' ') panic=-1 modules_load=dummy_hcd dummy_hcd.num=2"
  TC_DISK=$TC_WORK/disk.img
  cp --sparse=always "$image/glovebridge-arm64.img" "$TC_DISK"
  start=$(tc_partition_start "$TC_DISK" 1)
  [ -n "$start" ] || die "no first partition in $TC_DISK"
  TC_FAT="$TC_DISK@@$((start * 512))"
  mcopy -n -i "$TC_FAT" ::glovebridge.txt "$TC_WORK/glovebridge.txt"
  sed -i 's/^board=.*/board=ci.board/; s/^hostname=.*/hostname=gb-ci/' "$TC_WORK/glovebridge.txt"
  mcopy -o -i "$TC_FAT" "$TC_WORK/glovebridge.txt" ::glovebridge.txt
  mcopy -o -i "$TC_FAT" "$board" ::ci.board
  mmd -i "$TC_FAT" ::ci
}

tc_ci_files() {
  mcopy -o -i "$TC_FAT" "$@" ::ci/
}

tc_root_edit() {
  local start log=$TC_WORK/debugfs.log
  start=$(tc_partition_start "$TC_DISK" 2)
  [ -n "$start" ] || die "no second partition in $TC_DISK"
  debugfs -w -f - "$TC_DISK?offset=$((start * 512))" >>"$log" 2>&1 || die "debugfs on the root partition failed ($log)"
  if grep -qiE 'error|not found|could not|failed' "$log"; then cat "$log"; die "debugfs on the root partition"; fi
}

tc_test_unit() {
  tc_root_edit <<EOD
cd /etc/systemd/system
write $here/guest/$1 $1
cd multi-user.target.wants
symlink $1 /etc/systemd/system/$1
cd ..
mkdir emergency.service.d
cd emergency.service.d
write $here/guest/emergency-imagetest.conf imagetest.conf
EOD
}

tc_boot() {
  img_qemu "$1" "$2" 1024 "$TC_KERNEL" "$TC_INITRD" "$TC_CMDLINE $3" "$TC_DISK"
}
