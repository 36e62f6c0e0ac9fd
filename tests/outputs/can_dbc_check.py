#!/usr/bin/python3
"""Decodes the CAN sink's candump logs with the project's DBC through canmatrix
(an independent decoder) and compares every signal with the poses that were sent.

usage: can_dbc_check.py glovebridge.dbc DIR   (DIR from outputs_can_dbc_gen)

The log lines are parsed here with a regular expression, not with the project's
parser; the expected curls are computed from the table in docs/OPENGLOVES.md (the
generator's poses carry curls from 0 degrees) and checked against the curls the
generator reports; the gesture signals against the pose's gesture fields."""
import json
import logging
import re
import sys

logging.disable(logging.WARNING)  # canmatrix warns about optional formats it lacks
import canmatrix.formats  # noqa: E402

FULL_CURL = [120, 50, 70] + [90, 100, 70] * 4
FINGERS = [("Thumb", ["Cmc", "Mcp", "Ip"])] + [
    (f, ["Mcp", "Pip", "Dip"]) for f in ("Index", "Middle", "Ring", "Little")]
LINE = re.compile(r"^\((\d+)\.(\d{6})\) (\S+) ([0-9A-F]{3}|[0-9A-F]{8})#(#[0-9A-F])?([0-9A-F]*)$")


def curl(angles, finger):
    c = [min(max(angles[3 * finger + j] / FULL_CURL[3 * finger + j], 0.0), 1.0) for j in range(3)]
    return sum(c) / 3


def check_gestures(check, tag, got, want):
    check(f"{tag} Gesture5dt", got["Gesture5dt"], want["gesture"], 0)
    for bit, name in enumerate(("Grab", "Pinch", "Trigger")):
        check(f"{tag} {name}", got[name], (want["buttons"] >> bit) & 1, 0)
    for k, (finger, _) in enumerate(FINGERS):
        check(f"{tag} {finger}Open", got[finger + "Open"], (want["fingers_open"] >> k) & 1, 0)
        check(f"{tag} {finger}Closed", got[finger + "Closed"], (want["fingers_closed"] >> k) & 1, 0)


def read_log(path):
    frames = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            m = LINE.match(line.rstrip("\n"))
            if not m:
                sys.exit(f"{path}:{n}: not a candump log line: {line!r}")
            frames.append((int(m.group(4), 16), m.group(5) is not None, bytes.fromhex(m.group(6))))
    return frames


def main():
    db = canmatrix.formats.loadp_flat(sys.argv[1])
    work = sys.argv[2]
    poses = [json.loads(l) for l in open(f"{work}/poses.jsonl")]
    failures = []

    def check(what, got, want, tol):
        if abs(got - want) > tol:
            failures.append(f"{what}: decoded {got}, sent {want}")

    # Classic: gather each pose's frames until its status frame (sent last),
    # each hand apart: GB_* the right hand's messages, GBL_* the left's.
    pending, decoded = {"GB_": {}, "GBL_": {}}, {"GB_": [], "GBL_": []}
    for can_id, fd, data in read_log(f"{work}/classic.log"):
        frame = db.frame_by_id(canmatrix.ArbitrationId(can_id))
        if frame is None or fd:
            sys.exit(f"classic log: frame 0x{can_id:X} not in the DBC")
        if len(data) != frame.size:
            sys.exit(f"classic log: 0x{can_id:X} has {len(data)} bytes, DBC says {frame.size}")
        values = {k: float(v.raw_value * v.signal.factor + v.signal.offset)
                  for k, v in frame.decode(data).items()}
        hand = frame.name.split("_")[0] + "_"
        pending[hand].update(values)
        if frame.name == hand + "Status":
            decoded[hand].append(pending[hand])
            pending[hand] = {}
    for hand, got_poses in decoded.items():
        if len(got_poses) != len(poses):
            sys.exit(f"classic {hand}*: {len(got_poses)} poses decoded, {len(poses)} sent")
    gestures_seen = set()
    for hand, got, want in [(h, g, w) for h in decoded for g, w in zip(decoded[h], poses)]:
        tag = f"classic {hand}* seq {want['seq']}"
        check_gestures(check, tag, got, want)
        check(f"{tag} GestureSeq8", got["GestureSeq8"], want["seq"] & 0xFF, 0)
        gestures_seen.add((want["gesture"], want["buttons"]))
        for k in range(5):
            check(f"{tag} curl {k} (generator)", want["curl"][k], curl(want["angles"], k), 1e-4)
        check(f"{tag} Seq", got["Seq"], want["seq"] & 0xFFFF, 0)
        check(f"{tag} Status", got["Status"], want["status"], 0)
        check(f"{tag} MotionCount", got["MotionCount"], want["motion_count"], 0)
        for k, (finger, joints) in enumerate(FINGERS):
            for j, joint in enumerate(joints):
                check(f"{tag} {finger}{joint}", got[finger + joint], want["angles"][3 * k + j], 0.0051)
            check(f"{tag} {finger}Curl", got[finger + "Curl"], curl(want["angles"], k), 0.0026)
            check(f"{tag} {finger}Seq8", got[finger + "Seq8"], want["seq"] & 0xFF, 0)
        for m, r in enumerate(want["ratios"]):
            check(f"{tag} Ratio{m}", got[f"Ratio{m}"], r, 0.0026)

    fd_frames = read_log(f"{work}/fd.log")
    if len(fd_frames) != 2 * len(poses):
        sys.exit(f"fd: {len(fd_frames)} frames, {len(poses)} poses sent for each hand")
    # Right, then left, for each pose.
    for k, (can_id, fd, data) in enumerate(fd_frames):
        want = poses[k // 2]
        frame = db.frame_by_id(canmatrix.ArbitrationId(can_id))
        if frame is None or not fd or not frame.is_fd or len(data) != frame.size:
            sys.exit(f"fd log: 0x{can_id:X} does not match an FD frame of the DBC")
        hand = "GB_" if k % 2 == 0 else "GBL_"
        if frame.name != hand + "PoseFD":
            sys.exit(f"fd log: 0x{can_id:X} is {frame.name}, expected {hand}PoseFD")
        got = {k: float(v.raw_value * v.signal.factor + v.signal.offset)
               for k, v in frame.decode(data).items()}
        tag = f"fd {hand}* seq {want['seq']}"
        check_gestures(check, tag, got, want)
        check(f"{tag} Seq", got["Seq"], want["seq"] & 0xFFFF, 0)
        check(f"{tag} MotionCount", got["MotionCount"], want["motion_count"], 0)
        for k, (finger, joints) in enumerate(FINGERS):
            for j, joint in enumerate(joints):
                check(f"{tag} {finger}{joint}", got[finger + joint], want["angles"][3 * k + j], 0.0051)
            check(f"{tag} {finger}Curl", got[finger + "Curl"], curl(want["angles"], k), 0.0026)
        for m, r in enumerate(want["ratios"]):
            check(f"{tag} Ratio{m}", got[f"Ratio{m}"], r, 0.0026)

    if len(gestures_seen) < 3:
        failures.append(f"the poses show only {sorted(gestures_seen)}: too few gestures to check")
    if failures:
        print("\n".join(failures[:40]))
        sys.exit(f"{len(failures)} signal mismatches")
    print(f"ok: {len(poses)} classic and {len(poses)} FD poses of each hand decoded with the DBC "
          "match what was sent")


if __name__ == "__main__":
    main()
