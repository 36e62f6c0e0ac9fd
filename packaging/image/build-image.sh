#!/usr/bin/env bash
# Builds the SD-card image for the Raspberry Pi 4 and Zero 2 W (arm64) from
# Debian 12 packages and the project's arm64 package. See packaging/image/README.md.
#
# Usage: packaging/image/build-image.sh --deb FILE [--out DIR] [--work DIR]
#                                       [--mirror URL] [--timeout SEC]
#   --deb FILE     the project's arm64 package (scripts/ci.d/32-package-arm.sh
#                  leaves it in build/package-arm64/)
#   --out DIR      where the image goes (default build/image): glovebridge-arm64.img
#                  (raw, sparse), .img.xz, .img.bmap, kernel/ (for qemu), SIZES
#   --work DIR     scratch space (default OUT/work; removed at the end)
#   --mirror URL   Debian mirror (default http://deb.debian.org/debian)
#   --timeout SEC  bound of the build guest's run (default 3600)
# How, without binfmt_misc: debootstrap --foreign unpacks the packages on the
# host; the maintainer scripts (debootstrap's second stage, dpkg -i of the
# project's package, update-initramfs, raspi-firmware's hook) run on arm64 in a
# build guest: Debian's own arm64 kernel under qemu-system-aarch64 (TCG).
set -euo pipefail
IMG_HERE=$(cd "$(dirname "$0")" && pwd)
deb='' out=build/image work='' mirror=http://deb.debian.org/debian limit=3600
. "$IMG_HERE/../../scripts/lib/args.sh"
args_parse build-image --deb=deb --out=out --work=work --mirror=mirror --timeout=limit -- "$@"
[ -z "$deb" ] || deb=$(realpath "$deb")
img_log() { echo "build-image: $*" >&2; }
img_die() { echo "build-image: error: $*" >&2; exit 1; }
. "$IMG_HERE/lib/qemu.sh"
. "$IMG_HERE/lib/stage2.sh"
. "$IMG_HERE/lib/disk.sh"

[ -n "$deb" ] || img_die "--deb FILE missing (the arm64 package: scripts/ci.d/32-package-arm.sh)"
[ -f "$deb" ] || img_die "--deb $deb: no such file"
[ "$(dpkg-deb -f "$deb" Architecture)" = arm64 ] || img_die "$deb is not an arm64 package"
[ "$(id -u)" = 0 ] || img_die "debootstrap needs root (device nodes, file owners)"
for t in debootstrap qemu-system-aarch64 mkfs.ext4 mkfs.vfat mcopy sfdisk bmaptool dtc fdtoverlay cpio xz; do
  command -v "$t" >/dev/null || img_die "$t missing (scripts/install-deps.sh image)"
done
mkdir -p "$out"
out=$(realpath "$out")
work=$(realpath -m "${work:-$out/work}")
rm -rf "$work" && mkdir -p "$work"
t0=$(date +%s)

# The packages: the system (systemd, udev, the kernel, the Pi's boot firmware
# and Wi-Fi firmware, networking) and everything the project's package depends on.
deps=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed -E 's/^ *//; s/[ (].*//' | grep -v '^$' | paste -sd, -)
include=$(sed -e 's/#.*//' "$IMG_HERE/packages.txt" | tr -s ' \t\n' ',' | sed 's/^,//; s/,$//'),$deps
img_log "debootstrap --foreign (arm64, bookworm, minbase + $include)"
debootstrap --foreign --arch=arm64 --variant=minbase --components=main,non-free-firmware \
  --include="$include" bookworm "$work/root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
  { tail -n 20 "$work/debootstrap.log" >&2; img_die "debootstrap --foreign failed"; }
t1=$(date +%s)
img_log "first stage (download, unpack): $((t1 - t0)) s"

# Before the second stage: what dpkg leaves out of the image, and no fsync
# for each file in the build guest (its disks are scratch files until the end;
# setup-image.sh removes this setting).
mkdir -p "$work/root/etc/dpkg/dpkg.cfg.d"
cp "$IMG_HERE/dpkg/excludes" "$work/root/etc/dpkg/dpkg.cfg.d/excludes"
printf 'force-unsafe-io\nforce-confdef\nforce-confold\n' >"$work/root/etc/dpkg/dpkg.cfg.d/build-only"

# The image's own files go in before the second stage, so that the kernel's
# postinst builds the initramfs once, already with the image's settings
# (MODULES=list), and raspi-firmware's hook writes the boot partition with the
# image's config.txt and cmdline.txt. Three of them are conffiles of Debian
# packages (/etc/initramfs-tools/modules, /etc/default/raspi-firmware): dpkg
# keeps the image's (force-confold above). The boot partition's own files go
# in through setup-image.sh (the FAT file system is filled in the guest).
cp -r "$IMG_HERE/rootfs/." "$work/root/"
rm -rf "$work/root/boot-firmware"
mkdir -p "$work/root/usr/share/glovebridge-image"
cp "$IMG_HERE/../../firmware/model/default/default.gbm" "$work/root/usr/share/glovebridge-image/"

# What the setup script in the guest installs and copies.
mkdir -p "$work/root/var/cache/glovebridge-image" "$work/root/image-files/boot-firmware/overlays"
cp "$deb" "$work/root/var/cache/glovebridge-image/"
cp -r "$IMG_HERE/rootfs/boot-firmware/." "$work/root/image-files/boot-firmware/"
dtc -@ -q -I dts -O dtb -o "$work/root/image-files/boot-firmware/overlays/dwc2.dtbo" "$IMG_HERE/dwc2-overlay.dts"
cp "$IMG_HERE/setup-image.sh" "$work/root/setup-image.sh"

img_kernel_unpack "$work/root" "$work/kernel"
for dtb in bcm2711-rpi-4-b bcm2837-rpi-zero-2-w; do
  fdtoverlay -i "$work/kernel/usr/lib/linux-image-$IMG_KABI/broadcom/$dtb.dtb" -o "$work/$dtb.dtb" \
    "$work/root/image-files/boot-firmware/overlays/dwc2.dtbo" ||
    img_die "overlays/dwc2.dtbo does not apply to $dtb.dtb"
done
img_stage2_initramfs "$work/stage2.cpio" "$work"

# The root (ext4, filled from the tree; room for the second stage) and boot file systems.
truncate -s 3G "$work/root.img"
mkfs.ext4 -q -L gb-root -d "$work/root" "$work/root.img"
truncate -s "${IMG_BOOT_MIB}M" "$work/boot.img"
mkfs.vfat -F 32 -n GB-BOOT "$work/boot.img" >/dev/null
rm -rf "$work/root"
t2=$(date +%s)
img_log "build guest: debootstrap --second-stage, setup-image.sh (TCG, bound $limit s)"
img_run_stage2 "$work/root.img" "$work/boot.img" "$work/stage2.cpio" "$out/stage2.log" "$limit"
t3=$(date +%s)
img_log "build guest: $((t3 - t2)) s ($(grep -E '^stage2: .* done in' "$out/stage2.log" | sed 's/^stage2: //' | paste -sd';' -))"

img_assemble "$work" "$out"
t4=$(date +%s)
img_log "image assembled and compressed in $((t4 - t3)) s; $((t4 - t0)) s in all"
cat "$out/SIZES" >&2
rm -rf "$work"
