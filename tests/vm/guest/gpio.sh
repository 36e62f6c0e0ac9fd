# Sourced by guest tests that need GPIO lines. gpio-sim (built out of tree, see
# tests/vm/lib/gpio-sim.sh) creates a chip from a configfs description; the lines are
# then reachable through the GPIO character device like real ones, and each line's
# simulated pull and value are in /sys/devices/platform/gpio-sim.X/gpiochipY/sim_gpioN.
# Reference: Documentation/admin-guide/gpio/gpio-sim.rst.

GPIOSIM=/sys/kernel/config/gpio-sim

# sim_chip NAME LINE_NAME...: creates live chip NAME with one line per name; sets
# SIM_CHIP (gpiochipN) and SIM_SYSFS (its sysfs dir with sim_gpioN/). With
# SIM_LABEL set, that is the chip's label (what gpiodetect shows, and what a
# board file's chip= may name instead of gpiochipN).
sim_chip() {
  local dev=$GPIOSIM/$1 n=0 name
  shift
  mkdir "$dev" "$dev/gpio-bank0" || return 1
  echo $# >"$dev/gpio-bank0/num_lines"
  if [ -n "${SIM_LABEL:-}" ]; then echo "$SIM_LABEL" >"$dev/gpio-bank0/label"; fi
  for name in "$@"; do
    mkdir "$dev/gpio-bank0/line$n"
    echo "$name" >"$dev/gpio-bank0/line$n/name"
    n=$((n + 1))
  done
  echo 1 >"$dev/live" || return 1
  SIM_CHIP=$(cat "$dev/gpio-bank0/chip_name")
  SIM_SYSFS=/sys/devices/platform/$(cat "$dev/dev_name")/$SIM_CHIP
  [ -d "$SIM_SYSFS/sim_gpio0" ]
}

# sim_chip_find NAME: sets SIM_CHIP and SIM_SYSFS of live chip NAME made earlier
# (by another script, such as the image test's button unit).
sim_chip_find() {
  local dev=$GPIOSIM/$1
  [ "$(cat "$dev/live" 2>/dev/null)" = 1 ] || return 1
  SIM_CHIP=$(cat "$dev/gpio-bank0/chip_name")
  SIM_SYSFS=/sys/devices/platform/$(cat "$dev/dev_name")/$SIM_CHIP
  [ -d "$SIM_SYSFS/sim_gpio0" ]
}

# sim_chip_remove NAME: takes the chip down and removes its configuration.
sim_chip_remove() {
  local dev=$GPIOSIM/$1 l
  [ -d "$dev" ] || return 0
  echo 0 >"$dev/live"
  for l in "$dev"/gpio-bank0/line*; do rmdir "$l"; done
  rmdir "$dev/gpio-bank0" "$dev"
}

# sim_pull OFFSET pull-up|pull-down / sim_value OFFSET: drive an input / read a line.
sim_pull() { echo "$2" >"$SIM_SYSFS/sim_gpio$1/pull"; }
sim_value() { cat "$SIM_SYSFS/sim_gpio$1/value"; }
# sim_is OFFSET VALUE: builtins only (no fork), so it can be polled quickly.
sim_is() {
  local v
  read -r v <"$SIM_SYSFS/sim_gpio$1/value"
  [ "$v" = "$2" ]
}
