# Sourced by tests/image/run.sh. gpio-sim for the SD-card image's own arm64
# kernel, which (like Debian's amd64 one) does not build it: the x86 VM tests'
# out-of-tree build (tests/vm/lib/gpio-sim.sh, gpio_sim_make), cross-compiled
# on the host against that kernel's exact linux-headers-ABI-arm64 and -common,
# with the amd64 linux-kbuild-6.1 of the same version (the arm64 headers'
# scripts/ point at linux-kbuild-6.1, whose arm64 fixdep and modpost cannot run
# here) and the linux-source-6.1 of the same version. The packages are fetched
# with apt-get download and unpacked with dpkg-deb -x (no maintainer scripts,
# nothing installed); the arm64 architecture must be known to apt
# (dpkg --add-architecture arm64, as scripts/ci.d/20-cross.sh does).
#
# The module is cached by its inputs: the ABI, the four packages' SHA256 (from
# apt's lists, so no download is needed to find the key) and the two build
# scripts. Cold: 40 s to 65 s (153 MB downloaded, the build 11 s); cached: none.
# The sourcing script defines vm_log and vm_die.

# img_gpio_sim_ko CACHE ABI: builds CACHE/gpio-sim-ABI-KEY/gpio-sim.ko unless
# present (ABI as in the image's vmlinuz-ABI: 6.1.0-50-arm64); sets IMG_GPIO_SIM_KO.
img_gpio_sim_ko() {
  local cache=$1 abi=$2 here
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  local vmlib=$here/../../vm/lib/gpio-sim.sh
  case $abi in *-arm64) ;; *) vm_die "kernel ABI '$abi': not an arm64 one" ;; esac
  command -v aarch64-linux-gnu-gcc-12 >/dev/null ||
    vm_die "aarch64-linux-gnu-gcc-12 missing (scripts/install-deps.sh image: gcc-aarch64-linux-gnu)"
  local version
  version=$(apt-cache show "linux-headers-$abi:arm64" 2>/dev/null | sed -n 's/^Version: //p' | head -n1)
  [ -n "$version" ] || vm_die "apt knows no linux-headers-$abi:arm64 (dpkg --add-architecture arm64 && apt-get update)"
  local pkgs="linux-headers-$abi:arm64=$version linux-headers-${abi%-arm64}-common=$version"
  pkgs="$pkgs linux-kbuild-6.1:amd64=$version linux-source-6.1=$version"
  # One apt-cache call (each one rebuilds apt's cache: seconds on a loaded machine).
  local sums p key
  # shellcheck disable=SC2086
  sums=$(apt-cache show $pkgs 2>/dev/null |
    awk '/^Package:/ { p = $2 } /^Version:/ { v = $2 } /^Architecture:/ { a = $2 } /^SHA256:/ { print p ":" a "=" v, $2 }')
  [ "$(echo "$sums" | grep -c .)" -eq 4 ] || vm_die "apt knows not all of $pkgs (apt-get update): ${sums:-none}"
  key=$({
    echo "$abi $sums"
    sha256sum "$vmlib" "${BASH_SOURCE[0]}" | cut -d' ' -f1
  } | sha256sum | cut -c1-16)
  local dir=$cache/gpio-sim-$abi-$key
  IMG_GPIO_SIM_KO=$dir/gpio-sim.ko
  [ -s "$IMG_GPIO_SIM_KO" ] && { vm_log "gpio-sim.ko for $abi cached ($dir)"; return 0; }
  vm_log "gpio-sim.ko for $abi ($version): fetching the headers, kbuild and source packages"
  local tmp=$dir.tmp
  rm -rf "$tmp"
  mkdir -p "$tmp/deb" "$tmp/root"
  # shellcheck disable=SC2086
  (cd "$tmp/deb" && timeout 600 apt-get download -q $pkgs 2>&1 | grep -v unsandboxed) || true
  for p in $pkgs; do
    p=${p%%=*}
    ls "$tmp/deb/${p%%:*}"_*.deb >/dev/null 2>&1 || vm_die "apt-get download $p gave no .deb"
  done
  local d
  for d in "$tmp"/deb/*.deb; do dpkg-deb -x "$d" "$tmp/root"; done
  # The headers' Makefile includes the -common tree by its installed path.
  local hdr=$tmp/root/usr/src/linux-headers-$abi
  sed -i "s|^include /usr/src/|include $tmp/root/usr/src/|" "$hdr/Makefile"
  . "$vmlib"
  gpio_sim_make "$tmp/ko" "$hdr" "$tmp/root/usr/src/linux-source-6.1.tar.xz" ARCH=arm64 CROSS_COMPILE=aarch64-linux-gnu-
  local magic
  magic=$(modinfo -F vermagic "$tmp/ko/gpio-sim.ko")
  case $magic in "$abi "*aarch64*) ;; *) vm_die "gpio-sim.ko's vermagic '$magic' is not $abi's" ;; esac
  mkdir -p "$dir"
  cp "$tmp/ko/gpio-sim.ko" "$dir/gpio-sim.ko.tmp"
  echo "$version $magic" >"$dir/SOURCE"
  mv "$dir/gpio-sim.ko.tmp" "$IMG_GPIO_SIM_KO"
  rm -rf "$tmp"
  # Keep the two newest builds (a new kernel ABI or point release makes a new one).
  ls -1dt "$cache"/gpio-sim-*/ 2>/dev/null | tail -n +3 | xargs -r rm -rf
  vm_log "gpio-sim.ko for $abi built: vermagic $magic"
}
