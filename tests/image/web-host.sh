# shellcheck shell=bash
# The host's side of the boot test's web view (sourced by tests/image/run.sh;
# the guest's side is guest/web.sh). The guest gets a wired Ethernet through
# qemu's user networking, its port 8075 forwarded from a free port on the
# host's 127.0.0.1; glovebridge.txt turns the web view on for the first boot
# (web=on, a random web_token, as a user edits the file) and off for the second.
# In the first boot the guest prints "IMAGETEST WEB READY" once the bridge
# listens and then waits for the host's answer on its console (the FIFO that
# img_qemu's IMG_QEMU_INPUT names): the frames chromium's page drew
# (web.test.mjs), the host's verdict, "webhost end".
# Uses run.sh's work, fat, here and die; sets img_qemu's IMG_QEMU_NIC.

# web_host_setup: the token, the host port and qemu's network.
web_host_setup() {
  WEB_TOKEN=$(od -An -tx1 -N16 /dev/urandom | tr -d ' \n')
  WEB_HOST_PORT=$(node -e "const s = require('net').createServer().listen(0, '127.0.0.1', () => { console.log(s.address().port); s.close(); });") ||
    die "node could not find a free port on 127.0.0.1"
  # shellcheck disable=SC2034 # read by img_qemu
  IMG_QEMU_NIC="user,model=virtio-net-pci,hostfwd=tcp:127.0.0.1:$WEB_HOST_PORT-:8075"
  echo "image-test: the guest's web view on http://127.0.0.1:$WEB_HOST_PORT/ (first boot)"
}

# web_host_config PHASE: glovebridge.txt of the test copy (FAT image FAT):
# the web view on in phase 1, off after.
web_host_config() {
  local on=off
  [ "$1" = 1 ] && on=on
  sed -i "s/^web=.*/web=$on/; s/^web_token=.*/web_token=$WEB_TOKEN/" "$work/glovebridge.txt"
  mcopy -o -i "$fat" "$work/glovebridge.txt" ::glovebridge.txt
}

# web_host_serve LOG QEMU_PID CONSOLE_FD: waits for the guest's ready line
# (bounded: the wait ends with the qemu process, which its own timeout
# bounds), runs the page test in chromium (at most 200 s), and answers.
web_host_serve() {
  local log=$1 qpid=$2 fd=$3 out=$work/web-host.log poses=$work/web-page.poses verdict rc=0
  exec 8< <(tail -n +1 -F --pid="$qpid" "$log" 2>/dev/null)
  local tailpid=$!
  if ! grep -m1 -q '^IMAGETEST WEB READY' <&8; then
    echo "image-test: the guest never said its web view was ready"
    exec 8<&-
    return 0
  fi
  kill "$tailpid" 2>/dev/null || true
  exec 8<&-
  : >"$poses"
  local t0=$SECONDS
  timeout -k 10 200 node "$here/web.test.mjs" "http://127.0.0.1:$WEB_HOST_PORT/" "$WEB_TOKEN" "$poses" "$work" >"$out" 2>&1 || rc=$?
  sed '/^web host: /!s/^/web host: /; s/^/image-test: /' "$out"
  echo "image-test: web host: the page test took $((SECONDS - t0)) s"
  verdict=$(sed -n 's/^web host: //p' "$out" | tail -n1)
  [ -n "$verdict" ] || verdict="FAIL web.test.mjs ended without a verdict (exit $rc)"
  { sed 's/^/webpose /' "$poses"; echo "webhost $verdict"; echo "webhost end"; } >&"$fd"
}
