# Sourced by run.sh. Fetches Debian's own kernel image package (never installs it,
# never touches /boot) and unpacks it into the cache, then decompresses vmlinuz once.
#
# The kernel ABI is taken from the installed linux-headers-amd64 so that the image,
# its modules and the out-of-tree gpio-sim module always match exactly.

# Prints the ABI name (e.g. 6.1.0-58-amd64) of the installed headers.
vm_kernel_abi() {
  local dep
  dep=$(dpkg-query -W -f='${Depends}' linux-headers-amd64 2>/dev/null) || {
    vm_die "linux-headers-amd64 is not installed (apt-get install --no-install-recommends linux-headers-amd64)"
  }
  # "linux-headers-6.1.0-58-amd64 (= 6.1.xxx-1)" -> 6.1.0-58-amd64
  dep=${dep%% *}
  echo "${dep#linux-headers-}"
}

# Unpacks linux-image-$abi into $1 (cache dir); sets VM_KDIR (the unpacked tree),
# VM_VMLINUX (uncompressed kernel to boot) and VM_MODDIR (its modules tree).
vm_fetch_kernel() {
  local cache=$1 abi=$2
  VM_KDIR=$cache/kernel-$abi
  VM_MODDIR=$VM_KDIR/root/lib/modules/$abi
  VM_VMLINUX=$VM_KDIR/vmlinux
  if [ -s "$VM_VMLINUX" ] && [ -d "$VM_MODDIR" ]; then
    return 0
  fi
  vm_log "fetching linux-image-$abi (apt-get download, unpacked under $VM_KDIR)"
  rm -rf "$VM_KDIR"
  mkdir -p "$VM_KDIR/deb"
  # apt-get download writes into the working directory; as root it warns that the
  # download is unsandboxed, which is harmless here.
  (cd "$VM_KDIR/deb" && apt-get download -q "linux-image-$abi" 2>&1 | grep -v unsandboxed) || true
  local deb
  deb=$(ls "$VM_KDIR"/deb/linux-image-"$abi"_*.deb 2>/dev/null | head -n1)
  [ -n "$deb" ] || vm_die "apt-get download linux-image-$abi produced no .deb"
  dpkg-deb -x "$deb" "$VM_KDIR/root"
  [ -d "$VM_MODDIR" ] || vm_die "no modules in $deb"
  vm_decompress_vmlinuz "$VM_KDIR/root/boot/vmlinuz-$abi" "$VM_VMLINUX.tmp"
  mv "$VM_VMLINUX.tmp" "$VM_VMLINUX"
  rm -rf "$VM_KDIR/deb"
}

# bzImage carries an XZ stream after the setup code; booting the uncompressed ELF
# (qemu loads it through its PVH entry note) saves about 3 s of every boot under TCG.
vm_decompress_vmlinuz() {
  local in=$1 out=$2 off
  off=$(LC_ALL=C grep -obUaP '\xfd7zXZ\x00' "$in" | head -n1 | cut -d: -f1)
  [ -n "$off" ] || vm_die "no XZ payload found in $in"
  # xz complains about the trailing data after the stream; the output is complete.
  tail -c +$((off + 1)) "$in" | xz -dc >"$out" 2>/dev/null || true
  [ "$(head -c 4 "$out" | od -An -c | tr -d ' ')" = '177ELF' ] || vm_die "decompressing $in did not give an ELF"
}
