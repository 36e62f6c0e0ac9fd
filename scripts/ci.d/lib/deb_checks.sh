# Checks shared by the package stages (30-package.sh: amd64, 32-package-arm.sh:
# arm64 and armhf). Sourced, not run: scripts/test.sh runs only scripts/ci.d/*.sh.
# Each check prints "ok: ..." or "FAIL: ..." and a failure sets fail=1; the stage
# exits non-zero at its end if any failed, so one run shows every failure.
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; else echo "ok: $2"; fi; }

# The files every package holds, whatever its architecture.
deb_expected_files=(usr/bin/glovebridge usr/bin/glovectl usr/bin/glovebridge-gadget
  usr/bin/glovebridge-probe usr/bin/glovebridge-emit
  etc/glovebridge/glovebridge.conf etc/glovebridge/boards/rpi4.board
  etc/glovebridge/boards/beaglebone-black.board etc/glovebridge/boards/sim.board
  lib/systemd/system/glovebridge.service lib/systemd/system/glovebridge-gadget.service
  lib/udev/rules.d/60-glovebridge.rules usr/lib/sysusers.d/glovebridge.conf)

# deb_content_checks DEB ROOT CONTROL: DEB unpacked into ROOT (dpkg-deb -x) and
# its control files into CONTROL (dpkg-deb -e).
deb_content_checks() {
  local deb=$1 root=$2 control=$3 f k
  for f in "${deb_expected_files[@]}"; do
    check "[ -e '$root/$f' ]" "/$f is in the package"
  done
  check "[ -z \"\$(find '$root' -path '*/usr/local*' -o -path '*/build/*' | head -1)\" ]" "nothing under /usr/local or a build path"
  check "grep -qx /etc/glovebridge/glovebridge.conf '$control/conffiles'" "glovebridge.conf is a conffile"
  check "[ \$(grep -c '^/etc/' '$control/conffiles') -eq \$(find '$root/etc' -type f | wc -l) ]" "every file under /etc is a conffile"
  check "dpkg-deb -f '$deb' Depends | grep -q libusb-1.0-0" "Depends names libusb"
  check "grep -q 'ATTRS{idVendor}==\"5d70\"' '$root/lib/udev/rules.d/60-glovebridge.rules'" "udev rule for the 5DT glove"
  local unit=$root/lib/systemd/system/glovebridge.service
  for k in '^User=glovebridge' '^NoNewPrivileges=yes' '^ProtectSystem=strict' '^DevicePolicy=closed' \
    '^Restart=on-failure' '^DeviceAllow=char-hidraw rw' '^Type=notify' '^WatchdogSec=' \
    '^StartLimitBurst=' '^StartLimitIntervalSec='; do
    check "grep -q '$k' '$unit'" "unit has $k"
  done
}

# deb_install_purge DEB SCRATCH [FOREIGN_ARCH]: installs DEB with `dpkg --root`
# into an empty root under SCRATCH, purges it and checks that nothing of it is
# left. A foreign architecture is added to that root's dpkg database first, as
# `dpkg --add-architecture` does on a real system, so dpkg takes the package
# without --force-architecture.
deb_install_purge() {
  local deb=$1 scratch=$2 foreign=${3:-} inst=$2/root left
  mkdir -p "$inst/var/lib/dpkg/info" "$inst/var/lib/dpkg/updates" "$inst/var/lib/dpkg/triggers" "$inst/etc"
  touch "$inst/var/lib/dpkg/status" "$inst/var/lib/dpkg/available"
  [ -z "$foreign" ] || dpkg --root="$inst" --add-architecture "$foreign"
  (cd "$inst" && find . -path ./var/lib/dpkg -prune -o -print | sort) > "$scratch/before"
  dpkg --root="$inst" --force-depends --force-script-chrootless -i "$deb"
  check "[ -x '$inst/usr/bin/glovebridge' ]" "dpkg --root installed the bridge"
  check "dpkg --root='$inst' -s glovebridge | grep -q 'Status: install ok installed'" "dpkg records it installed"
  [ -z "$foreign" ] ||
    check "dpkg --root='$inst' -s glovebridge | grep -qx 'Architecture: $foreign'" "dpkg records it as $foreign"
  dpkg --root="$inst" --force-script-chrootless --purge glovebridge
  (cd "$inst" && find . -path ./var/lib/dpkg -prune -o -print | sort) > "$scratch/after"
  # systemd-sysusers' own files (/etc/passwd, group, shadow) hold the system user,
  # and its lock file .pwd.lock: Debian leaves system users on purge; nothing else may remain.
  left=$(comm -13 "$scratch/before" "$scratch/after" | grep -v -E '^\./etc(/(passwd|group|shadow|gshadow|\.pwd\.lock)-?)?$' || true)
  check "[ -z \"$left\" ]" "purge leaves no file of the package (left: ${left:-none})"
}

# deb_verify_units ROOT SCRATCH: systemd-analyze verify of the units as shipped
# in ROOT (an unpacked package).
deb_verify_units() {
  local vroot vrc u
  # --root resolves every path inside that root: ExecStart=, the environment file,
  # and also /bin/sh (ExecReload=) and the units ordered against (sysinit.target...).
  # So the package's files go in a root of their own with those host files added;
  # the units are then checked exactly as shipped. A clean verify prints nothing:
  # any line (an unknown key, a bad value, a missing program) is a failure, since
  # systemd-analyze exits 0 for many of them.
  vroot=$2/verify
  cp -a "$1" "$vroot"
  mkdir -p "$vroot/bin" "$vroot/sbin"
  cp /bin/sh "$vroot/bin/"
  cp /sbin/modprobe "$vroot/sbin/"
  for u in /lib/systemd/system/*.target /lib/systemd/system/*.mount /lib/systemd/system/*.slice \
    /lib/systemd/system/systemd-modules-load.service; do
    [ -e "$vroot/lib/systemd/system/$(basename "$u")" ] || cp -P "$u" "$vroot/lib/systemd/system/"
  done
  vrc=0
  systemd-analyze verify --root="$vroot" glovebridge.service glovebridge-gadget.service > "$2/verify.log" 2>&1 || vrc=$?
  cat "$2/verify.log"
  check "[ $vrc -eq 0 ] && [ ! -s '$2/verify.log' ]" "systemd-analyze verify: both units clean (exit $vrc)"
  deb_security_units "$vroot"
}

# deb_security_units ROOT: systemd-analyze security --offline (the exposure
# score, 0 safest to 10) of both units as shipped in ROOT, each at most 4.0
# (issue 18; systemd calls up to 4.9 "OK"). Takes well under a second.
deb_security_units() {
  local u line score
  for u in glovebridge.service glovebridge-gadget.service; do
    line=$(systemd-analyze security --offline=yes --root="$1" "$u" 2>&1 | grep 'Overall exposure level' || true)
    score=$(sed -n -E 's/.*: ([0-9]+\.[0-9]+) .*/\1/p' <<<"$line")
    echo "$u: ${line:-no score}"
    check "[ -n '$score' ] && awk 'BEGIN { exit !($score <= 4.0) }'" "$u exposure ${score:-?} is at most 4.0"
  done
}
