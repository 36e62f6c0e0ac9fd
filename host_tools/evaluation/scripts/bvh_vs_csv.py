#!/usr/bin/env python3
"""docs/FITTING.md's comparison of the BVH reader with the approximate CSVs:
for each joint, over the 8 ManipNet recordings, the mean and RMS of (reader -
CSV), the correlation, and the share of frames the reader reads as extension
(negative). Both files list the same frames in the same order.

    glovectl convert SOURCE.bvh --out READER.csv --motion grip   (for each file)
    bvh_vs_csv.py READER_DIR CSV_DIR
"""
import csv, math, os, sys

NAMES = ["thumb_cmc", "thumb_mcp", "thumb_ip", "index_mcp", "index_pip", "index_dip",
         "middle_mcp", "middle_pip", "middle_dip", "ring_mcp", "ring_pip", "ring_dip",
         "little_mcp", "little_pip", "little_dip"]
reader_dir, csv_dir = sys.argv[1], sys.argv[2]
pairs = {n: [] for n in NAMES}
for f in sorted(os.listdir(reader_dir)):
    a = list(csv.DictReader(open(os.path.join(reader_dir, f))))
    b = list(csv.DictReader(open(os.path.join(csv_dir, f))))
    assert len(a) == len(b), (f, len(a), len(b))
    for ra, rb in zip(a, b):
        for n in NAMES:
            pairs[n].append((float(ra[n]), float(rb[n])))
print("| joint | reader mean | CSV mean | mean (reader - CSV) | RMS (reader - CSV) | correlation | reader < 0 |")
print("|---|---|---|---|---|---|---|")
for n in NAMES:
    p = pairs[n]
    k = len(p)
    ma = sum(x for x, _ in p) / k
    mb = sum(y for _, y in p) / k
    d = [x - y for x, y in p]
    sa = math.sqrt(sum((x - ma) ** 2 for x, _ in p) / k)
    sb = math.sqrt(sum((y - mb) ** 2 for _, y in p) / k)
    cov = sum((x - ma) * (y - mb) for x, y in p) / k
    r = cov / (sa * sb) if sa > 0 and sb > 0 else float("nan")
    neg = sum(1 for x, _ in p if x < 0) / k
    print(f"| {n} | {ma:.1f} | {mb:.1f} | {sum(d) / k:+.1f} | {math.sqrt(sum(x * x for x in d) / k):.1f} "
          f"| {r:.3f} | {100 * neg:.0f} % |")
print(f"\n{len(pairs[NAMES[0]])} frames")
