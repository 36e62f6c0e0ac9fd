# Sourced by run.sh (and by tests/image/lib/gpio-sim-arm64.sh, for the SD-card
# image's arm64 kernel). Debian 12's kernel does not build gpio-sim, so build it
# out of tree from linux-source-6.1 against the matching linux-headers, as one
# module that also carries the IRQ simulator (CONFIG_IRQ_SIM is not set in that
# kernel either). The sourcing script defines vm_log and vm_die.
#
# The only source change: irq_sim.c calls handle_simple_irq(irq_to_desc(irq)), and
# irq_to_desc is not exported to modules; generic_handle_irq(irq) looks the
# descriptor up inside the kernel and runs the same (simple) flow handler.

# Builds $cache/gpio-sim-$abi/gpio-sim.ko unless present; sets VM_GPIO_SIM_KO.
vm_build_gpio_sim() {
  local cache=$1 abi=$2
  local dir=$cache/gpio-sim-$abi
  local src=/usr/src/linux-source-6.1.tar.xz
  local hdr=/lib/modules/$abi/build
  VM_GPIO_SIM_KO=$dir/gpio-sim.ko
  [ -s "$VM_GPIO_SIM_KO" ] && return 0
  [ -f "$src" ] || vm_die "$src missing (apt-get install --no-install-recommends linux-source-6.1)"
  [ -d "$hdr" ] || hdr=/usr/src/linux-headers-$abi
  [ -f "$hdr/Makefile" ] || vm_die "kernel headers for $abi missing (linux-headers-amd64)"
  gpio_sim_make "$dir" "$hdr" "$src"
}

# gpio_sim_make DIR HDR SRC [MAKE_ARG...]: builds DIR/gpio-sim.ko from the
# linux-source-6.1 tarball SRC against the kernel headers tree HDR (make's
# extra arguments: ARCH= and CROSS_COMPILE= for another architecture's kernel).
gpio_sim_make() {
  local dir=$1 hdr=$2 src=$3
  shift 3
  vm_log "building gpio-sim.ko out of tree against $hdr"
  rm -rf "$dir"
  mkdir -p "$dir/src"
  tar -xJf "$src" -C "$dir/src" --strip-components=1 \
    linux-source-6.1/drivers/gpio/gpio-sim.c \
    linux-source-6.1/drivers/gpio/gpiolib.h \
    linux-source-6.1/kernel/irq/irq_sim.c
  # gpio-sim.c includes "gpiolib.h" from its own directory.
  cp "$dir/src/drivers/gpio/gpio-sim.c" "$dir/gpio-sim-main.c"
  cp "$dir/src/drivers/gpio/gpiolib.h" "$dir/gpiolib.h"
  sed 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' \
    "$dir/src/kernel/irq/irq_sim.c" >"$dir/irq_sim.c"
  grep -q 'generic_handle_irq(irqnum);' "$dir/irq_sim.c" ||
    vm_die "irq_sim.c from linux-source-6.1 changed: the irq_to_desc patch did not apply"
  printf 'obj-m := gpio-sim.o\ngpio-sim-y := gpio-sim-main.o irq_sim.o\n' >"$dir/Kbuild"
  make -s -C "$hdr" M="$dir" -j2 "$@" modules >"$dir/build.log" 2>&1 || {
    cat "$dir/build.log" >&2
    vm_die "gpio-sim module build failed"
  }
  [ -s "$dir/gpio-sim.ko" ] || vm_die "gpio-sim build produced no gpio-sim.ko"
  rm -rf "$dir/src"
}
