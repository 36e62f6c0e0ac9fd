# Sourced by run.sh. Assembles the guest's root file system (an uncompressed newc
# cpio, unpacked by the kernel into its rootfs): busybox, the kernel modules the tests
# need with their dependencies, can-utils, gpiod tools, the project's binaries with the
# shared libraries ldd lists, the guest tests and /init.
#
# The layout mirrors Debian 12's merged /usr (bin, sbin, lib, lib64 -> usr/...), so
# every file is copied to the path it has on the host and ldd's paths stay valid.

# Modules loaded in the guest, in this order (see guest/init). Their dependencies
# come along through modprobe --show-depends on the unpacked kernel tree.
VM_MODULES="configfs can can-raw can-dev vcan usb-common usbcore udc-core libcomposite
usb_f_hid usb_f_acm dummy_hcd evdev hid usbhid hid-generic cdc-acm"
# Module parameters: two UDCs, one for the bridge's gadget, one for the fake glove.
VM_MODULE_ARGS_dummy_hcd="num=2"

VM_HOST_TOOLS="/usr/bin/cansend /usr/bin/candump /usr/bin/cangen
/usr/bin/gpiodetect /usr/bin/gpiofind /usr/bin/gpioinfo /usr/bin/gpioget /usr/bin/gpioset /usr/bin/gpiomon"

# Copies host file $2 (and, for ELF files, every library ldd lists) into root $1.
vm_copy_with_libs() {
  local root=$1 file=$2 lib
  vm_copy_file "$root" "$file"
  # ldd prints "name => /path (addr)" or "/path (addr)" (the loader) per library.
  for lib in $(ldd "$file" 2>/dev/null | sed -n 's/.*=> \(\/[^ ]*\).*/\1/p; s/^\s*\(\/[^ ]*\) (.*/\1/p'); do
    vm_copy_file "$root" "$lib"
  done
}

# Copies $2 to the same absolute path under $1, following symlinks for the content.
vm_copy_file() {
  local root=$1 file=$2 dest
  dest=$root$(vm_merged_path "$file")
  [ -e "$dest" ] && return 0
  mkdir -p "$(dirname "$dest")"
  cp -L "$file" "$dest"
}

# /lib/x -> /usr/lib/x and so on: the guest's top-level dirs are symlinks into /usr.
vm_merged_path() {
  case $1 in
    /bin/* | /sbin/* | /lib/* | /lib64/*) echo "/usr$1" ;;
    *) echo "$1" ;;
  esac
}

# vm_build_initramfs OUT ROOT_STAGING ABI MODDIR GPIO_SIM_KO REPO BIN...
vm_build_initramfs() {
  local out=$1 root=$2 abi=$3 moddir=$4 gpiosim=$5 repo=$6
  shift 6
  rm -rf "$root"
  mkdir -p "$root"/{usr/bin,usr/sbin,usr/lib,usr/lib64,proc,sys,dev,tmp,run,etc,mnt}
  local d
  for d in bin sbin lib lib64; do ln -s "usr/$d" "$root/$d"; done

  # busybox: applets as symlinks, never shadowing a real tool copied later.
  cp /bin/busybox "$root/usr/bin/busybox"
  local applet
  for applet in $(/bin/busybox --list); do
    [ -e "$root/usr/bin/$applet" ] || ln -s busybox "$root/usr/bin/$applet"
  done

  local f
  for f in $VM_HOST_TOOLS; do
    [ -x "$f" ] || vm_die "$f missing (install can-utils and gpiod)"
    rm -f "$root$(vm_merged_path "$f")"
    vm_copy_with_libs "$root" "$f"
  done

  vm_stage_modules "$root" "$abi" "$moddir" "$gpiosim"

  # The project's binaries (those that exist; the guest tests skip what is absent).
  mkdir -p "$root/opt/glovebridge/bin"
  for f in "$@"; do
    [ -x "$f" ] || continue
    # The binary itself under /opt/glovebridge/bin, its libraries at their paths.
    vm_copy_with_libs "$root" "$f"
    mv "$root$(vm_merged_path "$f")" "$root/opt/glovebridge/bin/$(basename "$f")"
  done
  # Board files and model data the binaries read, at their repository paths.
  for d in boards models firmware/model/default hal/outputs/can; do
    [ -d "$repo/$d" ] && mkdir -p "$root/opt/glovebridge/src/$(dirname "$d")" &&
      cp -r "$repo/$d" "$root/opt/glovebridge/src/$d"
  done

  # ld.so needs no cache for the multiarch dirs, but build one so lookups are direct.
  echo /usr/lib/x86_64-linux-gnu >"$root/etc/ld.so.conf"
  ldconfig -r "$root" 2>/dev/null || true
  echo 'root:x:0:0:root:/root:/bin/sh' >"$root/etc/passwd"
  echo 'root:x:0:' >"$root/etc/group"

  cp "$VM_HERE/guest/init" "$root/init"
  chmod 755 "$root/init"
  mkdir -p "$root/vmtests"
  cp "$VM_HERE"/guest/*.sh "$root/vmtests/"
  cp -r "$VM_HERE"/guest/tests "$VM_HERE"/guest/fixtures "$VM_HERE"/guest/*.awk "$root/vmtests/"
  local m args
  for m in $VM_MODULES gpio-sim; do
    args=VM_MODULE_ARGS_${m//-/_}
    echo "$m ${!args:-}"
  done >"$root/vmtests/modules"

  (cd "$root" && find . -print0 | LC_ALL=C sort -z | cpio --null -o -H newc --quiet) >"$out.tmp"
  mv "$out.tmp" "$out"
}

# Copies the wanted modules and their dependencies, plus gpio-sim.ko, and runs depmod
# so busybox modprobe in the guest can resolve names.
vm_stage_modules() {
  local root=$1 abi=$2 moddir=$3 gpiosim=$4
  local kroot=${moddir%/lib/modules/*}
  [ -s "$moddir/modules.dep" ] || depmod -b "$kroot" "$abi"
  local m path dest=$root/usr/lib/modules/$abi
  mkdir -p "$dest/extra"
  for m in $VM_MODULES; do
    # Prints "insmod /abs/path.ko" for each dependency and the module itself,
    # and "builtin NAME" for built-in ones.
    for path in $(modprobe -d "$kroot" -S "$abi" --show-depends "$m" | awk '$1 == "insmod" {print $2}'); do
      [ -n "$path" ] || continue
      mkdir -p "$dest/$(dirname "${path#"$moddir"/}")"
      cp "$path" "$dest/${path#"$moddir"/}"
    done
    modprobe -d "$kroot" -S "$abi" --show-depends "$m" >/dev/null ||
      vm_die "module $m not found in linux-image-$abi"
  done
  cp "$gpiosim" "$dest/extra/gpio-sim.ko"
  cp "$moddir"/modules.builtin "$moddir"/modules.builtin.modinfo "$moddir"/modules.order "$dest/" 2>/dev/null || true
  depmod -b "$root/usr" "$abi"
}
