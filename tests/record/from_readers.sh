#!/usr/bin/env bash
# glovectl record --from hid|can (issue 13): the HID and CAN outputs, written by
# glovebridge-emit through the simulator stand-ins (a report file, a candump
# log), read back through glovectl's own hid/can decoders run as the reader, give
# the joint CSV of the poses that were sent (within the wire's resolution and the
# CSV's 4 decimals); a failing reader is reported and nothing is written.
set -euo pipefail
glovectl=$1 emit=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$work"
"$emit" --sink "hid-file path=$work/hid.bin" --count 60 --rate 2000 --linger-ms 0 --json > sent-hid.jsonl
"$emit" --sink "can-log path=$work/can.log iface=vcan0" --count 50 --rate 2000 --linger-ms 0 --json > sent-can.jsonl
"$glovectl" record --from hid --reader "--file $work/hid.bin" --out hid.csv
"$glovectl" record --from can --out can.csv < can.log
# Every sent pose, in order, within HID's 0.01 and CAN's 0.1 degree steps plus rounding.
/usr/bin/python3 - sent-hid.jsonl hid.csv 0.0051 sent-can.jsonl can.csv 0.051 <<'PY'
import csv, json, sys
args = sys.argv[1:]
for sent, got, tol in zip(args[0::3], args[1::3], args[2::3]):
    want = [json.loads(l)["angles"] for l in open(sent) if l.strip()]
    rows = list(csv.DictReader(open(got)))
    names = [k for k in rows[0] if k not in ("t", "trial", "motion")]
    assert len(names) == 15, names
    assert len(rows) == len(want), f"{got}: {len(rows)} rows for {len(want)} poses"
    worst = max(abs(float(r[n]) - w[k]) for r, w in zip(rows, want) for k, n in enumerate(names))
    print(f"{got}: {len(rows)} poses, worst difference {worst:.4f} degrees")
    assert worst <= float(tol), f"{got}: {worst} > {tol}"
PY
if "$glovectl" record --from hid --reader "--file $work/missing.bin" --out bad.csv 2> bad.err; then
  fail "a reader that cannot open its file must fail the recording"
fi
grep -q "cannot open $work/missing.bin" bad.err || fail "the reader's own reason is not shown: $(cat bad.err)"
grep -q "exited with status 1: nothing written" bad.err || fail "the failure is not named: $(cat bad.err)"
[ ! -e bad.csv ] || fail "a failed recording wrote a file"
echo "record from hid and can: ok"
