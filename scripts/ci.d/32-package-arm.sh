#!/usr/bin/env bash
# CI stage: the arm64 and armhf Debian packages, built with cpack from the cross
# builds that 20-cross.sh leaves in build/cross-<arch> (only the packaged
# programs not built there yet are compiled). For each:
# - the control data: Architecture, and every shared library that any packaged
#   program needs resolves, through the target's multiarch directories, to a
#   Debian package of that architecture named in Depends (and every package in
#   Depends exists for that architecture);
# - every ELF file in it is an ARM program of the right kind (file, readelf);
# - the same content, unit and install/purge checks as the amd64 package
#   (lib/deb_checks.sh), installing with `dpkg --root` after adding the
#   architecture to that root's dpkg database;
# - the packaged glovebridge, run from the unpacked tree under qemu-user on the
#   packaged sim board, writes 20 well-formed JSON frames that equal those of
#   the amd64 build of the same source.
# Environment: CROSS_ARCHES (default "aarch64 armhf"), as for 20-cross.sh.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
arches=${CROSS_ARCHES:-aarch64 armhf}
jobs=$(nproc)
stage_start=$(date +%s)
. "$top/scripts/ci.d/lib/deb_checks.sh"

declare -A deb_arch=([aarch64]=arm64 [armhf]=armhf)
declare -A triplet=([aarch64]=aarch64-linux-gnu [armhf]=arm-linux-gnueabihf)
declare -A qemu=([aarch64]=qemu-aarch64-static [armhf]=qemu-arm-static)
# What `file` and `readelf -h` say of a program for each target, and its loader.
declare -A file_kind=([aarch64]='ELF 64-bit LSB pie executable, ARM aarch64'
  [armhf]='ELF 32-bit LSB pie executable, ARM, EABI5')
declare -A machine=([aarch64]=AArch64 [armhf]=ARM)
declare -A loader=([aarch64]=/lib/ld-linux-aarch64.so.1 [armhf]=/lib/ld-linux-armhf.so.3)
packaged=(glovebridge glovectl glovebridge-probe glovebridge-gadget glovebridge-emit)

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# The reference frames: the amd64 build of the same source (sim-release, which
# test.sh and 30-package.sh have built already; this only relinks if stale).
cmake --preset sim-release >/dev/null
cmake --build build/sim-release -j "$jobs" --target glovebridge
frames() { "$@" --frames 20 --fast --view json 2>/dev/null | sed -E 's/"t":[0-9.]+,//'; }
frames build/sim-release/firmware/bridge/glovebridge --board boards/sim.board > "$scratch/amd64.json"

# The Debian package that holds a shared library of architecture $2, or nothing.
# The cross toolchain's own libstdc++/libgcc copies (/usr/<triplet>/lib, package
# libstdc++6-arm64-cross...) stand for the target's libstdc++6, libgcc-s1.
lib_package() {
  local so=$1 d=$2 t=$3 p dir
  for dir in /lib/$t /usr/lib/$t; do
    if [ -e "$dir/$so" ]; then
      p=$(dpkg -S "$dir/$so" 2>/dev/null | grep ":$d: " | head -1 | cut -d: -f1) || true
      [ -n "$p" ] && { echo "$p"; return; }
    fi
  done
  if [ -e "/usr/$t/lib/$so" ]; then
    p=$(dpkg -S "/usr/$t/lib/$so" 2>/dev/null | head -1 | cut -d: -f1) || true
    [ -n "$p" ] && echo "${p%-$d-cross}"
  fi
}

for a in $arches; do
  t0=$(date +%s)
  d=${deb_arch[$a]} t=${triplet[$a]} dir=build/cross-$a
  out=$top/build/package-$d
  echo "--- package $d: build ${packaged[*]} in $dir"
  if [ ! -f "$dir/CPackConfig.cmake" ]; then cmake --preset "cross-$a" >/dev/null; fi
  cmake --build "$dir" -j "$jobs" --target "${packaged[@]}"
  rm -rf "$out" && mkdir -p "$out"
  (cd "$out" && cpack --config "$top/$dir/CPackConfig.cmake" -G DEB) > "$scratch/cpack-$d.log" ||
    { cat "$scratch/cpack-$d.log"; exit 1; }
  deb=$(ls "$out"/glovebridge_*_"$d".deb)
  echo "--- package $d: $deb"
  dpkg-deb --info "$deb"
  root=$scratch/$d/x
  mkdir -p "$scratch/$d"
  dpkg-deb -x "$deb" "$root"
  dpkg-deb -e "$deb" "$scratch/$d/control"

  echo "--- package $d: control data and libraries"
  check "[ \"\$(dpkg-deb -f '$deb' Architecture)\" = $d ]" "Architecture: $d"
  depends=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed -E 's/^ *//; s/ .*//' | sort -u)
  # One apt-cache call for all of them: each call rebuilds apt's cache (seconds).
  # shellcheck disable=SC2046
  apt-cache show --no-all-versions $(printf "%s:$d " $depends) 2>/dev/null |
    awk '/^Package:/ {p = $2} /^Architecture:/ {print p ":" $2}' > "$scratch/$d/available" || true
  for p in $depends; do
    check "grep -qx '$p:$d' '$scratch/$d/available'" "Depends $p exists as $p:$d"
  done
  elves=()
  while IFS= read -r f; do
    file -b "$f" | grep -q '^ELF' && elves+=("$f")
  done < <(find "$root" -type f | sort)
  check "[ ${#elves[@]} -eq ${#packaged[@]} ]" "${#packaged[@]} ELF programs in the package (found ${#elves[@]})"
  needed=$(for f in "${elves[@]}"; do readelf -d "$f" | sed -n -E 's/.*\(NEEDED\).*\[(.*)\]/\1/p'; done | sort -u)
  for so in $needed; do
    p=$(lib_package "$so" "$d" "$t")
    check "[ -n '$p' ] && grep -qx '$p' <<<'$depends'" "$so (needed) is in $d package ${p:-?}, named in Depends"
  done
  for f in "${elves[@]}"; do
    n=${f#"$root"}
    check "file -b '$f' | grep -q '^${file_kind[$a]}'" "$n: ${file_kind[$a]}"
    check "readelf -h '$f' | grep -q 'Machine: *${machine[$a]}\$'" "$n: readelf Machine ${machine[$a]}"
    check "readelf -l '$f' | grep -qF '[Requesting program interpreter: ${loader[$a]}]'" "$n: loader ${loader[$a]}"
    if [ "$a" = armhf ]; then
      check "readelf -A '$f' | grep -q 'Tag_ABI_VFP_args: VFP registers'" "$n: hard-float calling convention"
    fi
  done

  echo "--- package $d: contents and units"
  deb_content_checks "$deb" "$root" "$scratch/$d/control"
  deb_verify_units "$root" "$scratch/$d"

  echo "--- package $d: the packaged bridge under ${qemu[$a]}"
  frames "${qemu[$a]}" -L "/usr/$t" "$root/usr/bin/glovebridge" \
    --board "$root/etc/glovebridge/boards/sim.board" > "$scratch/$d.json" || true
  check "python3 '$top/scripts/ci.d/lib/check_frames.py' '$scratch/$d.json' 20" "20 well-formed JSON frames"
  check "cmp -s '$scratch/$d.json' '$scratch/amd64.json'" "the frames equal the amd64 build's ($(diff "$scratch/$d.json" "$scratch/amd64.json" | grep -c '^<' || true) differ)"
  check "${qemu[$a]} -L /usr/$t '$root/usr/bin/glovectl' --help >/dev/null" "packaged glovectl runs"

  echo "--- package $d: dpkg --root install and purge"
  mkdir -p "$scratch/$d/inst"
  deb_install_purge "$deb" "$scratch/$d/inst" "$d"
  echo "--- package $d: $(($(date +%s) - t0)) s"
done

echo "--- 32-package-arm: $(($(date +%s) - stage_start)) s in all"
[ $fail -eq 0 ] || { echo "32-package-arm: failures above"; exit 1; }
echo "32-package-arm: all package checks passed"
