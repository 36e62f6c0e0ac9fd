# Sourced by checks.sh: OpenGloves on the gadget's serial port, as SteamVR's
# OpenGloves driver reads it on the PC. The CI board's `sink opengloves
# device=/dev/ttyGS0` makes glovebridge-gadget.service add an ACM function to
# the HID gadget on dummy_udc.0; this kernel's host side (cdc_acm) enumerates
# it as /dev/ttyACMN. The lines read there (raw, 115200, a Z request written on
# the same port, as the driver does) are decoded with opengloves.awk (the
# format of docs/OPENGLOVES.md: the driver's own decoder, C++ for SteamVR, is
# not vendored and cannot run here) and compared with the bridge's JSON poses
# by their seq (the board's seq=yes). Uses checks.sh's wait_for, json_has, VID
# and PID, and usb.sh's acm_for.

check "opengloves: the gadget's serial port /dev/ttyGS0 is there" test -c /dev/ttyGS0
og_start=$(cut -d' ' -f1 /proc/uptime)
if wait_for 60 acm_present $VID $PID; then
  acm=$(acm_for $VID $PID)
  pass "opengloves: the host side enumerates the ACM function as $acm ($(basename "$(readlink /sys/class/tty/${acm#/dev/}/device/driver)"))"
  # The port is opened by a subshell, not by this shell: checks.sh leads its
  # session (systemd's setsid) and has no controlling terminal, so a tty it
  # opened would become one; timeout's own process group would then be stopped
  # (SIGTTIN) at head's first read, and a hang-up of the port would kill the checks.
  (
    stty raw -echo 115200 <&3
    # Until stty, the port echoed what it received back to the board (a new
    # tty's default), so the bridge holds the end of an echoed line with no
    # newline yet; the leading newline ends it, so that Z is a line of its own.
    printf '\nZ\n' >&3
    timeout 20 head -n 300 <&3 >/tmp/og.lines 2>/dev/null
  ) 3<>"$acm"
  # The JSON lines reach the journal later than the port (journald under TCG
  # and load): wait for the newest pose read before comparing.
  last=$(sed -n 's/.*(SEQ)\([0-9]*\)$/\1/p' /tmp/og.lines | tail -n 1)
  [ -z "$last" ] || wait_for 60 json_has "$last"
  journalctl -b -u glovebridge.service -o cat --no-pager | grep '^{"' >/tmp/og.sent
  res=$(awk -f $CI/opengloves.awk /tmp/og.sent /tmp/og.lines 2>/tmp/og.err)
  set -- $res
  # One torn line at most: the first, when the read began inside a line.
  if [ "${2:-0}" -ge 50 ] && [ "$4" = 0 ] && [ "$6" = 0 ] && [ "$8" -le 1 ]; then
    pass "opengloves: lines on $acm equal the JSON poses ($res)"
  else
    fail "opengloves: lines on $acm equal the JSON poses: $res; $(cat /tmp/og.err); first line: $(head -c 240 /tmp/og.lines); $(ls -l /dev/ttyGS0); $(grep ttyGS /proc/devices); bridge: $(journalctl -b -u glovebridge.service -o cat --no-pager | grep -v '^{"' | tail -n 8 | tr '\n' '|')"
  fi
  check "opengloves: Z is answered with the info line (ZH)1 (right hand)" [ "${10:-0}" -ge 1 ]
else
  fail "opengloves: the host side enumerates the ACM function: no ttyACM of $VID:$PID; $(ls /sys/class/tty | grep -i acm | tr '\n' ' '); $(ls /sys/kernel/config/usb_gadget/glovebridge/functions 2>&1 | tr '\n' ' ')"
fi
echo "imagetest: the OpenGloves checks took $(awk -v a="$og_start" '{ printf "%.1f", $1 - a }' /proc/uptime) s (TCG)"
