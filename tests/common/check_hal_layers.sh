#!/usr/bin/env bash
# The HAL is drivers only: its sources include the core, the file helpers and
# the HAL itself, never a layer above (the model, the calibration workflow, the
# bridge, the tools), and its CMake files link none of them. The layers above
# depend on the HAL, so one include upward would make a cycle.
#   check_hal_layers.sh HAL_DIR      check a tree (exit 1 naming FILE:LINE)
#   check_hal_layers.sh --self-test  prove the check refuses an upward include
set -euo pipefail
if [ "${1:-}" = --self-test ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/inputs/src"
  printf '#include "glovebridge/hal/board.hpp"\n' >"$tmp/inputs/src/ok.cpp"
  "$0" "$tmp" >/dev/null || { echo "self-test: a clean tree was refused"; exit 1; }
  printf '// a driver\n#include "glovebridge/model/model_spec.hpp"\n' >"$tmp/inputs/src/up.cpp"
  if out=$("$0" "$tmp"); then echo "self-test: an upward include was accepted"; exit 1; fi
  grep -qF "$tmp/inputs/src/up.cpp:2: includes glovebridge/model/model_spec.hpp" <<<"$out" ||
    { echo "self-test: the refusal does not name FILE:LINE: $out"; exit 1; }
  rm "$tmp/inputs/src/up.cpp"
  printf 'target_link_libraries(x PRIVATE glovebridge_model)\n' >"$tmp/inputs/CMakeLists.txt"
  if "$0" "$tmp" >/dev/null; then echo "self-test: an upward link was accepted"; exit 1; fi
  echo "self-test: upward includes and links are refused"
  exit 0
fi
hal=$1
fail=0
while IFS= read -r hit; do
  place=${hit%:*}
  header=$(sed -E 's/.*#\s*include\s*[<"]([^>"]+)[>"].*/\1/' <<<"${hit##*:}")
  echo "$place: includes $header; the HAL may include glovebridge/{core,files,hal} only"
  fail=1
done < <(grep -rnE '^\s*#\s*include\s*[<"]glovebridge/' "$hal" --include='*.hpp' --include='*.cpp' |
  grep -vE '#\s*include\s*[<"]glovebridge/(core|files|hal)/' || true)
while IFS= read -r hit; do
  echo "$hit: the HAL links or names a layer above it"
  fail=1
done < <(grep -rnE 'glovebridge_(model|calibration|bridge|reference|fitting|evaluation|sim)|firmware/(model|calibration|bridge|reference)' \
  "$hal" --include='CMakeLists.txt' --include='*.cmake' | grep -vE '^[^:]+:[0-9]+:\s*#' || true)
[ $fail -eq 0 ] && echo "the HAL includes and links nothing above it"
exit $fail
