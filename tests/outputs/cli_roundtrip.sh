#!/bin/sh
# End-to-end through the real programs: glovebridge-emit drives a sink's
# simulator stand-in, glovectl decodes what came out, compare_jsonl.py checks it.
# Runs under a plain POSIX/busybox shell; the same steps work on a real kernel
# with the real sinks (see docs/HID.md and docs/CAN.md).
# usage: cli_roundtrip.sh EMIT GLOVECTL GADGET_TOOL WORKDIR
set -eu
# Waits below are bounded generously (20 s) so a busy machine only slows them.
emit=$1 glovectl=$2 gadget=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
mkdir -p "$work"
cd "$work"
rm -f hid.bin can.log canfd.log sent-*.jsonl got-*.jsonl hid.sock

echo "--- hid-file: emit -> file -> glovectl hid --file"
"$emit" --sink "hid-file path=$work/hid.bin" --count 120 --rate 2000 --linger-ms 0 --json > sent-hid.jsonl
"$glovectl" hid --file hid.bin --json > got-hid.jsonl
$py "$here/compare_jsonl.py" sent-hid.jsonl got-hid.jsonl 0.00006 1.0

echo "--- hid-file socket: emit -> unix datagram socket -> glovectl hid --socket"
"$glovectl" hid --socket "$work/hid.sock" --json --count 50 --timeout-ms 10000 > got-sock.jsonl &
reader=$!
i=0
while [ ! -S hid.sock ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
# The sink never blocks: when the reader is late (a busy machine; the kernel
# queues only net.unix.max_dgram_qlen datagrams, 10 by default) it drops. So
# every pose that arrives must match, but only some need arrive: at 50 Hz a
# reader that runs at all in that second gets far more than 30 %.
"$emit" --sink "hid-file socket=$work/hid.sock" --count 50 --rate 50 --json > sent-sock.jsonl
wait $reader
$py "$here/compare_jsonl.py" sent-sock.jsonl got-sock.jsonl 0.00006 0.3

echo "--- can-log: emit -> candump log -> glovectl can (stdin)"
"$emit" --sink "can-log path=$work/can.log iface=vcan0" --count 100 --rate 2000 --linger-ms 0 --json > sent-can.jsonl
"$glovectl" can --json < can.log > got-can.jsonl
$py "$here/compare_jsonl.py" sent-can.jsonl got-can.jsonl 0.0026 1.0

echo "--- can-log fd extended: emit -> candump log -> glovectl can --extended --base"
"$emit" --sink "can-log path=$work/canfd.log fd=yes extended=yes base=0x18FF0000" --count 100 --rate 2000 --linger-ms 0 --json > sent-canfd.jsonl
"$glovectl" can --json --extended --base 0x18FF0000 < canfd.log > got-canfd.jsonl
$py "$here/compare_jsonl.py" sent-canfd.jsonl got-canfd.jsonl 0.0026 1.0

echo "--- a bad log line is reported with its line and column, and skipped"
{ head -n 3 can.log; echo "(1.5) vcan0 301#00"; tail -n +4 can.log; } | "$glovectl" can --json > got-bad.jsonl 2> bad.err
grep -q "stdin:4: column 5: expected 6 digits of microseconds (skipped)" bad.err
grep -q '"bad_lines":1' bad.err

echo "--- opengloves pty: emit -> its own pty (through a link) -> a reader"
rm -f og.link og.txt
"$emit" --sink "opengloves pty=yes link=$work/og.link" --count 200 --rate 100 > /dev/null &
emitter=$!
i=0
while [ ! -e og.link ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
$py -c "
import os, sys
fd = os.open('og.link', os.O_RDONLY | os.O_NOCTTY)
data = b''
while data.count(b'\\n') < 20:
    chunk = os.read(fd, 4096)
    if not chunk: break
    data += chunk
lines = data.split(b'\\n')[:20]
for l in lines:
    assert l[:1] == b'A' and b'(EAD)' in l, l
print('ok: 20 whole OpenGloves lines read from the pty')
"
wait $emitter

echo "--- report descriptor check: equal passes, one changed byte fails with exit 3"
"$gadget" descriptor | $py -c "import sys; sys.stdout.buffer.write(bytes.fromhex(sys.stdin.read().strip()))" > desc.bin
"$glovectl" hid --check-descriptor desc.bin
$py -c "import sys; b=bytearray(open('desc.bin','rb').read()); b[20]^=1; open('desc-bad.bin','wb').write(b)"
set +e
"$glovectl" hid --check-descriptor desc-bad.bin 2> desc.err
rc=$?
set -e
[ $rc -eq 3 ] || { echo "expected exit 3, got $rc"; exit 1; }
grep -q "byte 20" desc.err
echo "all cli round trips passed"
