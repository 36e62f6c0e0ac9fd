#!/usr/bin/env python3
"""Worst-case stack depth of a function in a linked Thumb-2 image.

Reads `arm-none-eabi-objdump -d` of the image: each function's frame is what its
prologue reserves (push/stmdb of registers, vpush of FPU registers,
str/strd with a pre-decremented sp, sub sp, #n),
the call graph is its bl/blx/b.w targets that are other functions. The core has
no recursion and no function pointers, so the deepest path from the entry is
the most the call can use. Prints one line per function on that path.
usage: stack_depth.py <objdump -d output> <mangled entry symbol>
"""
import re
import sys



def register_count(text):
    """Registers in a push/vpush list such as `r4-r7, lr` or `d8-d15`."""
    n = 0
    for r in text.replace(" ", "").split(","):
        if "-" in r:
            a, b = r.split("-")
            n += int(b[1:]) - int(a[1:]) + 1 if a[1:].isdigit() else 1
        else:
            n += 1
    return n


lines = open(sys.argv[1]).read().splitlines()
entry = sys.argv[2]
head = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")
call = re.compile(r"\s(?:bl|blx|b\.w|b)\s+[0-9a-f]+ <([^>+]+)>")
frame, calls, cur = {}, {}, None
for line in lines:
    m = head.match(line)
    if m:
        cur = m.group(1)
        frame[cur], calls[cur] = 0, set()
        continue
    if cur is None:
        continue
    ins = line.split(":", 1)[-1].strip()
    m = re.match(r"(?:push|stmdb\s+sp!,)\s*\{([^}]*)\}", ins)
    if m:
        frame[cur] += 4 * register_count(m.group(1))
        continue
    m = re.match(r"vpush\s*\{([^}]*)\}", ins)
    if m:
        d = m.group(1).replace(" ", "").startswith("d")  # d registers are 8 bytes, s 4
        frame[cur] += register_count(m.group(1)) * (8 if d else 4)
        continue
    m = re.search(r"\[sp,\s*#-(\d+)\]!", ins)  # str/strd with pre-decrement
    if m:
        frame[cur] += int(m.group(1))
        continue
    m = re.match(r"sub(?:\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)", ins)
    if m:
        frame[cur] += int(m.group(1))
        continue
    m = call.search(" " + ins)
    if m and m.group(1) != cur:
        calls[cur].add(m.group(1))


def deepest(f, seen=()):
    if f in seen:
        sys.exit(f"stack_depth: recursion through {f}")
    best = (0, [])
    for c in calls.get(f, ()):
        if c in frame:
            d = deepest(c, seen + (f,))
            if d[0] > best[0]:
                best = d
    return frame.get(f, 0) + best[0], [f] + best[1]


if entry not in frame:
    sys.exit(f"stack_depth: {entry} is not in the image")
total, path = deepest(entry)
for f in path:
    print(f"  {frame[f]:5d} bytes  {f}")
print(f"{total}")
