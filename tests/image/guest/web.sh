# The web view on the network (sourced by checks.sh). tests/image/run.sh turns
# it on in glovebridge.txt for the first boot (web=on, a web_token) and off for
# the second, as a user edits the file. With it on: the image's config unit has
# let the bridge use IP (its drop-in), the bridge listens on the port, and the
# host, through the port qemu forwards from its 127.0.0.1, opens the page in
# chromium (tests/image/web.test.mjs). The host answers on this console:
#   webpose SEQ A0 ... A14   a frame the page drew (centidegrees, poses.awk's form)
#   webhost PASS|FAIL TEXT   the host's own verdict (page, hand, 401 without token)
#   webhost end
# and the frames the page showed are compared here with the bridge's own JSON
# lines in the journal. With it off: no IP for the bridge, nothing listening.
WEB_PORT=8075
web_listening() { ss -Hltn "sport = :$WEB_PORT" | grep -q .; }
families=$(systemctl show -p RestrictAddressFamilies --value glovebridge.service)
allowed=$(systemctl show -p IPAddressAllow --value glovebridge.service)
if [ "$phase" = 1 ]; then
  check "web: web=on lets the bridge use IP (families: $families; allowed: ${allowed:-none})" \
    sh -c "echo '$families' | grep -qw AF_INET && [ -n '$allowed' ]"
  if wait_for 120 web_listening; then
    pass "web: the bridge's web view listens on port $WEB_PORT ($(ss -Hltn "sport = :$WEB_PORT" | awk '{print $4}' | tr '\n' ' '))"
  else
    fail "web: the bridge's web view listens on port $WEB_PORT: $(journalctl -b -u glovebridge.service -o cat --no-pager | grep -i web | tail -n 3 | tr '\n' '|')"
  fi
  # The host's lines must not echo into the log; then the host is told to start.
  stty -F /dev/ttyAMA0 -echo
  : >/tmp/web.page
  since=$(($(date +%s) - 2))
  echo "imagetest: web view ready at $(cut -d' ' -f1 /proc/uptime) s"
  echo "IMAGETEST WEB READY port $WEB_PORT"
  # Bounded by the guest's clock (the host's chromium test has 200 s of its
  # own). --foreground: the console is this service's controlling terminal,
  # and a read from a background process group (timeout's own) would be stopped.
  timeout --foreground 240 sh -c 'while IFS= read -r l; do
      case $l in
        "webhost end") exit 0 ;;
        "webpose "*) echo "${l#webpose }" >>/tmp/web.page ;;
        "webhost "*) echo "${l#webhost }" >/tmp/web.host ;;
      esac
    done; exit 1' </dev/ttyAMA0
  rc=$?
  verdict=$(cat /tmp/web.host 2>/dev/null)
  check "web: from the host in chromium (rc $rc): ${verdict:-no answer}" sh -c "[ $rc = 0 ] && [ '${verdict%% *}' = PASS ]"
  bridge_poses /tmp/web.sent "$since" "$(tail -n1 /tmp/web.page | cut -d' ' -f1)"
  echo "imagetest: the host answered and the journal caught up at $(cut -d' ' -f1 /proc/uptime) s"
  poses_equal "web: the frames the page drew equal the bridge's poses" /tmp/web.sent /tmp/web.page 10
else
  check "web: web=off leaves the bridge without IP (families: $families; allowed: ${allowed:-none})" \
    sh -c "! echo '$families' | grep -qw -e AF_INET -e AF_INET6 && [ -z '$allowed' ] && [ ! -e /run/systemd/system/glovebridge.service.d/web-view.conf ]"
  check "web: web=off: nothing listens on port $WEB_PORT" sh -c "! ss -Hltn 'sport = :$WEB_PORT' | grep -q ."
fi
