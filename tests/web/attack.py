#!/usr/bin/env python3
"""Attacks a running glovebridge web view on loopback (issue 27, must-hold 1).

One single-threaded poll() loop drives every socket; each attack is bounded in
count and time. The attacker speaks from 127.0.0.1; a probe viewer from
127.0.0.2 (another machine, as the server's per-address limits see it) opens
/events during each attack and must get a frame within --probe-bound seconds.
The bridge's resident memory (VmRSS, /proc/PID/status) is sampled every 100 ms
throughout and must stay within --rss-bound MB of the level before the first
attack, and come back within --rss-back MB once the attack's connections are
gone.

  attack.py --port P --pid PID [--only NAME ...]

Attacks: header (one request of 100 MB of header lines), body (a 100 MB body),
idle (500 connections that send nothing), idle-spread (the same from 50
addresses), trickle (50 connections sending a
header byte every 0.5 s), stalled (20 viewers of /events that never read).
Prints one line per measurement and a JSON summary last; exits 1 if a bound
failed. Python 3 standard library only.
"""
import argparse
import errno
import json
import select
import socket
import sys
import time

MB = 1_000_000


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def connect(port, src="127.0.0.1", rcvbuf=0):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    if rcvbuf:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
    s.bind((src, 0))
    s.setblocking(False)
    e = s.connect_ex(("127.0.0.1", port))
    if e not in (0, errno.EINPROGRESS):
        s.close()
        return None
    return s


def http_get(port, path, src="127.0.0.3", bound=10.0):
    """A short blocking GET (the loop's own checks, not an attack): the body."""
    with socket.create_connection(("127.0.0.1", port), timeout=bound, source_address=(src, 0)) as s:
        s.sendall(f"GET {path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n".encode())
        data = b""
        end = time.monotonic() + bound
        while time.monotonic() < end:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
        return data.split(b"\r\n\r\n", 1)[-1]


class Loop:
    """poll() over the attack's sockets, the probe and the RSS sampler."""

    def __init__(self, args):
        self.a = args
        self.poll = select.poll()
        self.handlers = {}  # fd -> callable(events)
        self.rss_max = 0
        self.rss_samples = 0

    def add(self, sock, events, handler):
        self.handlers[sock.fileno()] = handler
        self.poll.register(sock.fileno(), events)

    def modify(self, sock, events):
        self.poll.modify(sock.fileno(), events)

    def drop(self, sock):
        fd = sock.fileno()
        if fd in self.handlers:
            self.poll.unregister(fd)
            del self.handlers[fd]
        sock.close()

    def run(self, seconds, tick=None, done=None):
        end = time.monotonic() + seconds
        next_rss = 0.0
        while True:
            now = time.monotonic()
            if now >= end or (done and done()):
                return
            if now >= next_rss:
                self.rss_max = max(self.rss_max, rss_kb(self.a.pid))
                self.rss_samples += 1
                next_rss = now + 0.1
            if tick:
                tick(now)
            for fd, ev in self.poll.poll(max(1, int(min(end - now, next_rss - now, 0.05) * 1000))):
                h = self.handlers.get(fd)
                if h:
                    h(ev)


class Probe:
    """A viewer from another address: connect, GET /events, time to the first frame."""

    def __init__(self, loop, port, token_header=""):
        self.loop, self.t0, self.buf, self.latency, self.status = loop, time.monotonic(), b"", None, None
        self.s = connect(port, "127.0.0.2")
        self.req = f"GET /events HTTP/1.1\r\nHost: x\r\n{token_header}\r\n".encode()
        self.sent = False
        loop.add(self.s, select.POLLOUT | select.POLLIN, self.on)

    def on(self, ev):
        if ev & select.POLLOUT and not self.sent:
            try:
                self.s.send(self.req)
            except OSError:
                self.close()
                return
            self.sent = True
            self.loop.modify(self.s, select.POLLIN)
            return
        if ev & (select.POLLIN | select.POLLHUP | select.POLLERR):
            try:
                chunk = self.s.recv(65536)
            except OSError:
                chunk = b""
            if not chunk:
                self.close()
                return
            self.buf += chunk
            if self.status is None and b"\r\n" in self.buf:
                self.status = int(self.buf.split(b" ", 2)[1])
            if b"data: {\"seq\"" in self.buf and self.latency is None:
                self.latency = time.monotonic() - self.t0
                self.close()

    def close(self):
        if self.s:
            self.loop.drop(self.s)
            self.s = None


def probe_during(loop, port, seconds, tick=None):
    """Runs the loop for `seconds` with a probe started 1 s in (the attack at its peak)."""
    state = {"probe": None}

    def t(now):
        if tick:
            tick(now)
        if state["probe"] is None and now - start >= 1.0:
            state["probe"] = Probe(loop, port)

    start = time.monotonic()
    loop.run(seconds, t)
    p = state["probe"]
    if p and p.s:
        p.close()
    return p.latency if p else None, p.status if p else None


def attack_flood(loop, port, kind):
    """One request of 100 MB: header lines, or a body after a short header."""
    s = connect(port)
    line = b"X-Flood-%07d: " + b"a" * 79 + b"\r\n"  # 100 bytes a line, 1,000,000 lines
    if kind == "header":
        head = b"GET / HTTP/1.1\r\nHost: x\r\n"
    else:
        head = b"POST / HTTP/1.1\r\nHost: x\r\nContent-Length: %d\r\n\r\n" % (100 * MB)
    st = {"sent": 0, "pending": head, "lines": 0, "closed_at": None, "reply": b""}
    total = 100 * MB

    def on(ev):
        if ev & select.POLLOUT and st["sent"] < total + len(head):
            while True:
                if not st["pending"]:
                    if st["sent"] >= total:
                        break
                    n = min(1000, (total - st["sent"]) // 100 + 1)
                    st["pending"] = b"".join(
                        (line % (st["lines"] + i)) if kind == "header" else b"b" * 100 for i in range(n))
                    st["lines"] += n
                try:
                    k = s.send(st["pending"])
                except BlockingIOError:
                    break
                except OSError:
                    finish()
                    return
                st["sent"] += k
                st["pending"] = st["pending"][k:]
        if ev & (select.POLLIN | select.POLLHUP | select.POLLERR):
            try:
                chunk = s.recv(65536)
            except OSError:
                chunk = b""
            st["reply"] += chunk
            if not chunk:
                finish()

    def finish():
        if st["closed_at"] is None:
            st["closed_at"] = time.monotonic() - t0
            loop.drop(s)

    t0 = time.monotonic()
    loop.add(s, select.POLLOUT | select.POLLIN, on)
    latency, status = probe_during(loop, port, 8.0)
    if st["closed_at"] is None:
        loop.drop(s)
    reply = st["reply"].split(b"\r\n", 1)[0].decode(errors="replace")
    return {"bytes_taken": st["sent"], "reply": reply, "closed_after_s": st["closed_at"],
            "probe_s": latency, "probe_status": status}


def attack_many(loop, port, n, first, every=None, seconds=12.0, rcvbuf=0, sources=("127.0.0.1",)):
    """n connections sending `first`, then (if `every`) one byte per `every` s; never reading
    when rcvbuf is set. Counts how many the server refused at once and closed later."""
    conns = {}
    t0 = time.monotonic()
    closed = []

    def opener(s):
        state = {"sent": False, "last": 0.0}

        def on(ev):
            if ev & select.POLLOUT and not state["sent"]:
                try:
                    if first:
                        s.send(first)
                except OSError:
                    gone()
                    return
                state["sent"] = True
                state["last"] = time.monotonic()
                loop.modify(s, select.POLLRDHUP | (select.POLLIN if not rcvbuf else 0))
                return
            if ev & (select.POLLRDHUP | select.POLLHUP | select.POLLERR):
                gone()
            elif ev & select.POLLIN:
                try:
                    if not s.recv(65536):
                        gone()
                except OSError:
                    gone()

        def gone():
            closed.append(time.monotonic() - t0)
            conns.pop(s.fileno(), None)
            loop.drop(s)

        conns[s.fileno()] = (s, state)
        return on

    for i in range(n):
        s = connect(port, sources[i % len(sources)], rcvbuf=rcvbuf)
        if s is None:
            closed.append(0.0)
            continue
        loop.add(s, select.POLLOUT | select.POLLRDHUP, opener(s))

    def tick(now):
        if not every:
            return
        for fd, (s, st) in list(conns.items()):
            if st["sent"] and now - st["last"] >= every:
                try:
                    s.send(b"X")
                except OSError:
                    pass
                st["last"] = now

    latency, status = probe_during(loop, port, seconds, tick)
    # What the server still holds, asked before the attacker lets go (a stream
    # the server has closed can look open from here: its FIN waits behind the
    # bytes this side never read).
    held = json.loads(http_get(port, "/stats"))
    still = len(conns)
    for s, _ in list(conns.values()):
        loop.drop(s)
    at_once = sum(1 for c in closed if c < 0.5)
    return {"connections": n, "closed_at_once": at_once, "closed_later": len(closed) - at_once,
            "last_close_s": round(max(closed), 2) if closed else None,
            "open_here_at_end": still, "server_open_at_end": held["open"] - 1,
            "server_streams_at_end": held["clients"],
            "probe_s": latency, "probe_status": status}


def wait_quiet(loop, port, bound=30.0):
    """Until the server has no connection but our own /stats (bounded)."""
    end = time.monotonic() + bound
    st = {}
    while time.monotonic() < end:
        st = json.loads(http_get(port, "/stats"))
        if st.get("open", 0) <= 1:
            break
        loop.run(0.5)
    return st


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--pid", type=int, required=True)
    ap.add_argument("--only", nargs="*", default=["header", "body", "idle", "trickle", "stalled"])
    ap.add_argument("--rss-bound", type=float, default=8.0, help="MB above the start, at most")
    ap.add_argument("--rss-back", type=float, default=1.0, help="MB above the start after each")
    ap.add_argument("--probe-bound", type=float, default=2.0, help="s to a new viewer's frame")
    a = ap.parse_args()
    loop = Loop(a)
    ok = True
    # A real viewer first, so the page's own costs are in the start level.
    for path in ("/", "/app.js", "/three/three.module.js", "/three/three.core.js", "/stats"):
        http_get(a.port, path)
    loop.run(1.0)
    base = rss_kb(a.pid)
    loop.rss_max = base
    print(f"attack: bridge pid {a.pid} at {base / 1000:.1f} MB resident before the attacks")
    results = {"rss_start_mb": base / 1000}
    plans = {
        "header": lambda: attack_flood(loop, a.port, "header"),
        "body": lambda: attack_flood(loop, a.port, "body"),
        "idle": lambda: attack_many(loop, a.port, 500, b"", seconds=9.0),
        # The same from 50 addresses (127.1.0.1 ...): the cap on all connections, not
        # the per-address one, is what holds.
        "idle-spread": lambda: attack_many(loop, a.port, 500, b"", seconds=9.0,
                                           sources=[f"127.1.0.{i}" for i in range(1, 51)]),
        "trickle": lambda: attack_many(loop, a.port, 50, b"GET / HTTP/1.1\r\nHost: x\r\n",
                                       every=0.5, seconds=9.0),
        "stalled": lambda: attack_many(loop, a.port, 20, b"GET /events HTTP/1.1\r\nHost: x\r\n\r\n",
                                       seconds=25.0, rcvbuf=4096),
    }
    for name in a.only:
        t0 = time.monotonic()
        loop.rss_max = rss_kb(a.pid)
        r = plans[name]()
        r["took_s"] = round(time.monotonic() - t0, 1)
        r["rss_peak_mb"] = loop.rss_max / 1000
        quiet = wait_quiet(loop, a.port)
        after = rss_kb(a.pid)
        r["rss_after_mb"] = after / 1000
        r["stats_after"] = quiet
        grew = (loop.rss_max - base) / 1000
        back = (after - base) / 1000
        fails = []
        if grew > a.rss_bound:
            fails.append(f"resident memory grew {grew:.1f} MB (bound {a.rss_bound})")
        if back > a.rss_back:
            fails.append(f"resident memory stayed {back:.1f} MB up (bound {a.rss_back})")
        if r["probe_s"] is None or r["probe_s"] > a.probe_bound:
            fails.append(f"a new viewer got no frame within {a.probe_bound} s "
                         f"(status {r['probe_status']}, {r['probe_s']})")
        if name in ("idle", "idle-spread", "trickle", "stalled") and r["server_open_at_end"] > 0:
            fails.append(f"the server still holds {r['server_open_at_end']} attack connections")
        if name in ("header", "body") and r["closed_after_s"] is None:
            fails.append("the server never closed the 100 MB request")
        r["failures"] = fails
        ok = ok and not fails
        results[name] = r
        print(f"attack {name}: {'ok' if not fails else 'FAIL'}  peak +{grew:.2f} MB, after "
              f"+{back:.2f} MB, new viewer's first frame in "
              f"{r['probe_s'] if r['probe_s'] is None else round(r['probe_s'], 3)} s  "
              + json.dumps({k: v for k, v in r.items() if k not in ('stats_after', 'failures')}))
        for f in fails:
            print(f"attack {name}: FAIL {f}")
    results["rss_samples"] = loop.rss_samples
    print(json.dumps(results))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
