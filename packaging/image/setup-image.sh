#!/bin/sh
# Runs in the build guest (arm64, under qemu-system-aarch64), chrooted into the
# image's root after debootstrap's second stage: installs the project's package
# with dpkg (so its maintainer scripts run on arm64 as on a board), puts the
# boot partition's own files in place and enables the units. The image's other
# files were put in before the second stage (build-image.sh), so the kernel's
# postinst has already built the initramfs and raspi-firmware's hook has
# written the boot partition (kernel, initrd, device trees, config.txt,
# cmdline.txt): checked here, not built a second time.
set -eu
export DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 PATH=/usr/sbin:/usr/bin:/sbin:/bin
cp -r /image-files/boot-firmware/. /boot/firmware/
rm -rf /image-files
dpkg -i /var/cache/glovebridge-image/glovebridge_*_arm64.deb
rm -rf /var/cache/glovebridge-image
systemctl enable glovebridge.service glovebridge-gadget.service glovebridge-image-config.service \
  systemd-networkd.service
# wpasupplicant enables its D-Bus service (for NetworkManager, not here): it
# fails without D-Bus. Wi-Fi is wpa_supplicant@wlan0, started by
# glovebridge-image-config when glovebridge.txt names a network.
systemctl disable wpa_supplicant.service
# Timers that write to the read-only root (apt's daily run, the man-db index).
systemctl mask apt-daily.timer apt-daily-upgrade.timer man-db.timer 2>/dev/null || true
# The state partition's mount point (systemd cannot make it on a read-only root).
mkdir -p /var/lib/glovebridge
# Wi-Fi settings are written at boot under /run (the root is read-only).
mkdir -p /etc/wpa_supplicant
ln -sf /run/glovebridge-image/wpa_supplicant-wlan0.conf /etc/wpa_supplicant/wpa_supplicant-wlan0.conf
echo glovebridge >/etc/hostname
printf '127.0.0.1\tlocalhost\n127.0.1.1\tglovebridge\n::1\tlocalhost ip6-localhost ip6-loopback\n' >/etc/hosts
# An empty machine-id on a read-only root: systemd makes one in RAM at each boot.
: >/etc/machine-id
# What the kernel's postinst and raspi-firmware's hook left on the boot partition.
ls /boot/firmware/vmlinuz-* /boot/firmware/initrd.img-* /boot/firmware/config.txt /boot/firmware/cmdline.txt >/dev/null
grep -q '^dtoverlay=dwc2,dr_mode=peripheral$' /boot/firmware/config.txt
grep -q 'root=LABEL=gb-root' /boot/firmware/cmdline.txt
grep -qw ro /boot/firmware/cmdline.txt
echo "initramfs: $(du -k /boot/firmware/initrd.img-* | cut -f1) KiB"
apt-get clean
# debootstrap's first stage unpacked its packages without dpkg, so without
# dpkg/excludes: what those would have left out goes now.
find /usr/share/man /usr/share/info /usr/share/locale -mindepth 1 -maxdepth 1 ! -name locale.alias -exec rm -rf {} +
find /usr/share/doc -mindepth 2 ! -name copyright ! -path '/usr/share/doc/glovebridge/*' ! -type d -delete
rm -rf /var/lib/apt/lists/* /debootstrap /etc/dpkg/dpkg.cfg.d/build-only
