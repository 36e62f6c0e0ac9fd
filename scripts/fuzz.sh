#!/usr/bin/env bash
# Builds the libFuzzer targets in tests/fuzz/ with clang under ASan+UBSan (every
# UBSan check fatal) into ONE binary (tests/fuzz/fuzz_main.cpp picks the target
# from $GLOVEBRIDGE_FUZZ_TARGET), so each parser is compiled once, two at a
# time, through ccache when it is installed; then runs each target for SECONDS
# (default 20) on a seed corpus made from the project's own files. A crash,
# leak or sanitizer report fails the run; the input that caused it is kept in
# build/fuzz/<target>/ (crash-*) to become a regression test.
# usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-20}
shift || true
out=$top/build/fuzz
mkdir -p "$out/obj"
cxx=${CXX_FUZZ:-clang++}
launcher=()
# ccache: paths below the tree are hashed relative to it (CCACHE_BASEDIR, and
# not the working folder, CCACHE_NOHASHDIR), so a fresh CI clone reuses the
# objects of an earlier run for every unchanged file.
command -v ccache >/dev/null && launcher=(ccache)
export CCACHE_BASEDIR=$top CCACHE_NOHASHDIR=true
common=(-std=c++20 -g -O1 -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The web view's HTTP library (libmicrohttpd): its include flags, if any.
read -r -a mhd_flags <<< "$(pkg-config --cflags libmicrohttpd)"
common+=("${mhd_flags[@]}")
# Eigen (the joint CSV target reaches fitting's dataset.cpp, whose BVH reader
# includes it).
read -r -a eigen_flags <<< "$(pkg-config --cflags eigen3)"
common+=("${eigen_flags[@]}")
for inc in "$top"/hal/*/include "$top"/sim/*/include "$top"/firmware/*/include \
  "$top"/host_tools/*/include "$top"/firmware/bridge; do common+=(-I "$inc"); done

all_targets=(model_file joint_csv serial_framer candump opengloves_line board_file usb_report
  capture_lines http_request)
# The parsers and what they call (one list: the binary links them all).
cd "$top"
srcs=(firmware/model/src/model_file.cpp firmware/files/src/atomic_file.cpp
  firmware/files/src/number_parse.cpp firmware/model/src/eq4.cpp
  host_tools/fitting/src/bvh_parse.cpp host_tools/fitting/src/bvh_flexion.cpp
  firmware/model/src/model_spec.cpp firmware/model/src/compile.cpp firmware/model/src/user_motions.cpp
  firmware/core/src/*.cpp
  firmware/core/src/search_backend/coarse_pass_sse2.cpp
  sim/recording/src/joint_csv.cpp sim/recording/src/sensor_model.cpp
  hal/common/src/*.cpp
  # The inputs the board check builds (source_factory.cpp makes every source type).
  $(ls hal/inputs/src/*.cpp | grep -v -E '/capture\.cpp$')
  hal/outputs/src/candump.cpp hal/outputs/src/opengloves_codec.cpp
  host_tools/fitting/src/sensor_recording.cpp host_tools/fitting/src/dataset.cpp
  hal/outputs/src/web_server.cpp hal/outputs/src/web_listen.cpp hal/outputs/src/web_access.cpp
  hal/outputs/src/web_recordings.cpp hal/outputs/src/web_codec.cpp)

t0=$(date +%s)
# Each job: "SRC OBJ [-DRENAME...]"; built two at a time (the CI host has 2 cores).
jobs=()
objs=()
for s in "${srcs[@]}"; do
  o=$out/obj/$(echo "$s" | tr / _).o
  jobs+=("$s $o -fsanitize=fuzzer-no-link,address,undefined")
  objs+=("$o")
done
for t in "${all_targets[@]}"; do
  o=$out/obj/fuzz_$t.o
  jobs+=("tests/fuzz/fuzz_$t.cpp $o -fsanitize=fuzzer-no-link,address,undefined -DLLVMFuzzerTestOneInput=fuzz_$t -DLLVMFuzzerInitialize=fuzz_init_$t")
  objs+=("$o")
done
export cxx
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c \
  'src=$0 obj=$1; shift; '"${launcher[*]}"' "$cxx" '"${common[*]}"' "$@" -c "$src" -o "$obj" || exit 255'
bin=$out/fuzz_all
"$cxx" "${common[@]}" -fsanitize=fuzzer,address,undefined tests/fuzz/fuzz_main.cpp "${objs[@]}" \
  -lz -lusb-1.0 -lgpiod -lpthread $(pkg-config --libs libmicrohttpd) -o "$bin"
echo "--- fuzz: built in $(($(date +%s) - t0)) s"

# target -> seed files (the project's own inputs of that kind).
seeds() {
  case $1 in
    model_file) ls "$top"/firmware/model/default/*.gbm ;;
    # The real recordings when this machine has them (read in place, cut to 64 KiB).
    joint_csv) ls "$top"/../shared/data/west-hogan-r2g/*.csv 2>/dev/null | head -3 || true ;;
    board_file) ls "$top"/boards/*.board ;;
    usb_report) ls "$top"/tests/*/data/*.usbr "$top"/sim/*/data/*.usbr 2>/dev/null || true ;;
    *) ;;
  esac
}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
status=0
for t in "${targets[@]}"; do
  corpus=$out/$t/corpus
  mkdir -p "$corpus"
  while read -r f; do [ -n "$f" ] && head -c 65536 "$f" > "$corpus/seed-$(basename "$f")"; done < <(seeds "$t")
  # Small hand-made seeds so every target starts with something of its kind.
  case $t in
    serial_framer)
      # dg5 (sum), dg5 (xor), dg16, a board-made layout: mode byte, chunk byte, then bytes.
      printf '\x00\x07\x80\x10\x20\x30\x40\x50\x80\x80\x70\x55\x80\x01\x02\x03\x04\x05\x80\x80\x8f' > "$corpus/seed-dg5"
      printf '\x04\x03\x80\x10\x20\x30\x40\x50\x80\x80\x40\x80\x01\x02\x03\x04\x05\x80\x80\x87' > "$corpus/seed-dg5-xor"
      printf '\x02\x24<D\x00\x10\x00\x20\x00\x30\x00\x40\x00\x50\x00\x60\x00\x70\x00\x80\x00\x90\x00\xa0\x00\xb0\x00\xc0\x00\xd0\x00\xe0\x00\xf0\x01\x00\x00>' > "$corpus/seed-dg16"
      printf '\x03\x05\x01\xaa\x0a\x00\x07\x01\x02\x03\x04\x05\x01\x09\x01\x09\x00\xaa\x10\x20\x30\x40\x50\x00\x00\x00\x50' > "$corpus/seed-custom" ;;
    joint_csv)
      printf 't,thumb_cmc,thumb_mcp,thumb_ip,index_mcp,index_pip,index_dip,middle_mcp,middle_pip,middle_dip,ring_mcp,ring_pip,ring_dip,little_mcp,little_pip,little_dip,trial,motion\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,1,grip\n0.1,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,1,grip\n' > "$corpus/seed-hand.csv" ;;
    candump) printf '(1700000000.000001) vcan0 301#0011223344556677\n' > "$corpus/seed-line" ;;
    opengloves_line) printf 'A512B300C100D0E4095(AB)1\n' > "$corpus/seed-line"; printf 'Z\n' > "$corpus/seed-z" ;;
    usb_report)
      { printf '# glovebridge usb-reports v1\n'
        printf '1000 %s\n' "$(printf '0%.0s' {1..128})"
        printf '14333 0fff00000000%s\n' "$(printf '1%.0s' {1..116})"; } > "$corpus/seed-reports" ;;
    capture_lines)
      printf '{"event":"start","source":"5DT serial dg5"}\n{"event":"frame","n":0,"t_us":1000,"counts":[100,200,300,400,500]}\n{"event":"lost","t_us":2000}\n{"event":"frame","n":1,"t_us":14333,"counts":[110,210,310,410,510]}\n{"event":"end","reason":"count","frames":2,"malformed":0,"resyncs":0,"losses":1}\n' > "$corpus/seed-capture.jsonl" ;;
    http_request)
      printf 'GET / HTTP/1.1\r\nHost: 127.0.0.1:8075\r\n\r\n' > "$corpus/seed-page"
      printf 'GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept: text/event-stream\r\n\r\n' > "$corpus/seed-events"
      printf 'GET /stats?x=1&y=%%41 HTTP/1.1\r\nHost: h\r\n\r\nGET /app.js HTTP/1.1\r\nRange: bytes=0-3\r\n\r\n' > "$corpus/seed-stats"
      printf 'GET /events HTTP/1.1\r\nHost: h\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n' > "$corpus/seed-ws"
      printf '127.0.0.1:8075\nPOST /stats HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n' > "$corpus/seed-listen" ;;
  esac
  echo "--- fuzz $t: running ${secs} s"
  if ! (cd "$out/$t" && GLOVEBRIDGE_FUZZ_TARGET=$t "$bin" -max_total_time="$secs" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$corpus" > "$out/$t/log" 2>&1); then
    echo "FAIL: fuzz $t (see $out/$t/log and $out/$t/crash-*)"
    tail -30 "$out/$t/log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/$t/log" | sed "s/^/  $t /" || true
done
exit $status
