#!/usr/bin/env bash
# CI stage: the ARM builds.
# 1. arm64 and armhf with Debian's cross compilers and multiarch libraries; the
#    core, simulator and bridge unit tests run under qemu user-mode emulation
#    (CMAKE_CROSSCOMPILING_EMULATOR, set by cmake/toolchains/*), so a byte-order,
#    alignment or char-signedness bug on ARM fails here.
# 2. The core alone for a Cortex-M4F (firmware/mcu): the microcontroller
#    capacities and the generated flash model must reproduce the host's outputs
#    bit for bit, the bare-metal image must link, and its size is checked
#    against the budget in docs/PERFORMANCE.md. The image then runs on an
#    emulated Cortex-M4 (qemu-system-arm's mps2-an386, firmware/mcu/run_qemu.sh):
#    its check cases must pass there, and it reports instructions per step.
#    That part is bounded to 90 s in all (timeout; it takes about 20 s). The
#    same for the speed profile's image (-O3, the coarse pass, 64 KiB of flash).
#    The hal inputs and outputs suites run there too (on armhf only by default),
#    except the tests that start a thread (see qemu_cannot below and
#    docs/BOARDS.md). The packaged programs are built from the same build trees
#    by 32-package-arm.sh.
# Environment: CROSS_ARCHES (default "aarch64 armhf"), CROSS_SUITES (default
# "core model common sim bridge inputs calibration outputs": the tests/<suite> folders built and run; the
# rest of the tree is configured but not built, to keep the stage inside its
# time budget), CROSS_HAL_ARCHES (default "armhf": where the bridge, inputs and
# outputs suites of the default CROSS_SUITES run).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
arches=${CROSS_ARCHES:-aarch64 armhf}
suites=${CROSS_SUITES:-core model common sim bridge inputs calibration outputs}
# The hal suites parse and encode bytes (serial packets, USB reports, CAN
# frames). What ARM can change there against the amd64 builds is an unsigned
# char, 32-bit sizes and longs, and alignment: armhf has all of them, aarch64
# only the first, so by default they run on armhf alone (about a minute less).
# The bridge suite likewise: its tests are byte and integer code that armhf
# covers (unsigned char, 32-bit longs), and its test binary links the fitting and
# evaluation libraries, the stage's heaviest compile; aarch64 still builds the
# bridge and runs the main job under qemu (the Raspberry Pi 4 program).
hal_arches=${CROSS_HAL_ARCHES:-armhf}
jobs=$(nproc)
stage_start=$(date +%s)

declare -A deb_arch=([aarch64]=arm64 [armhf]=armhf)
declare -A triplet=([aarch64]=aarch64-linux-gnu [armhf]=arm-linux-gnueabihf)
declare -A qemu=([aarch64]=qemu-aarch64-static [armhf]=qemu-arm-static)
declare -A toolchain=([aarch64]=aarch64-linux-gnu [armhf]=arm-linux-gnueabihf)

# --- the target architectures' libraries (multiarch) -----------------------
# libmicrohttpd-dev: the web view (issue 27), so the ARM packages and the SD-card
# image serve the board's page as the x86 one does.
target_pkgs=(libusb-1.0-0-dev libgpiod-dev libusbgx-dev libconfig-dev libhidapi-dev zlib1g-dev libsystemd-dev
  libncurses-dev libgtest-dev libmicrohttpd-dev)
missing=()
for a in $arches; do
  d=${deb_arch[$a]}
  dpkg --print-foreign-architectures | grep -qx "$d" || dpkg --add-architecture "$d"
  for p in "${target_pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p:$d" 2>/dev/null | grep -q 'install ok installed' ||
      missing+=("$p:$d")
  done
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Configure with the preset when CMakePresets.json includes cmake/presets/cross.json,
# else with the same settings spelled out.
configure() {
  local a=$1 dir=build/cross-$1
  if cmake --list-presets 2>/dev/null | grep -q "\"cross-$a\""; then
    cmake --preset "cross-$a" >/dev/null
  else
    cmake -S . -B "$dir" -G "Unix Makefiles" \
      --toolchain "$top/cmake/toolchains/${toolchain[$a]}.cmake" \
      -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DGLOVEBRIDGE_BENCHMARKS=OFF \
      "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O2 -DNDEBUG" >/dev/null
  fi
}

# Tests that start the program through a shell script cannot use CMake's
# emulator hook (it only prefixes target executables), and this container has no
# binfmt_misc. They run here instead, with a wrapper that starts the target
# binary under qemu.
wrap() {
  local a=$1 bin=$2 out=$3
  printf '#!/bin/sh\nexec %s -L /usr/%s %s "$@"\n' "${qemu[$a]}" "${triplet[$a]}" "$bin" > "$out"
  chmod +x "$out"
}

# Tests that cannot run under Debian 12's qemu-user (7.2) and why. Creating a
# thread there hangs (qemu-aarch64) or crashes (qemu-arm): a three-line
# std::thread program does the same, so it is the emulator, not our code. The
# tests below start one: the PTY glove emulator's thread (SerialGlovePty), or
# libusb's event thread (libusb_init), the model loader's thread (ModelLoader.*),
# or start the ARM program from the ARM test (ServiceNotify.*, the two-glove
# unplug test: no binfmt_misc here; TwoHands' reload runs the model loader); the frame rig (bridge_allocation_tests) drains a PTY on a thread and is
# not built. TerminalWatch.* start the ARM bridge from the ARM test on a PTY,
# and bridge_live_view_tmux starts it inside tmux (no binfmt_misc here either);
# the terminal code's own tests (Terminal.*, LiveView.*) run here.
# They run natively in the amd64 builds.
# Tests that start a program from a shell or CMake script cannot use CMake's
# emulator hook (below); the bridge's one runs here with a wrapper.
declare -A qemu_cannot=(
  [bridge]='^(bridge_main_job|bridge_two_hands_unplug|bridge_live_view_tmux|TerminalWatch\..*|bridge_allocation_tests_NOT_BUILT|ModelLoader\..*|ServiceNotify\..*|TwoHands\.EachHandRunsItsOwnModelAndReloadsAlone)$'
  [inputs]='^(SerialPty\.(Dg5HandshakeThenStream|LateReaderIsNotALostGlove|Dg5PollModeAsksForEachPacket|Dg5WithPadByte|WirelessStreamsWithoutCommands|Dg16WithInterleavedInfoPackets|NoisyLineIsCountedAndNeverStops|UnplugIsLostReplugRedoesTheHandshake|SilentGloveIsLostAfterTheSilenceTime)|LibusbSource\.NoGloveOnThisMachineIsATimeoutWithAReason|inputs_probe_cli)$'
  [calibration]='^CalibrationFlow\.EndToEndOnAPtyGloveWithAPipeButton$'
  [outputs]='^outputs\.(can_dbc_canmatrix|candump_log2asc|cli_roundtrip)$')

for a in $arches; do
  t0=$(date +%s)
  dir=build/cross-$a
  echo "--- cross $a: configure"
  configure "$a"
  arch_suites=$suites
  if [ -z "${CROSS_SUITES:-}" ] && [[ " $hal_arches " != *" $a "* ]]; then
    arch_suites="core model common sim"
  fi
  targets=()
  for s in $arch_suites; do
    case $s in
      core) targets+=(core_tests glovebridge_core) ;;
      model) targets+=(model_tests) ;;
      common) targets+=(common_tests) ;;
      sim) targets+=(sim_tests) ;;
      bridge) targets+=(bridge_tests glovebridge) ;;
      inputs) targets+=(inputs_usb_tests inputs_serial_tests inputs_iio_tests inputs_button_led_tests
        inputs_board_tests) ;;
      calibration) targets+=(calibration_tests) ;;
      outputs) targets+=(outputs_tests) ;;
      *) echo "20-cross: unknown suite $s" >&2; exit 2 ;;
    esac
  done
  [[ " ${targets[*]} " == *" glovebridge "* ]] || targets+=(glovebridge)  # for the main job
  echo "--- cross $a: build ${targets[*]}"
  cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
  # The binaries really are for the target (a host binary would pass too easily).
  kind=$(file -L "$dir/tests/core/core_tests")
  echo "$kind"
  grep -q "ARM" <<<"$kind" || { echo "20-cross: core_tests is not an ARM binary" >&2; exit 1; }
  for s in $arch_suites; do
    echo "--- cross $a: ctest tests/$s under ${qemu[$a]}"
    excluded=()
    [ -z "${qemu_cannot[$s]:-}" ] || excluded=(-E "${qemu_cannot[$s]}")
    ctest --test-dir "$dir/tests/$s" -j "$jobs" --output-on-failure --timeout 300 --no-tests=error \
      "${excluded[@]}"
  done
  echo "--- cross $a: bridge main job (tests/bridge/run_main_job.sh) under ${qemu[$a]}"
  wrap "$a" "$top/$dir/firmware/bridge/glovebridge" "$dir/glovebridge-qemu"
  bash tests/bridge/run_main_job.sh "$dir/glovebridge-qemu" boards/sim.board \
    "$top/../shared/data/west-hogan-r2g"
  echo "--- cross $a: $(($(date +%s) - t0)) s"
done

# --- the core on a Cortex-M4F ------------------------------------------------
t0=$(date +%s)
echo "--- mcu: generate the flash model from the default model"
cmake -S firmware/mcu/model_gen -B build/mcu-model-gen -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/mcu-model-gen -j "$jobs" --target mcu_model_gen
build/mcu-model-gen/mcu_model_gen > build/mcu_model_data.cpp
echo "--- mcu: the microcontroller capacities and the flash model on this host"
cmake -S firmware/mcu -B build/mcu-host -DCMAKE_BUILD_TYPE=Release \
  -DGLOVEBRIDGE_MCU_MODEL="$top/build/mcu_model_data.cpp" >/dev/null
cmake --build build/mcu-host -j "$jobs"
build/mcu-host/mcu_check
if [[ " $arches " == *" armhf "* ]]; then
  echo "--- mcu: the same check on 32-bit ARM (armhf under qemu-arm)"
  cmake -S firmware/mcu -B build/mcu-armhf -DCMAKE_BUILD_TYPE=Release \
    --toolchain "$top/cmake/toolchains/arm-linux-gnueabihf.cmake" \
    -DGLOVEBRIDGE_MCU_MODEL="$top/build/mcu_model_data.cpp" >/dev/null
  cmake --build build/mcu-armhf -j "$jobs"
  qemu-arm-static -L /usr/arm-linux-gnueabihf build/mcu-armhf/mcu_check
fi
# mcu_image DIR BUILD_TYPE PROFILE: one Cortex-M4F image built, size-checked and
# run on an emulated Cortex-M4 (qemu-system-arm mps2-an386), each run bounded to
# 90 s. The size profile is the 16 KiB image; the speed profile
# (firmware/mcu/CMakeLists.txt: -O3 and the search's coarse pass, for a chip with
# 64 KiB of flash) about 40 s to build and 15 s to run.
mcu_image() {
  echo "--- mcu: Cortex-M4F image, $3 profile"
  cmake -S firmware/mcu -B "$1" -DCMAKE_BUILD_TYPE="$2" -DGLOVEBRIDGE_MCU_PROFILE="$3" \
    --toolchain "$top/cmake/toolchains/arm-none-eabi-cortex-m4f.cmake" \
    -DGLOVEBRIDGE_MCU_MODEL="$top/build/mcu_model_data.cpp" >/dev/null
  cmake --build "$1" -j "$jobs"
  bash firmware/mcu/size_report.sh "$1"
  echo "--- mcu: the $3 image on an emulated Cortex-M4 (qemu-system-arm mps2-an386)"
  timeout 90 bash firmware/mcu/run_qemu.sh "$1"
}
mcu_image build/mcu-cortex-m4 MinSizeRel size
mcu_image build/mcu-cortex-m4-speed Release speed
echo "--- mcu: $(($(date +%s) - t0)) s"
echo "--- 20-cross: $(($(date +%s) - stage_start)) s in all"
