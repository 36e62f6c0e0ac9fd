# shellcheck shell=bash
# Sourced by build-image.sh. Puts the three file systems on one disk (MBR, as
# the Pi's boot ROM reads it): 1 boot (FAT32, GB-BOOT), 2 root (ext4, read-only,
# shrunk to its content plus room for a package update), 3 state (ext4,
# gb-state: the bridge's /var/lib/glovebridge). Then the .bmap and the .xz.

IMG_BOOT_MIB=256
IMG_ROOT_SPARE_MIB=128
IMG_STATE_MIB=256

# img_assemble WORK OUT
img_assemble() {
  local work=$1 out=$2 blocks bs root_mib img=$2/glovebridge-arm64.img
  # The kernel and initramfs as the firmware boots them, for the emulated board.
  rm -rf "$out/kernel" && mkdir -p "$out/kernel"
  mcopy -n -i "$work/boot.img" '::vmlinuz-*' '::initrd.img-*' '::config.txt' '::cmdline.txt' "$out/kernel/"
  e2fsck -fy "$work/root.img" >/dev/null 2>&1 || [ $? -le 1 ] || img_die "e2fsck of the root failed"
  # -E discard: the blocks the build freed (debootstrap's downloaded packages,
  # about 200 MiB) become holes in the file, so bmaptool skips them and xz
  # does not compress their stale contents. A second run, since e2fsck
  # discards only on a file system with nothing left to repair.
  e2fsck -fy -E discard "$work/root.img" >/dev/null 2>&1 || img_die "e2fsck -E discard of the root failed"
  resize2fs -M "$work/root.img" >/dev/null 2>&1
  bs=$(dumpe2fs -h "$work/root.img" 2>/dev/null | awk -F: '/^Block size/ {print $2 + 0}')
  blocks=$(dumpe2fs -h "$work/root.img" 2>/dev/null | awk -F: '/^Block count/ {print $2 + 0}')
  root_mib=$(((blocks * bs + 1048575) / 1048576 + IMG_ROOT_SPARE_MIB))
  resize2fs "$work/root.img" "${root_mib}M" >/dev/null 2>&1
  truncate -s "${root_mib}M" "$work/root.img"
  truncate -s "${IMG_STATE_MIB}M" "$work/state.img"
  mkfs.ext4 -q -L gb-state "$work/state.img"

  local p1=4 p2 p3 total
  p2=$((p1 + IMG_BOOT_MIB)) p3=$((p1 + IMG_BOOT_MIB + root_mib))
  total=$((p3 + IMG_STATE_MIB))
  rm -f "$img" && truncate -s "${total}M" "$img"
  sfdisk -q "$img" <<EOS
label: dos
start=${p1}MiB, size=${IMG_BOOT_MIB}MiB, type=c, bootable
start=${p2}MiB, size=${root_mib}MiB, type=83
start=${p3}MiB, size=${IMG_STATE_MIB}MiB, type=83
EOS
  dd if="$work/boot.img" of="$img" bs=1M seek=$p1 conv=notrunc,sparse status=none
  dd if="$work/root.img" of="$img" bs=1M seek=$p2 conv=notrunc,sparse status=none
  dd if="$work/state.img" of="$img" bs=1M seek=$p3 conv=notrunc,sparse status=none
  bmaptool -q create -o "$img.bmap" "$img"
  nice -n 10 xz -T2 -6 -k -f "$img"
  {
    echo "image: $(basename "$img") $((total)) MiB (boot $IMG_BOOT_MIB, root $root_mib, state $IMG_STATE_MIB)"
    echo "data: $(($(du -k "$img" | cut -f1) / 1024)) MiB written (bmap: $(sed -n 's/^ *<MappedBlocksCount> *\([0-9]*\).*/\1/p' "$img.bmap") blocks of 4 KiB)"
    echo "compressed: $(basename "$img").xz $(($(stat -c %s "$img.xz") / 1048576)) MiB"
  } >"$out/SIZES"
}
