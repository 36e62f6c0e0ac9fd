# USB gadget -> dummy_hcd -> usbhid/hid-generic -> hidraw in the guest kernel, driven
# from the shell only: proves the path the bridge's gadget and the fake glove use.
. /vmtests/lib.sh
. /vmtests/usb.sh

# Vendor-defined page, one 8-byte input report, no report ID.
DESC="06 00 ff 09 01 a1 01 15 00 26 ff 00 75 08 95 08 09 01 81 02 c0"
gadget_remove vmt-k
if ! hid_gadget vmt-k 0x1209 0x0001 8 "$DESC"; then
  fail "usb: configfs HID gadget could not be created"
  exit 0
fi
check "usb: gadget bound to dummy_udc.1" gadget_bind vmt-k dummy_udc.1
if wait_for 10 hidraw_present 1209 0001; then
  raw=$(hidraw_for 1209 0001)
  pass "usb: host side enumerated the gadget as $raw (hid-generic)"
else
  fail "usb: no hidraw device for 1209:0001 after binding"
  exit 0
fi
hidg=$(hidg_for vmt-k)
check "usb: gadget side has $hidg" test -c "$hidg"

# hidraw returns one whole report per read.
dd if="$raw" bs=8 count=1 of=/tmp/hid-k.bin 2>/dev/null &
reader=$!
bg_track $reader
sleep 0.3
printf '\001\002\003\004\005\006\007\010' >"$hidg"
wait_gone 10 pid_alive $reader
got=$(od -An -tx1 /tmp/hid-k.bin | tr -d ' \n')
if [ "$got" = 0102030405060708 ]; then pass "usb: report written to $hidg read intact from $raw"; else fail "usb: $raw gave '$got'"; fi

gadget_unbind vmt-k
if wait_gone 10 hidraw_present 1209 0001; then pass "usb: unbinding the UDC removes the hidraw device"; else fail "usb: hidraw still present after unbind"; fi
gadget_bind vmt-k dummy_udc.1
if wait_for 10 hidraw_present 1209 0001; then pass "usb: rebinding enumerates the device again"; else fail "usb: no hidraw after rebind"; fi
gadget_remove vmt-k
