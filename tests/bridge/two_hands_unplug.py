#!/usr/bin/python3
"""Two gloves, one bridge: unplugging one hand never stalls the other.

usage: two_hands_unplug.py GLOVEBRIDGE SIM_SERIAL_GLOVE WORKDIR

Real parts only: the bridge binary reads two simulated 5DT DG5 serial gloves
(glovebridge-sim-serial-glove, each on its own pseudo-terminal, with the real
handshake; the left one is a left glove). Once both hands stream, the left
glove is unplugged (its emulator stops: the pty goes, its link with it). While
it is gone the right hand must go on: at least 4 s of its frames arrive, its
sequence numbers have no gap, and no two of its frames are more than 1.5 s
apart in the glove's time (a bridge that waited on the missing glove's read,
its silence timeout or its reopen would show that gap). The left hand must be
reported lost once, then come back when its glove is plugged in again. The
same again for a glove that falls silent with its port still open (SIGSTOP).

Every wait is on an event (a line, a count) with a generous bound (60 s), so a
busy machine makes the test slower, not wrong."""
import json
import os
import signal
import subprocess
import sys
import time

BOUND_S = 60


def fail(msg):
    sys.exit("two_hands_unplug: FAIL: " + msg)


def start_glove(tool, link, left):
    args = [tool, "--model", "dg5", "--link", link, "--rate", "75"] + (["--left"] if left else [])
    p = subprocess.Popen(args, stdout=subprocess.PIPE, text=True)
    line = p.stdout.readline()  # {"event":"ready",...} once the link exists
    if '"ready"' not in line:
        fail(f"{link}: the glove emulator did not start: {line!r}")
    return p


class Output:
    """The bridge's JSON lines, read as they come (the file grows)."""

    def __init__(self, path):
        self.path, self.pos, self.partial = path, 0, ""
        self.poses = {"left": [], "right": []}

    def update(self):
        with open(self.path) as f:
            f.seek(self.pos)
            data = f.read()
            self.pos = f.tell()
        data = self.partial + data
        lines = data.split("\n")
        self.partial = lines.pop()
        for line in lines:
            p = json.loads(line)
            self.poses[p["hand"]].append(p)


def wait_for(what, pred, out=None):
    end = time.monotonic() + BOUND_S
    while time.monotonic() < end:
        if out:
            out.update()
        if pred():
            return
        time.sleep(0.05)
    fail(f"waited {BOUND_S} s for {what}")


def main():
    bridge, tool, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    left_link, right_link = f"{work}/left-glove", f"{work}/right-glove"
    board = f"{work}/two.board"
    with open(board, "w") as f:
        f.write("board two-serial-gloves\n"
                f"source 5dt-serial hand=left model=dg5 device={left_link} retry_ms=200\n"
                f"source 5dt-serial hand=right model=dg5 device={right_link} retry_ms=200\n"
                "sink json\n")
    out_path, err_path = f"{work}/poses.jsonl", f"{work}/stderr.txt"
    left = start_glove(tool, left_link, True)
    right = start_glove(tool, right_link, False)
    with open(out_path, "w") as out_f, open(err_path, "w") as err_f:
        gb = subprocess.Popen([bridge, "--board", board, "--view", "json", "--stats"],
                              stdout=out_f, stderr=err_f)
    out = Output(out_path)
    err = lambda: open(err_path).read()  # noqa: E731
    try:
        wait_for("both hands streaming (50 poses each)",
                 lambda: len(out.poses["left"]) >= 50 and len(out.poses["right"]) >= 50, out)
        # Unplug the left glove.
        left.send_signal(signal.SIGTERM)
        left.wait(timeout=BOUND_S)
        wait_for("the left hand reported lost", lambda: "left hand: glove lost" in err(), out)
        lost_at = len(out.poses["right"])
        wait_for("4 s of right-hand poses while the left glove is out",
                 lambda: len(out.poses["right"]) >= lost_at + 300, out)
        still_lost = "left hand: glove back" not in err()
        windows = [out.poses["right"][lost_at - 1:]]
        # Plug it in again.
        left = start_glove(tool, left_link, True)
        wait_for("the left hand back", lambda: "left hand: glove back" in err(), out)
        back_at = len(out.poses["left"])
        wait_for("left-hand poses again", lambda: len(out.poses["left"]) >= back_at + 20, out)
        # A glove that falls silent with its port still there (SIGSTOP): the
        # source waits out its silence, then retries the handshake.
        left.send_signal(signal.SIGSTOP)
        wait_for("the silent left hand reported lost", lambda: "(loss 2)" in err(), out)
        silent_at = len(out.poses["right"])
        wait_for("4 s of right-hand poses while the left glove is silent",
                 lambda: len(out.poses["right"]) >= silent_at + 300, out)
        windows.append(out.poses["right"][silent_at - 1:])
        left.send_signal(signal.SIGCONT)
        wait_for("the left hand back after its silence", lambda: "reconnect 2" in err(), out)
    finally:
        gb.send_signal(signal.SIGTERM)
        try:
            gb.wait(timeout=BOUND_S)
        finally:
            for p in (left, right):
                if p.poll() is None:
                    p.send_signal(signal.SIGTERM)
                    p.wait(timeout=BOUND_S)
    out.update()

    if not still_lost:
        fail("the left glove was back before 4 s of right-hand poses had come")
    r = out.poses["right"]
    gaps = [b["seq"] - a["seq"] for a, b in zip(r, r[1:]) if b["seq"] - a["seq"] != 1]
    if gaps:
        fail(f"the right hand's sequence has gaps: {gaps[:5]}")
    worst = max(b["t"] - a["t"] for w in windows for a, b in zip(w, w[1:]))
    if worst > 1.5:
        fail(f"the right hand stalled {worst:.3f} s while the left glove was out")
    # Each loss is published once: the last good angles, marked lost.
    lost = [a for a, b in zip(out.poses["left"], out.poses["left"][1:] + [None])
            if a["status"] & 4 and not (b and b["status"] & 4)]
    if len(lost) != 2 or sum(p["status"] & 4 != 0 for p in out.poses["left"]) != 2:
        fail("each of the left hand's two losses should be published once")
    if any(p["status"] & 4 for p in r):
        fail("the right hand was marked lost")
    if gb.returncode != 0:
        fail(f"the bridge exited with {gb.returncode}: {err()}")
    print(f"two_hands_unplug: ok: right {len(r)} poses (no gap), "
          f"{' and '.join(str(len(w) - 1) for w in windows)} of them while the left glove was "
          f"unplugged / silent, worst gap {worst * 1000:.1f} ms; left {len(out.poses['left'])} "
          "poses, lost twice (once each) and back")


if __name__ == "__main__":
    main()
