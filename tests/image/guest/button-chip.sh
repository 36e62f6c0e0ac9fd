#!/bin/sh
# Run by button-chip.service (tests/image/guest/, written into the test copy's
# root by tests/image/run.sh) before the bridge starts: the button a user wires
# to the Pi 4's header (boards/rpi4.board: GPIO17, pin 11, to ground; the LED on
# GPIO27), made with gpio-sim, since the emulated board has no header. The
# module is the image kernel's own build of it (tests/image/lib/gpio-sim-arm64.sh),
# on the boot partition's ci/. The chip has the header's 28 lines, named as the
# Pi's device tree names them (GPIO0..GPIO27), and the Pi 4's GPIO chip label,
# so that the CI board names the button as a board file on a Pi 4 may
# (chip=pinctrl-bcm2711 line=GPIO17); the emulated board's own gpiochip0 is
# qemu's PL061, so a chip number would not do. Released button: pulled up.
set -eu
CI=/boot/firmware/ci
modprobe configfs
mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config
insmod $CI/gpio-sim.ko
. $CI/gpio.sh
names='' i=0
while [ $i -lt 28 ]; do
  names="$names GPIO$i"
  i=$((i + 1))
done
# shellcheck disable=SC2086
SIM_LABEL=pinctrl-bcm2711 sim_chip gb-header $names
sim_pull 17 pull-up
# The bridge opens /dev/gpiochipN as its own user: udev's rule (60-glovebridge.rules)
# must have given the node its group first.
udevadm settle --timeout=60
echo "button-chip: $SIM_CHIP (pinctrl-bcm2711, 28 lines) at $SIM_SYSFS, GPIO17 pulled up: $(ls -l /dev/$SIM_CHIP)"
