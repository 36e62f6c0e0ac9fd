# Sourced by guest tests that need a glove. A fake 5DT Data Glove 5 Ultra (USB): a
# HID gadget with the glove's vendor and product id (0x5D70:0x0010 = right hand,
# 5 sensors, wired) sending 64-byte input reports without a report id, in which the
# five sensors are big-endian 12-bit words 0, 3, 6, 9, 12 (the layout VRPN's
# vrpn_Analog_5dtUSB reads; see docs/INPUTS.md). Needs usb.sh.

FAKE5DT=fake5dt
FAKE5DT_VID=5D70
FAKE5DT_PID=0010
# Vendor page 0xFF00, one 64-byte input report.
FAKE5DT_DESC="06 00 ff 09 01 a1 01 15 00 26 ff 00 75 08 95 40 09 01 81 02 c0"

# fake5dt_report FILE THUMB INDEX MIDDLE RING LITTLE: writes one 64-byte report.
fake5dt_report() {
  local out=$1 w=0 hex="" v
  shift
  local words="$1 0 0 $2 0 0 $3 0 0 $4 0 0 $5 0 0 0"
  for v in $words; do
    hex="$hex\\x$(printf %02x $((v / 256)))\\x$(printf %02x $((v % 256)))"
    w=$((w + 1))
  done
  # 16 words = 32 bytes; the other 32 bytes of the report are zero.
  while [ $w -lt 32 ]; do
    hex="$hex\\x00\\x00"
    w=$((w + 1))
  done
  printf "$hex" >"$out"
}

# fake5dt_plug UDC / fake5dt_unplug: create+bind / unbind the glove.
fake5dt_plug() {
  [ -d "$GADGETS/$FAKE5DT" ] || hid_gadget $FAKE5DT 0x$FAKE5DT_VID 0x$FAKE5DT_PID 64 "$FAKE5DT_DESC" || return 1
  gadget_bind $FAKE5DT "$1"
}
fake5dt_unplug() { gadget_unbind $FAKE5DT; }

# fake5dt_stream FILE...: sends the reports in turn, about 60 per second, forever
# (run it in the background). Under TCG a fork+exec costs tens of milliseconds, so
# the loop uses shell builtins only: printf writes each report with one write()
# to a descriptor kept open, and `read -t` on a FIFO nobody writes is the sleep.
# A write blocks while the host does not poll (no reader has the hidraw node
# open), as with a real device whose reports nobody fetches. The node is checked
# to be a character device first: writing to a missing /dev/hidgN would create a
# regular file that then shadows the real node for good.
fake5dt_stream() {
  local dev f reports="" r
  dev=$(hidg_for $FAKE5DT) || return 1
  for f in "$@"; do
    reports="$reports $(od -An -v -tx1 "$f" | tr -d ' \n' | sed 's/\(..\)/\\x\1/g')"
  done
  [ -p /tmp/fake5dt.tick ] || mkfifo /tmp/fake5dt.tick
  while :; do
    if [ -c "$dev" ]; then
      {
        while :; do
          for r in $reports; do
            printf "$r" >&3 || break 2
            read -t 0.013 _ <>/tmp/fake5dt.tick
          done
        done
      } 3>>"$dev" 2>/dev/null
    fi
    read -t 0.1 _ <>/tmp/fake5dt.tick
  done
}
