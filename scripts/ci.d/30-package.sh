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
# The web view's assets go into the package: three.js through npm (installed
# where there is none), so the package always serves the page.
"$top/scripts/setup-web.sh" --page-only
rm -rf "$out" && mkdir -p "$out"
(cd "$out" && cpack --config "$top/$build/CPackConfig.cmake" -G DEB)
deb=$(ls "$out"/glovebridge_*_amd64.deb)
echo "--- package: $deb"
dpkg-deb --info "$deb"
. "$top/scripts/ci.d/lib/deb_checks.sh"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
root=$scratch/x
dpkg-deb -x "$deb" "$root"
dpkg-deb -e "$deb" "$scratch/control"
deb_content_checks "$deb" "$root" "$scratch/control"
check "dpkg-deb -f '$deb' Depends | grep -q libusb-1.0-0 && dpkg-deb -f '$deb' Depends | grep -q '(>='" "Depends was computed by dpkg-shlibdeps (versioned)"
# The packaged programs run (from the scratch root, on the packaged sim board).
check "'$root/usr/bin/glovebridge' --board '$root/etc/glovebridge/boards/sim.board' --frames 20 --fast --view json | wc -l | grep -qx 20" "packaged bridge runs the packaged sim board"
check "'$root/usr/bin/glovectl' --help >/dev/null" "packaged glovectl runs"
check "[ -f '$root/usr/share/glovebridge/web/page/index.html' ] && [ -f '$root/usr/share/glovebridge/web/three/three.module.js' ] && [ -f '$root/usr/share/glovebridge/web/three/three.core.js' ] && [ -f '$root/usr/share/doc/glovebridge/three.js-LICENSE' ]" "the web view's page, three.js and its licence are in the package"
check "diff -r web/page '$root/usr/share/glovebridge/web/page' && cmp web/node_modules/three/build/three.module.js '$root/usr/share/glovebridge/web/three/three.module.js' && cmp web/node_modules/three/build/three.core.js '$root/usr/share/glovebridge/web/three/three.core.js'" "the packaged page and three.js are the source tree's"
# The three.js add-ons the hand needs (GLTFLoader and its imports, OrbitControls).
addons=(loaders/GLTFLoader.js controls/OrbitControls.js utils/BufferGeometryUtils.js utils/SkeletonUtils.js)
check "(for a in ${addons[*]}; do cmp web/node_modules/three/examples/jsm/\$a '$root/usr/share/glovebridge/web/three/addons/'\$a || exit 1; done)" "the packaged three.js add-ons are the source tree's"
# The packaged bridge finds them beside itself and serves the page (port 0: any free
# one); `timeout` bounds it should the web view ever fail to end after --frames again.
check "timeout 30 '$root/usr/bin/glovebridge' --board '$root/etc/glovebridge/boards/sim.board' --frames 5 --fast --view web --listen 127.0.0.1:0 2>&1 | grep -q 'web view on .*page from $root/usr/share/glovebridge/web'" "packaged bridge serves its web view from the packaged assets"

echo "--- systemd-analyze verify"
deb_verify_units "$root" "$scratch"

echo "--- dpkg --root install and purge"
deb_install_purge "$deb" "$scratch"

echo "--- 30-package: $(($(date +%s) - t0)) s"
[ $fail -eq 0 ] || { echo "30-package: failures above"; exit 1; }
echo "30-package: all package checks passed"
