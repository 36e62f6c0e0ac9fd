# Independent DBC decoder for candump -L logs, so the guest can check that the DBC
# file describes the frames on the bus without using the project's own decoder.
#   awk -f dbc-decode.awk FILE.dbc candump.log
# prints one line per frame of a message the DBC knows, signals in start-bit order:
#   ID MESSAGE_NAME SIGNAL=value SIGNAL=value ...
# (ID in hex as on the bus, e.g. 301 or 1123ABCD), so a caller can rely on the
# layout rather than on signal names.
# Supports what a plain DBC uses: BO_ / SG_ lines, Intel (@1) and Motorola (@0)
# byte order, signed (-) and unsigned (+) raw values, factor and offset, 11- and
# 29-bit ids (bit 31 of the BO_ id set means extended). Multiplexed signals are
# refused with an error naming the line, rather than decoded wrongly.
# DBC syntax facts: Vector's "DBC File Format Documentation" (BO_, SG_ grammar).

function hexval(s,    i, v, c) {
  v = 0
  s = toupper(s)
  for (i = 1; i <= length(s); i++) {
    c = index("0123456789ABCDEF", substr(s, i, 1))
    if (c == 0) return -1
    v = v * 16 + c - 1
  }
  return v
}

# busybox awk (the guest's) has no math library: no "^", so powers of two come
# from a table built by doubling.
BEGIN {
  pow2[0] = 1
  for (i = 1; i <= 64; i++) pow2[i] = pow2[i - 1] * 2
}

function bit_of(bytes, n,    b) {
  b = bytes[int(n / 8)]
  return int(b / pow2[n % 8]) % 2
}

# Raw value of a signal: Intel counts bits upwards from the start bit (LSB);
# Motorola starts at the MSB and walks down within a byte, then to the next byte.
function raw_value(bytes, start, len, order,    v, i, pos) {
  v = 0
  if (order == 1) {
    for (i = len - 1; i >= 0; i--) v = v * 2 + bit_of(bytes, start + i)
  } else {
    pos = start
    for (i = 0; i < len; i++) {
      v = v * 2 + bit_of(bytes, pos)
      if (pos % 8 == 0) pos += 15; else pos -= 1
    }
  }
  return v
}

FNR == 1 { file_no++ }

file_no == 1 && $1 == "BO_" {
  cur = $2 + 0
  if (cur >= pow2[31]) cur = "x" (cur - pow2[31]); else cur = "s" cur
  name = $3
  sub(/:$/, "", name)
  msg_name[cur] = name
  next
}

file_no == 1 && $1 == "SG_" {
  if ($3 != ":") {
    printf "dbc-decode: %s:%d: multiplexed signal %s is not supported\n", FILENAME, FNR, $2 > "/dev/stderr"
    bad = 1
    exit 2
  }
  # SG_ NAME : START|LEN@ORDER SIGN (FACTOR,OFFSET) [MIN|MAX] "UNIT" RECEIVERS
  split($4, a, /[|@]/)
  k = ++nsig[cur]
  sig_name[cur, k] = $2
  sig_start[cur, k] = a[1] + 0
  sig_len[cur, k] = a[2] + 0
  sig_order[cur, k] = substr(a[3], 1, 1) + 0
  sig_signed[cur, k] = substr(a[3], 2, 1) == "-"
  f = $5
  gsub(/[()]/, "", f)
  split(f, fo, ",")
  sig_factor[cur, k] = fo[1] + 0
  sig_offset[cur, k] = fo[2] + 0
  next
}

# Signals of each message sorted by start bit (insertion sort; a handful each).
file_no == 2 && !sorted {
  for (key in nsig) {
    for (n = 1; n <= nsig[key]; n++) order_of[key, n] = n
    for (n = 2; n <= nsig[key]; n++) {
      for (m = n; m > 1 && sig_start[key, order_of[key, m]] < sig_start[key, order_of[key, m - 1]]; m--) {
        t = order_of[key, m]; order_of[key, m] = order_of[key, m - 1]; order_of[key, m - 1] = t
      }
    }
  }
  sorted = 1
}

file_no == 2 {
  # "(1436509052.249713) vcan0 123#11223344"
  split($3, p, "#")
  if (p[2] == "" && substr($3, length(p[1]) + 2, 1) == "#") {
    # CAN FD "ID##Fdata": drop the flags nibble.
    p[2] = substr($3, length(p[1]) + 4)
  }
  id = hexval(p[1])
  key = (length(p[1]) > 3 ? "x" : "s") id
  if (!(key in msg_name)) next
  delete bytes
  for (i = 0; i < length(p[2]) / 2; i++) bytes[i] = hexval(substr(p[2], 2 * i + 1, 2))
  line = toupper(p[1]) " " msg_name[key]
  for (n = 1; n <= nsig[key]; n++) {
    k = order_of[key, n]
    v = raw_value(bytes, sig_start[key, k], sig_len[key, k], sig_order[key, k])
    if (sig_signed[key, k] && v >= pow2[sig_len[key, k] - 1]) v -= pow2[sig_len[key, k]]
    v = v * sig_factor[key, k] + sig_offset[key, k]
    line = line " " sig_name[key, k] "=" v
  }
  print line
}
