#!/usr/bin/env bash
# Flash and RAM of the Cortex-M4F image (firmware/mcu), checked against the
# budget: the core with the shipped model in the profile's flash (16 KiB for the
# size profile, 64 KiB for speed: the build's mcu_budget.txt) with 2 KiB of it
# left free, and 4 KiB of RAM. usage: size_report.sh <build dir>
set -euo pipefail
dir=$1
flash_kib=$(sed -n 's/^flash_kib=\([0-9]*\)$/\1/p' "$dir/mcu_budget.txt")
budget=$((${flash_kib:?no flash_kib in $dir/mcu_budget.txt} * 1024))
elf=$dir/core_link_test.elf
here=$(cd "$(dirname "$0")" && pwd)
step=_ZN11glovebridge4core9Estimator4stepERKSt5arrayItLj5EERNS0_6OutputE

arm-none-eabi-size -A "$elf" | grep -E '^\.(text|rodata|data|bss|init|fini)\b'
read -r text data bss _ < <(arm-none-eabi-size "$elf" | tail -1)
sym_size() { arm-none-eabi-nm -S --radix=d "$elf" | awk -v s="$1" '$4 == s {print $2 + 0}'; }
model=$(sym_size _ZN11glovebridge3mcu6kModelE)
cases=$(sym_size _ZN11glovebridge3mcu6kCasesE)
# Code of the core as linked (only what the step reaches survives --gc-sections),
# plus libgcc's 64-bit division that it calls.
core_code=$(arm-none-eabi-nm -S -C --radix=d "$elf" | awk '$3 ~ /^[TtW]$/ && ($0 ~ /glovebridge::core::/ || $4 ~ /^__(aeabi_.*div|udivmoddi4)/) {s += $2} END {print s}')
arm-none-eabi-objdump -d --no-show-raw-insn "$elf" > "$dir/core_link_test.dis"
echo "deepest stack of Estimator::step:"
path=$(python3 "$here/stack_depth.py" "$dir/core_link_test.dis" "$step" | c++filt)
echo "$path"
stack=$(tail -1 <<<"$path")
flash=$((text + data - cases))
ram=$((data + bss + stack))
cat <<REPORT
core code (reached from the step, with libgcc division): $core_code bytes
model (const, in .rodata):                              $model bytes
check cases (test data, not counted below):             $cases bytes
image flash (text + rodata + data init - cases):        $flash bytes (budget $budget, of which 2048 stay free)
image static RAM (data + bss):                          $((data + bss)) bytes
step stack (deepest path):                              $stack bytes
RAM = static + step stack:                              $ram bytes (budget 4096; the caller's Output and Counts come on top)
REPORT
# At least 2 KiB of the flash stay free (issue 17): room for the next feature.
[ "$flash" -le $((budget - 2048)) ] || { echo "size_report: flash $flash > $((budget - 2048)) ($flash_kib KiB less 2 KiB kept free)" >&2; exit 1; }
[ "$ram" -le 4096 ] || { echo "size_report: RAM $ram > 4096" >&2; exit 1; }
echo "size_report: within budget"
