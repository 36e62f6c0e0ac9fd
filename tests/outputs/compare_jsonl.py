#!/usr/bin/python3
"""Compares poses printed by glovebridge-emit --json (sent) with poses printed by
`glovectl hid|can --json` (received): every received pose must match the sent
pose with the same seq (16-bit), angles within 0.0051 deg, ratios within
`ratio_tol`. Also checks that at least `min_fraction` of the sent poses arrived.

usage: compare_jsonl.py sent.jsonl got.jsonl ratio_tol min_fraction"""
import json
import sys

sent = {}
for line in open(sys.argv[1]):
    p = json.loads(line)
    sent[p["seq"] & 0xFFFF] = p
got = [json.loads(l) for l in open(sys.argv[2]) if l.strip()]
ratio_tol, min_fraction = float(sys.argv[3]), float(sys.argv[4])
bad = 0
for g in got:
    s = sent.get(g["seq"])
    if s is None:
        print(f"received seq {g['seq']} was never sent")
        bad += 1
        continue
    for j, (a, b) in enumerate(zip(g["angles"], s["angles"])):
        if abs(a - b) > 0.0051:
            print(f"seq {g['seq']} joint {j}: got {a}, sent {b}")
            bad += 1
    for m, (a, b) in enumerate(zip(g["ratios"], s["ratios"])):
        if abs(a - b) > ratio_tol:
            print(f"seq {g['seq']} ratio {m}: got {a}, sent {b}")
            bad += 1
    if g["status"] != s["status"]:
        print(f"seq {g['seq']}: status {g['status']} != {s['status']}")
        bad += 1
if len(got) < min_fraction * len(sent):
    print(f"only {len(got)} of {len(sent)} poses arrived")
    bad += 1
if bad:
    sys.exit(f"{bad} mismatches")
print(f"ok: {len(got)} of {len(sent)} poses match")
