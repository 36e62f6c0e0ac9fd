# shellcheck shell=bash
# Sourced by build-image.sh. The build guest: Debian's own arm64 kernel (from the
# packages debootstrap fetched) with a small initramfs (busybox-static:arm64, the
# virtio, ext4 and vfat modules, guest/stage2-init as /init), booted under
# qemu-system-aarch64 (TCG) with the image's root and boot file systems as disks.

# Modules the build guest loads, in order (their dependencies come along).
IMG_STAGE2_MODULES="virtio_mmio virtio_blk crc32c_generic ext4 nls_cp437 nls_ascii vfat"

# img_kernel_unpack ROOT DIR: unpacks the linux-image .deb that debootstrap
# fetched into ROOT's apt cache to DIR; sets IMG_KABI and IMG_KDIR.
img_kernel_unpack() {
  local root=$1 dir=$2 deb
  deb=$(ls "$root"/var/cache/apt/archives/linux-image-[0-9]*-arm64_*_arm64.deb 2>/dev/null | head -n1 || true)
  [ -n "$deb" ] || img_die "no linux-image-*-arm64 package in $root/var/cache/apt/archives"
  rm -rf "$dir" && mkdir -p "$dir"
  dpkg-deb -x "$deb" "$dir"
  IMG_KDIR=$dir
  IMG_KABI=$(basename "$(ls -d "$dir"/lib/modules/*)")
}

# img_stage2_initramfs OUT WORK: the build guest's initramfs (newc cpio).
img_stage2_initramfs() {
  local out=$1 work=$2 r=$2/initramfs m path bb
  rm -rf "$r" && mkdir -p "$r"/{bin,dev,proc,sys,target} "$work/busybox"
  bb=$(ls "$work"/busybox/busybox-static_*_arm64.deb 2>/dev/null | head -n1 || true)
  if [ -z "$bb" ]; then
    (cd "$work/busybox" && apt-get download -q busybox-static:arm64 2>&1 | grep -v unsandboxed) || true
    bb=$(ls "$work"/busybox/busybox-static_*_arm64.deb 2>/dev/null | head -n1 || true)
    [ -n "$bb" ] || img_die "apt-get download busybox-static:arm64 produced no .deb"
  fi
  dpkg-deb -x "$bb" "$work/busybox/x"
  cp "$work/busybox/x/bin/busybox" "$r/bin/busybox"
  # The applets the init script uses, as links (busybox --list needs an arm64 CPU).
  for a in sh mount umount modprobe insmod sleep cat cut tail date uname poweroff chroot mkdir rm sync findfs; do
    ln -s busybox "$r/bin/$a"
  done
  ln -s bin "$r/sbin"
  ln -s . "$r/usr"
  local kroot=$IMG_KDIR dest=$r/lib/modules/$IMG_KABI
  [ -s "$kroot/lib/modules/$IMG_KABI/modules.dep" ] || depmod -b "$kroot" "$IMG_KABI"
  mkdir -p "$dest"
  for m in $IMG_STAGE2_MODULES; do
    modprobe -d "$kroot" -S "$IMG_KABI" --show-depends "$m" >/dev/null ||
      img_die "module $m not in linux-image-$IMG_KABI"
    for path in $(modprobe -d "$kroot" -S "$IMG_KABI" --show-depends "$m" | awk '$1 == "insmod" {print $2}'); do
      mkdir -p "$dest/$(dirname "${path#"$kroot/lib/modules/$IMG_KABI/"}")"
      cp "$path" "$dest/${path#"$kroot/lib/modules/$IMG_KABI/"}"
    done
  done
  cp "$kroot/lib/modules/$IMG_KABI"/modules.builtin* "$kroot/lib/modules/$IMG_KABI"/modules.order "$dest/"
  depmod -b "$r" "$IMG_KABI"
  echo "$IMG_STAGE2_MODULES" | tr ' ' '\n' >"$r/modules"
  cp "$IMG_HERE/guest/stage2-init" "$r/init"
  chmod 755 "$r/init"
  (cd "$r" && find . -print0 | LC_ALL=C sort -z | cpio --null -o -H newc --quiet) >"$out"
}

# img_run_stage2 ROOT_IMG BOOT_IMG INITRAMFS LOG TIMEOUT: boots the build guest;
# fails unless it printed "IMAGE-STAGE2: ok".
img_run_stage2() {
  local rootimg=$1 bootimg=$2 initrd=$3 log=$4 limit=$5
  img_qemu "$log" "$limit" 2048 "$IMG_KDIR/boot/vmlinuz-$IMG_KABI" "$initrd" \
    "console=ttyAMA0 panic=-1 loglevel=4 rdinit=/init" "$rootimg" "$bootimg"
  grep -q '^IMAGE-STAGE2: ok$' "$log" && return 0
  tail -n 40 "$log" >&2
  [ "$IMG_QEMU_RC" -eq 124 ] && img_die "the build guest did not finish within $limit s (log: $log)"
  img_die "the build guest failed (log: $log)"
}
