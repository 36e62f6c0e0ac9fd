# Sourced by guest tests that need a USB gadget. dummy_hcd (loaded with num=2) gives
# two UDCs, dummy_udc.0 and dummy_udc.1, each wired to a virtual host controller of
# the same kernel, so a gadget bound here enumerates on the host side like a real
# device: usbhid + hid-generic bind it and /dev/hidrawN appears.
# Reference: Documentation/usb/gadget_configfs.rst, gadget-testing.rst (hid function).

GADGETS=/sys/kernel/config/usb_gadget

# hid_gadget NAME VID PID REPORT_LEN DESC_HEX: creates (unbound) gadget NAME with one
# HID function whose report descriptor is DESC_HEX ("06 00 ff ..."), 1 configuration.
hid_gadget() {
  local g=$GADGETS/$1 byte esc=""
  mkdir -p "$g/strings/0x409" "$g/configs/c.1/strings/0x409" "$g/functions/hid.usb0" || return 1
  echo "$2" >"$g/idVendor"
  echo "$3" >"$g/idProduct"
  echo 0x0200 >"$g/bcdUSB"
  echo "vmtest" >"$g/strings/0x409/manufacturer"
  echo "$1" >"$g/strings/0x409/product"
  echo "vmt-$1" >"$g/strings/0x409/serialnumber"
  echo "hid" >"$g/configs/c.1/strings/0x409/configuration"
  echo 100 >"$g/configs/c.1/MaxPower"
  echo 0 >"$g/functions/hid.usb0/protocol"
  echo 0 >"$g/functions/hid.usb0/subclass"
  echo "$4" >"$g/functions/hid.usb0/report_length"
  for byte in $5; do esc="$esc\\x$byte"; done
  printf "$esc" >"$g/functions/hid.usb0/report_desc"
  ln -s "$g/functions/hid.usb0" "$g/configs/c.1/" || return 1
}

# gadget_bind NAME UDC / gadget_unbind NAME: plug into / unplug from the virtual bus.
gadget_bind() { echo "$2" >"$GADGETS/$1/UDC"; }
gadget_unbind() { echo "" >"$GADGETS/$1/UDC"; }

# gadget_remove NAME: unbinds and tears the configfs tree down (reverse order).
gadget_remove() {
  local g=$GADGETS/$1
  [ -d "$g" ] || return 0
  [ -n "$(cat "$g/UDC" 2>/dev/null)" ] && gadget_unbind "$1"
  rm -f "$g"/configs/c.1/hid.usb0
  rmdir "$g"/configs/c.1/strings/0x409 "$g"/configs/c.1 "$g"/functions/hid.usb0 \
    "$g"/strings/0x409 "$g"
}

# hidraw_for VID PID: prints /dev/hidrawN of the enumerated device, if any.
# VID/PID as 4 hex digits, upper case (the form of HID_ID in the uevent).
hidraw_for() {
  local d
  for d in /sys/class/hidraw/hidraw*; do
    [ -e "$d/device/uevent" ] || continue
    if grep -q "^HID_ID=0003:0000$1:0000$2\$" "$d/device/uevent" 2>/dev/null; then
      echo "/dev/$(basename "$d")"
      return 0
    fi
  done
  return 1
}

# hidg_for NAME: prints /dev/hidgN of gadget NAME's HID function.
hidg_for() {
  local mm
  mm=$(cat "$GADGETS/$1/functions/hid.usb0/dev") || return 1
  echo "/dev/hidg${mm#*:}"
}

# hidraw_present VID PID: quiet form of hidraw_for, for wait_for / wait_gone.
hidraw_present() { hidraw_for "$@" >/dev/null; }

# acm_for VID PID: prints /dev/ttyACMN of the device's ACM (serial) function, if
# any: a gadget's usb_f_acm as cdc_acm enumerated it. VID/PID as for hidraw_for.
acm_for() {
  local d v p
  v=$(echo "$1" | tr A-F a-f) p=$(echo "$2" | tr A-F a-f)
  for d in /sys/class/tty/ttyACM*; do
    [ -e "$d/device/../idVendor" ] || continue
    if [ "$(cat "$d/device/../idVendor")" = "$v" ] && [ "$(cat "$d/device/../idProduct")" = "$p" ]; then
      echo "/dev/${d##*/}"
      return 0
    fi
  done
  return 1
}

# acm_present VID PID: quiet form of acm_for, for wait_for / wait_gone.
acm_present() { acm_for "$@" >/dev/null; }
