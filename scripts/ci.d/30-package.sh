#!/usr/bin/env bash
# CI stage: the amd64 Debian package. Builds it with cpack from the sim-release
# build, unpacks it into a scratch root and checks its contents and that the
# programs in it run, verifies the systemd units with systemd-analyze, installs
# it with `dpkg --root` into a second scratch root, purges it and checks that no
# file of it is left behind.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
jobs=$(nproc)
t0=$(date +%s)
build=build/sim-release
out=$top/build/package
cmake --preset sim-release >/dev/null
cmake --build "$build" -j "$jobs" --target glovebridge glovectl glovebridge-probe glovebridge-gadget glovebridge-emit
rm -rf "$out" && mkdir -p "$out"
(cd "$out" && cpack --config "$top/$build/CPackConfig.cmake" -G DEB)
deb=$(ls "$out"/glovebridge_*_amd64.deb)
echo "--- package: $deb"
dpkg-deb --info "$deb"
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; else echo "ok: $2"; fi; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
root=$scratch/x
dpkg-deb -x "$deb" "$root"
dpkg-deb -e "$deb" "$scratch/control"
for f in usr/bin/glovebridge usr/bin/glovectl usr/bin/glovebridge-gadget usr/bin/glovebridge-probe \
  etc/glovebridge/glovebridge.conf etc/glovebridge/boards/rpi4.board \
  etc/glovebridge/boards/beaglebone-black.board etc/glovebridge/boards/sim.board \
  lib/systemd/system/glovebridge.service lib/systemd/system/glovebridge-gadget.service \
  lib/udev/rules.d/60-glovebridge.rules usr/lib/sysusers.d/glovebridge.conf; do
  check "[ -e '$root/$f' ]" "/$f is in the package"
done
check "[ -z \"\$(find '$root' -path '*/usr/local*' -o -path '*/build/*' | head -1)\" ]" "nothing under /usr/local or a build path"
check "grep -qx /etc/glovebridge/glovebridge.conf '$scratch/control/conffiles'" "glovebridge.conf is a conffile"
check "[ \$(grep -c '^/etc/' '$scratch/control/conffiles') -eq \$(find '$root/etc' -type f | wc -l) ]" "every file under /etc is a conffile"
check "dpkg-deb -f '$deb' Depends | grep -q libusb-1.0-0" "Depends names libusb (dpkg-shlibdeps ran)"
check "grep -q 'ATTRS{idVendor}==\"5d70\"' '$root/lib/udev/rules.d/60-glovebridge.rules'" "udev rule for the 5DT glove"
unit=$root/lib/systemd/system/glovebridge.service
for k in '^User=glovebridge' '^NoNewPrivileges=yes' '^ProtectSystem=strict' '^DevicePolicy=closed' \
  '^Restart=on-failure' '^DeviceAllow=char-hidraw rw'; do
  check "grep -q '$k' '$unit'" "unit has $k"
done
# The packaged programs run (from the scratch root, on the packaged sim board).
check "'$root/usr/bin/glovebridge' --board '$root/etc/glovebridge/boards/sim.board' --frames 20 --fast --view json | wc -l | grep -qx 20" "packaged bridge runs the packaged sim board"
check "'$root/usr/bin/glovectl' --help >/dev/null" "packaged glovectl runs"

echo "--- systemd-analyze verify"
# --root resolves every path inside that root: ExecStart=, the environment file,
# and also /bin/sh, /bin/kill and the units ordered against (sysinit.target...).
# So the package's files go in a root of their own with those host files added;
# the units are then checked exactly as shipped. A clean verify prints nothing:
# any line (an unknown key, a bad value, a missing program) is a failure, since
# systemd-analyze exits 0 for many of them.
vroot=$scratch/verify
cp -a "$root" "$vroot"
mkdir -p "$vroot/bin" "$vroot/sbin"
cp /bin/sh /bin/kill "$vroot/bin/"
cp /sbin/modprobe "$vroot/sbin/"
for u in /lib/systemd/system/*.target /lib/systemd/system/*.mount /lib/systemd/system/*.slice \
  /lib/systemd/system/systemd-modules-load.service; do
  [ -e "$vroot/lib/systemd/system/$(basename "$u")" ] || cp -P "$u" "$vroot/lib/systemd/system/"
done
vrc=0
systemd-analyze verify --root="$vroot" glovebridge.service glovebridge-gadget.service > "$scratch/verify.log" 2>&1 || vrc=$?
cat "$scratch/verify.log"
check "[ $vrc -eq 0 ] && [ ! -s '$scratch/verify.log' ]" "systemd-analyze verify: both units clean (exit $vrc)"

echo "--- dpkg --root install and purge"
inst=$scratch/root
mkdir -p "$inst/var/lib/dpkg/info" "$inst/var/lib/dpkg/updates" "$inst/var/lib/dpkg/triggers" "$inst/etc"
touch "$inst/var/lib/dpkg/status" "$inst/var/lib/dpkg/available"
(cd "$inst" && find . -path ./var/lib/dpkg -prune -o -print | sort) > "$scratch/before"
dpkg --root="$inst" --force-depends --force-script-chrootless -i "$deb"
check "[ -x '$inst/usr/bin/glovebridge' ]" "dpkg --root installed the bridge"
check "dpkg --root='$inst' -s glovebridge | grep -q 'Status: install ok installed'" "dpkg records it installed"
dpkg --root="$inst" --force-script-chrootless --purge glovebridge
(cd "$inst" && find . -path ./var/lib/dpkg -prune -o -print | sort) > "$scratch/after"
# systemd-sysusers' own files (/etc/passwd, group, shadow) hold the system user,
# and its lock file .pwd.lock: Debian leaves system users on purge; nothing else may remain.
left=$(comm -13 "$scratch/before" "$scratch/after" | grep -v -E '^\./etc(/(passwd|group|shadow|gshadow|\.pwd\.lock)-?)?$' || true)
check "[ -z \"$left\" ]" "purge leaves no file of the package (left: ${left:-none})"

echo "--- 30-package: $(($(date +%s) - t0)) s"
[ $fail -eq 0 ] || { echo "30-package: failures above"; exit 1; }
echo "30-package: all package checks passed"
