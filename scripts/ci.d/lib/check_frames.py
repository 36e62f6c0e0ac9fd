"""Checks the bridge's JSON-lines output: check_frames.py FILE N.

Exactly N lines, each one JSON object with consecutive "seq" from 0, the 15
joint angles (finite, within -90..180 degrees), mix ratios that sum to 1, and an
integer status. Prints the first problem with its line number and exits 1.
"""
import json
import math
import sys

JOINTS = [f"{finger}_{joint}" for finger in ("index", "middle", "ring", "little")
          for joint in ("mcp", "pip", "dip")] + ["thumb_cmc", "thumb_mcp", "thumb_ip"]


def problem(path, line, text):
    print(f"{path}:{line}: {text}")
    sys.exit(1)


def main():
    path, want = sys.argv[1], int(sys.argv[2])
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    if len(lines) != want:
        problem(path, len(lines), f"{len(lines)} lines, expected {want}")
    for i, text in enumerate(lines):
        n = i + 1
        try:
            frame = json.loads(text)
        except json.JSONDecodeError as e:
            problem(path, n, f"not JSON: {e}")
        if frame.get("seq") != i:
            problem(path, n, f"seq {frame.get('seq')!r}, expected {i}")
        angles = frame.get("angles", {})
        if sorted(angles) != sorted(JOINTS):
            problem(path, n, f"angle keys {sorted(angles)}")
        for name, value in angles.items():
            if not isinstance(value, (int, float)) or not math.isfinite(value) or not -90 <= value <= 180:
                problem(path, n, f"angle {name} = {value!r}")
        ratios = frame.get("ratios", {})
        if not ratios or abs(sum(ratios.values()) - 1.0) > 0.01:
            problem(path, n, f"ratios {ratios} do not sum to 1")
        if not isinstance(frame.get("status"), int):
            problem(path, n, f"status {frame.get('status')!r}")


if __name__ == "__main__":
    main()
