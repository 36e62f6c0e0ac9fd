# Checks what evdev delivered for the glovebridge joystick (glovectl joystick
# --json lines) against the poses glovebridge-emit sent (its --json lines):
#   awk -f joystick.awk sent.jsonl got.jsonl
# Each pose sent gives the report-2 values it must produce: the five axes
# round(curl x 4095) and the 13 buttons (grab pinch trigger, fingers closed
# <<3, fingers open <<8; docs/HID.md). Every report read must be one of the
# sent poses' values, in order (a pose may be missed, none may be invented);
# an axis may differ by 1 (the emitter prints curls to 6 decimals). A report
# equal to the one read just before it is that same pose again, never a later
# pose that happens to look the same: evdev can end a frame twice with nothing
# changed, and the emitter's sines come back within 1 count (pose 73 of the
# 800 equals pose 450), so searching on would skip 377 poses and call every
# report in between unmatched (CI, 2026-12-23).
# Prints "matched N unmatched M distinct_buttons B first_frame_partial 0|1
# repeated R" (R: reports that repeated the one before, counted as matched).
function num(s, key,   i, r) {
  i = index(s, "\"" key "\":")
  r = substr(s, i + length(key) + 3)
  return r + 0
}
function arr(s, key, out,   i, r, n) {
  i = index(s, "\"" key "\":[")
  r = substr(s, i + length(key) + 4)
  r = substr(r, 1, index(r, "]") - 1)
  return split(r, out, ",")
}
FNR == 1 { file_no++ }
file_no == 1 {
  n = arr($0, "curl", c)
  for (k = 1; k <= 5; k++) want[sent, k] = int(c[k] * 4095 + 0.5)
  want[sent, "b"] = or(or(num($0, "buttons"), lshift(num($0, "fingers_closed"), 3)), lshift(num($0, "fingers_open"), 8))
  sent++
  next
}
file_no == 2 {
  n = arr($0, "axes", a)
  b = num($0, "buttons")
  v = a[1] " " a[2] " " a[3] " " a[4] " " a[5] " b" b
  found = 0
  if (v == prev_v && prev_found) {
    found = 1
    repeated++
  }
  for (j = at; j < sent && !found; j++) {
    if (want[j, "b"] != b) continue
    ok = 1
    for (k = 1; k <= 5; k++) { d = a[k] - want[j, k]; if (d > 1 || d < -1) ok = 0 }
    if (ok) { found = 1; at = j + 1 }
  }
  prev_v = v
  prev_found = found
  if (found) { matched++; seen[num($0, "buttons")] = 1 } else if (FNR == 1) {
    # The first frame read after opening the device: in Debian 12's kernel the
    # first report after the host starts polling the gadget came as two
    # SYN_REPORT frames with the same axes, the first without one button (5 of
    # the first 7 runs, 2026-12-20: buttons 449, then 961). Not a pose, so not
    # judged; said as such.
    first_partial = 1
  } else {
    unmatched++
    if (unmatched <= 3) {
      # The sent pose whose axes it has, if any, says whether only the buttons differ.
      near = ""
      for (j = 0; j < sent && near == ""; j++) {
        ok = 1
        for (k = 1; k <= 5; k++) { d = a[k] - want[j, k]; if (d > 1 || d < -1) ok = 0 }
        if (ok) near = " (pose " j " of " sent " sent has these axes with buttons " want[j, "b"] ")"
      }
      print "unmatched: report " FNR " of what was read: " v near > "/dev/stderr"
    }
  }
}
END {
  for (k in seen) distinct++
  printf "matched %d unmatched %d distinct_buttons %d first_frame_partial %d repeated %d\n", matched, unmatched, distinct, first_partial + 0, repeated + 0
}
