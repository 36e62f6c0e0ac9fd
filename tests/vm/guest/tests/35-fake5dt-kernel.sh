# The fake 5DT glove on its own: enumerates as 5D70:0010 through dummy_hcd and its
# reports arrive byte for byte on the host side's hidraw node. Proves the stand-in
# before the bridge reads it.
. /vmtests/lib.sh
. /vmtests/usb.sh
. /vmtests/fake5dt.sh

gadget_remove $FAKE5DT
fake5dt_report /tmp/r1.bin 100 1000 2000 3000 4095
check "fake5dt: report file is 64 bytes" test "$(stat -c %s /tmp/r1.bin)" = 64
check "fake5dt: plugged into dummy_udc.1" fake5dt_plug dummy_udc.1
if ! wait_for 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID; then
  fail "fake5dt: no hidraw node for 5d70:0010"
  exit 0
fi
raw=$(hidraw_for $FAKE5DT_VID $FAKE5DT_PID)
pass "fake5dt: enumerated as $raw"
fake5dt_stream /tmp/r1.bin &
bg_track $!
dd if="$raw" bs=64 count=1 of=/tmp/r1.got 2>/dev/null &
rd=$!
bg_track $rd
wait_gone 10 pid_alive $rd
check "fake5dt: 64-byte report read back intact from $raw" cmp -s /tmp/r1.bin /tmp/r1.got
# Words 0,3,6,9,12 big-endian: 100=0x0064, 1000=0x03e8, 2000=0x07d0, 3000=0x0bb8, 4095=0x0fff.
got=$(od -An -tx1 -N26 /tmp/r1.got | tr -d ' \n')
want=0064""00000000""03e8""00000000""07d0""00000000""0bb8""00000000""0fff
check "fake5dt: sensor words where the 5DT layout puts them" test "$got" = "$want"
fake5dt_unplug
check "fake5dt: unplug removes the node" wait_gone 10 hidraw_present $FAKE5DT_VID $FAKE5DT_PID
bg_cleanup
gadget_remove $FAKE5DT
