#!/usr/bin/env bash
# Instructions per estimator step on ARM, counted under qemu user-mode emulation
# (valgrind here runs amd64 programs only). The same benchmarks/step_runner.cpp
# as benchmarks/callgrind_step.sh (same model, same 2,000 inputs), so the figures
# compare with the x86 callgrind ones.
#
# Usage: benchmarks/arm_instructions.sh TARGET [MOTIONS POINTS [clamp|noclamp [uniform|hand [paper|natural]]]]
#   TARGET  aarch64    build/cross-aarch64's core and model (GCC 12, -O3), qemu-aarch64
#           armhf      build/cross-armhf's (ARMv7-A Thumb-2, VFPv3-D16, -O3), qemu-arm
#           cortex-m4  the core's sources compiled here as for the Cortex-M4F image
#                      (-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os,
#                      no exceptions or RTTI) but by the Linux armhf cross compiler,
#                      linked into an armhf Linux runner with the M4 libgcc, run by qemu-arm:
#                      see docs/PERFORMANCE.md for what that does and does not measure
#           x86_64     build/sim-release's step_runner under qemu-x86_64: the method's
#                      check against callgrind_step.sh on the very same binary
#
# How: qemu runs the runner with -singlestep (one guest instruction per
# translation block) and -d exec,nochain (a log line for every block executed,
# none skipped by block chaining), so the log has one line per executed guest
# instruction, with the symbol of its address. counting.awk counts the lines
# from each entry into Estimator::step until control is back in main: the
# instructions of the step and of everything it calls (libgcc, PLT stubs),
# which is what callgrind's --toggle-collect counts. It also counts the entries:
# anything but exactly N is an error. ARM_STEPS changes N (default 2,000, as
# callgrind_step.sh), ARM_BY_SYMBOL=1 adds the count per symbol.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: $0 aarch64|armhf|cortex-m4|x86_64 [MOTIONS POINTS [clamp|noclamp [uniform|hand]]]}
motions=${2:-3} points=${3:-32} clamp=${4:-noclamp} inputs=${5:-uniform} method=${6:-paper}
n=${ARM_STEPS:-2000}
work=$top/build/arm-instructions
mkdir -p "$work"

release_flags=(-O3 -DNDEBUG -std=c++20 -Wall -Wextra -Werror -Wno-psabi)
includes=(-I"$top/firmware/core/include" -I"$top/firmware/model/include" -I"$top/tests/core")
# runner_from_build TRIPLET BUILD_DIR: step_runner.cpp compiled like the Release
# build and linked with that cross build's own core and model libraries.
runner_from_build() {
  local t=$1 b=$top/$2
  # The model library writes model files through glovebridge_files (the one atomic write).
  cmake --build "$b" -j 2 --target glovebridge_model glovebridge_files >/dev/null
  "$t-g++" "${release_flags[@]}" "${includes[@]}" "$top/benchmarks/step_runner.cpp" \
    "$b/firmware/model/libglovebridge_model.a" "$b/firmware/files/libglovebridge_files.a" \
    "$b/firmware/core/libglovebridge_core.a" -lz \
    -o "$runner"
}

case $target in
  aarch64)
    runner=$work/step_runner-aarch64
    runner_from_build aarch64-linux-gnu build/cross-aarch64
    run=(qemu-aarch64-static -L /usr/aarch64-linux-gnu) ;;
  armhf)
    runner=$work/step_runner-armhf
    runner_from_build arm-linux-gnueabihf build/cross-armhf
    run=(qemu-arm-static -L /usr/arm-linux-gnueabihf) ;;
  cortex-m4)
    # The core as the M4 image has it (cmake/toolchains/arm-none-eabi-cortex-m4f.cmake),
    # the model compiler and runner as ordinary armhf code around it.
    runner=$work/step_runner-cortex-m4
    # The image's root table too (firmware/mcu/mcu_capacity.hpp: 64 entries); the
    # capacities that shape the Model stay the runner's, as its model library's.
    # That library (compile-time code, not in the step) is an armhf build's with
    # the 256-entry table: the step's own code is all in these objects, so only an
    # inline root the linker happened to take from the library could differ, in
    # instructions, never in results (the checksum is checked).
    table_bits=$(sed -n 's/^#define GLOVEBRIDGE_MCU_SQRT_TABLE_BITS \([0-9]*\)$/\1/p' \
      "$top/firmware/mcu/mcu_capacity.hpp")
    m4=(-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os -DNDEBUG -std=c++20
      -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wall -Wextra -Werror -Wno-psabi
      -DGLOVEBRIDGE_SQRT_TABLE_BITS="${table_bits:?mcu_capacity.hpp names no table size}")
    # The image's profile (firmware/mcu/CMakeLists.txt): ARM_M4_PROFILE=size (the
    # default: -Os, the search without its coarse pass, as the 16 KiB image) or
    # speed (-O3 and the coarse pass's SIMD32 backend, as the 64 KiB image). The
    # Model's layout depends on the pass, so the model library and the runner are
    # built with the same setting: a cross-armhf build of its own
    # (build/cross-armhf-m4-coarseN, the model library alone).
    case ${ARM_M4_PROFILE:-size} in
      size) coarse=0 ;;
      speed) coarse=1; m4=("${m4[@]/-Os/-O3}") ;;
      *) echo "arm_instructions.sh: ARM_M4_PROFILE is size or speed" >&2; exit 2 ;;
    esac
    m4+=(-DGLOVEBRIDGE_COARSE_SEARCH="$coarse")
    release_flags+=(-DGLOVEBRIDGE_COARSE_SEARCH="$coarse")
    srcs=("$top"/firmware/core/src/*.cpp)
    [ "$coarse" = 0 ] || srcs+=("$top/firmware/core/src/search_backend/coarse_pass_simd32.cpp")
    objs=()
    for src in "${srcs[@]}"; do
      o=$work/m4-$(basename "$src" .cpp).o
      arm-linux-gnueabihf-g++ "${m4[@]}" -I"$top/firmware/core/include" -c "$src" -o "$o"
      objs+=("$o")
    done
    model_build=$top/build/cross-armhf-m4-coarse$coarse
    [ -f "$model_build/CMakeCache.txt" ] ||
      cmake --preset cross-armhf -B "$model_build" -DGLOVEBRIDGE_BENCHMARKS=OFF \
        -DCMAKE_CXX_FLAGS="-DGLOVEBRIDGE_COARSE_SEARCH=$coarse" >/dev/null
    cmake --build "$model_build" -j 2 --target glovebridge_model glovebridge_files >/dev/null
    # The 64-bit division the step calls (__aeabi_ldivmod, __udivmoddi4) comes
    # from the M4 image's libgcc (arm-none-eabi, thumb/v7e-m+fp/hard): a partial
    # link of the core with it takes just those members. The linker refuses to
    # mix M-profile and A-profile objects unless told (--no-warn-mismatch); the
    # code is the same either way, and qemu's default CPU runs both.
    m4_libgcc=$(arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -print-libgcc-file-name)
    arm-none-eabi-ld -r "${objs[@]}" "$m4_libgcc" -o "$work/m4-core-libgcc.o" 2>/dev/null
    arm-linux-gnueabihf-g++ "${release_flags[@]}" "${includes[@]}" "$top/benchmarks/step_runner.cpp" \
      "$model_build/firmware/model/libglovebridge_model.a" \
      "$model_build/firmware/files/libglovebridge_files.a" "$work/m4-core-libgcc.o" -lz \
      -Wl,--no-warn-mismatch -Wl,-z,noexecstack -o "$runner"
    run=(qemu-arm-static -L /usr/arm-linux-gnueabihf) ;;
  x86_64)
    runner=$top/build/sim-release/benchmarks/step_runner
    cmake --build "$top/build/sim-release" -j 2 --target step_runner >/dev/null
    run=(qemu-x86_64-static) ;;
  *) echo "arm_instructions.sh: unknown target $target" >&2; exit 2 ;;
esac

case $target in aarch64) nm=aarch64-linux-gnu-nm ;; x86_64) nm=nm ;; *) nm=arm-linux-gnueabihf-nm ;; esac
step=$("$nm" "$runner" | awk '$3 ~ /^_ZNK?11glovebridge4core9Estimator4step/ {print $3}')
[ "$(wc -w <<<"$step")" -eq 1 ] || { echo "arm_instructions.sh: no single Estimator::step symbol in $runner" >&2; exit 1; }

result=$work/count-$target-$motions-$points-$clamp-$inputs-$method
# ARM_BY_SYMBOL=1: also the count per symbol, in $result.symbols.
by_symbol=""
[ -z "${ARM_BY_SYMBOL:-}" ] || by_symbol=$result.symbols
rm -f "$result" "$result.symbols"
"${run[@]}" -singlestep -d exec,nochain -D >(awk -v step="$step" -v by_symbol="$by_symbol" \
  -f "$top/benchmarks/counting.awk" > "$result") \
  "$runner" "$n" "$motions" "$points" "$clamp" "$inputs" "$method" > "$work/runner.out"
# The log's reader ends when qemu closes the log; wait for its result.
for _ in $(seq 100); do [ -s "$result" ] && break; sleep 0.1; done
if [ -n "$by_symbol" ]; then
  for _ in $(seq 100); do [ -s "$by_symbol" ] && break; sleep 0.1; done
fi
read -r total calls < "$result"
[ "$calls" -eq "$n" ] || { echo "arm_instructions.sh: $calls entries into the step, expected $n" >&2; exit 1; }
[ -z "$by_symbol" ] || { echo "per symbol ($by_symbol):"; head -8 "$by_symbol"; }
echo "$target: instructions per step ($method, $motions motions x $points points, $clamp, $inputs inputs): $((total / n)) ($total over $n steps; runner: $(cat "$work/runner.out"))"
