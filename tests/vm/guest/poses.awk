# Turns pose records of three kinds into one comparable form, one pose a line:
#   SEQ16 A0 ... A14        (angles in integer centidegrees, joint CSV order)
#   awk -v from=json -f poses.awk bridge.jsonl     the bridge's `sink json` lines
#                                                  (or glovebridge-emit --json)
#   awk -v from=dbc -v base=300 -f poses.awk dec   dbc-decode.awk output of the
#                                                  glovebridge frames (docs/CAN.md)
# For dbc the pose is assembled as a receiver would: finger frames base+1..base+5
# (3 angles, curl, seq8) then the status frame base+0 (seq16, ...) closes the pose;
# a status frame whose finger frames do not all carry its seq8 is counted as torn
# and not printed. Signals are taken by position (dbc-decode.awk prints them in
# start-bit order), so the DBC's bit positions and scales are what is checked.
#   awk -v from=candump -v base=300 -f poses.awk candump.log
#                                                  the same frames decoded straight
#                                                  from the layout in docs/CAN.md
#                                                  (int16 LE centidegrees at bytes
#                                                  0-5, seq8 at 7; status: seq16 LE)
#   od -An -v -tu1 reports.bin | awk -v from=hid -f poses.awk
#                                                  hidraw reads of the glovebridge
#                                                  HID interface (docs/HID.md):
#                                                  report 1 = 51 bytes, id, 15 x
#                                                  int16 LE centidegrees, ..., seq
#                                                  u16 LE at 49; report 2 = 13 bytes
#                                                  (-v id=3: the left hand's, reports
#                                                  3 and 4; the other hand's skipped)
#   awk -f poses.awk -v from=compare SENT RECEIVED  prints "matched N mismatched M
#   unknown U torn T" (unknown: received seq not among those sent); angles may
#   differ by 1 centidegree (float printed with %.2f vs rounded to an integer).

function cdeg(v) { return v < 0 ? int(v * 100 - 0.5) : int(v * 100 + 0.5) }

function hexval(s,    i, v) {
  v = 0
  s = toupper(s)
  for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789ABCDEF", substr(s, i, 1)) - 1
  return v
}

function val(field) { sub(/^[^=]*=/, "", field); return field + 0 }

from == "json" {
  line = $0
  seq = line
  sub(/^.*"seq":/, "", seq)
  sub(/,.*/, "", seq)
  # "angles":{"thumb_cmc":1.23,...} (glovebridge) or "angles":[1.23,...] (glovebridge-emit)
  a = line
  sub(/^.*"angles":[[{]/, "", a)
  sub(/[]}].*/, "", a)
  n = split(a, kv, ",")
  out = (seq % 65536)
  for (i = 1; i <= n; i++) {
    v = kv[i]
    sub(/^.*:/, "", v)
    out = out " " cdeg(v + 0)
  }
  print out
  next
}

# candump -L: "(t) vcan0 301#AABBCCDDEEFF0011" -> the same fields dbc-decode.awk
# would print, so both paths share the assembly below.
from == "candump" {
  split($3, p, "#")
  d = p[2]
  if (hexval(p[1]) == hexval(base)) {
    $0 = p[1] " status seq=" (hexval(substr(d, 1, 2)) + 256 * hexval(substr(d, 3, 2)))
  } else {
    out = p[1] " finger"
    for (j = 0; j < 3; j++) {
      v = hexval(substr(d, 4 * j + 1, 2)) + 256 * hexval(substr(d, 4 * j + 3, 2))
      if (v >= 32768) v -= 65536
      out = out " a=" v / 100
    }
    $0 = out " curl=" hexval(substr(d, 13, 2)) " seq8=" hexval(substr(d, 15, 2))
  }
  from_now = "dbc"
}

from == "dbc" || from_now == "dbc" {
  off = hexval($1) - hexval(base)
  if (off >= 1 && off <= 5) {
    f = off - 1
    for (j = 0; j < 3; j++) ang[f * 3 + j] = cdeg(val($(3 + j)))
    fseq[f] = val($7)
    have[f] = 1
  } else if (off == 0) {
    seq = val($3)
    ok = 1
    for (f = 0; f < 5; f++) if (!have[f] || fseq[f] != seq % 256) ok = 0
    if (!ok) { torn++; next }
    out = seq
    for (j = 0; j < 15; j++) out = out " " ang[j]
    print out
    delete have
  }
  next
}

from == "hid" {
  for (i = 1; i <= NF; i++) byte[nbytes++] = $i + 0
  next
}

from == "compare" && FNR == 1 { file_no++ }
from == "compare" && file_no == 1 { sent[$1] = $0; next }
from == "compare" && file_no == 2 {
  if (!($1 in sent)) { unknown++; next }
  split(sent[$1], s)
  bad = 0
  for (i = 2; i <= 16; i++) {
    d = $i - s[i]
    if (d > 1 || d < -1) bad = 1
  }
  if (bad) {
    mismatched++
    if (mismatched <= 3) print "mismatch: sent " sent[$1] " got " $0 > "/dev/stderr"
  } else matched++
  next
}

function le16s(at,    v) {
  v = byte[at] + 256 * byte[at + 1]
  return v >= 32768 ? v - 65536 : v
}

END {
  if (from == "hid") {
    at = 0
    pid = id == "" ? 1 : id + 0
    while (at < nbytes) {
      if (byte[at] == pid && at + 51 <= nbytes) {
        out = byte[at + 49] + 256 * byte[at + 50]
        for (j = 0; j < 15; j++) out = out " " le16s(at + 1 + 2 * j)
        print out
        at += 51
      } else if (byte[at] == pid + 1 && at + 13 <= nbytes) {
        curls++
        at += 13
      } else if ((byte[at] == 1 || byte[at] == 3) && at + 51 <= nbytes) {
        others++  # the other hand's pose report
        at += 51
      } else if ((byte[at] == 2 || byte[at] == 4) && at + 13 <= nbytes) {
        others++
        at += 13
      } else {
        printf "hid: byte %d: report id %d unknown or report cut short\n", at, byte[at] > "/dev/stderr"
        exit 1
      }
    }
    printf "curl reports %d, other hand's %d\n", curls, others > "/dev/stderr"
  }
  if (from == "compare") printf "matched %d mismatched %d unknown %d\n", matched, mismatched, unknown
  if (from == "dbc" && torn) printf "torn %d\n", torn > "/dev/stderr"
}
