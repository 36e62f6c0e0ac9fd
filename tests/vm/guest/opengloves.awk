# OpenGloves "alpha" lines (docs/OPENGLOVES.md, the driver's key grammar: a key
# is a capital letter or a parenthesised group of them, its value the digits
# after it) against the bridge's JSON poses, matched by the (SEQ)N key of
# `sink opengloves seq=yes`. Written for mawk/busybox awk (no gawk extensions).
#   awk -f opengloves.awk SENT.jsonl RECEIVED.txt
# SENT: the bridge's `sink json` lines; RECEIVED: what a reader got on the port.
# Prints "matched N mismatched M unknown U torn T info I": unknown, a line whose
# seq is not among those sent; torn, a line that does not parse or lacks a key;
# info, (ZV)..(ZG)..(ZH)H replies to a Z request, H = `hand` (default 1, right).
# Each received pose line must carry:
#   A..E   the finger's curl: round(JSON curl x 4095), within 1 (the JSON has
#          4 decimals of the same mean)
#   (XAA)..(XAD) the joint curls, consistent with it: X within 1 of the mean of
#          the finger's three joints ((XAB)..(XAD); the thumb's (AAA)..(AAC)),
#          (XAA) = (XAB) on a finger, (AAD) = (AAC) on the thumb
#   P      the trigger value, = B (the index curl)
#   I L M  present exactly when the JSON says trigger, grab, pinch
# The first mismatch is described on stderr.
function absd(x) { return x < 0 ? -x : x }
function wire(c) { return int(c * 4095 + 0.5) }

BEGIN {
  if (hand == "") hand = 1
  fingers = "ABCDE"
  matched = mismatched = unknown = torn = info = 0
}

# The JSON lines: {"seq":N,...,"hand":"right",...,"curl":{"thumb":0.1234,...},...}
FNR == NR {
  if (index($0, "{\"seq\":") != 1) next
  if ((hand == 1) != (index($0, "\"hand\":\"right\"") > 0)) next
  seq = substr($0, 8) + 0
  c = substr($0, index($0, "\"curl\":{") + 8)
  c = substr(c, 1, index(c, "}") - 1)
  n = split(c, kv, ",")
  if (n != 5) next
  ws = ""
  for (f = 1; f <= 5; f++) {
    split(kv[f], p, ":")
    ws = ws " " wire(p[2] + 0)
  }
  want[seq] = ws
  b = ""
  if (index($0, "\"trigger\":true")) b = b "I"
  if (index($0, "\"grab\":true")) b = b "L"
  if (index($0, "\"pinch\":true")) b = b "M"
  buttons[seq] = b
  next
}

{
  line = $0
  sub(/\r$/, "", line)
  if (line ~ /^\(ZV\)[0-9]+\(ZG\)[0-9]+\(ZH\)[01]$/) {
    if (substr(line, length(line)) == hand) info++
    next
  }
  # Tokenize into v[KEY] = value (-1: a key without digits, a button).
  split("", v)
  ok = 1
  i = 1
  L = length(line)
  while (i <= L) {
    ch = substr(line, i, 1)
    if (ch == "(") {
      j = index(substr(line, i), ")")
      if (j < 3) { ok = 0; break }
      key = substr(line, i, j)
      if (key !~ /^\([A-Z]+\)$/) { ok = 0; break }
      i += j
    } else if (ch ~ /[A-Z]/) {
      key = ch
      i++
    } else { ok = 0; break }
    d = ""
    while (i <= L && substr(line, i, 1) ~ /[0-9]/) { d = d substr(line, i, 1); i++ }
    v[key] = d == "" ? -1 : d + 0
  }
  for (f = 1; f <= 5 && ok; f++) {
    X = substr(fingers, f, 1)
    if (!(X in v) || v[X] < 0) ok = 0
    for (k = 1; k <= 4 && ok; k++) if (!(("(" X "A" substr("ABCD", k, 1) ")") in v)) ok = 0
  }
  if (!ok || !("(SEQ)" in v) || !("P" in v)) { torn++; next }
  seq = v["(SEQ)"]
  if (!(seq in want)) { unknown++; next }
  split(want[seq], w, " ")
  why = ""
  for (f = 1; f <= 5; f++) {
    X = substr(fingers, f, 1)
    if (absd(v[X] - w[f]) > 1) why = why " " X "=" v[X] " (JSON " w[f] ")"
    j1 = v["(" X "AA)"]; j2 = v["(" X "AB)"]; j3 = v["(" X "AC)"]; j4 = v["(" X "AD)"]
    mean = f == 1 ? (j1 + j2 + j3) / 3 : (j2 + j3 + j4) / 3
    if (absd(v[X] - mean) > 1) why = why " " X "=" v[X] " vs its joints' mean " mean
    if (f == 1 && j4 != j3) why = why " (AAD)=" j4 " != (AAC)=" j3
    if (f > 1 && j1 != j2) why = why " (" X "AA)=" j1 " != (" X "AB)=" j2
  }
  if (v["P"] != v["B"]) why = why " P=" v["P"] " != B=" v["B"]
  b = ""
  if ("I" in v) b = b "I"
  if ("L" in v) b = b "L"
  if ("M" in v) b = b "M"
  if (b != buttons[seq]) why = why " buttons '" b "' (JSON '" buttons[seq] "')"
  if (why == "") { matched++; next }
  mismatched++
  if (mismatched == 1) print "opengloves.awk: seq " seq ":" why > "/dev/stderr"
}

END { print "matched " matched " mismatched " mismatched " unknown " unknown " torn " torn " info " info }
