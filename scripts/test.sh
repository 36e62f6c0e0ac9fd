#!/usr/bin/env bash
# The test command from the README: installs what is needed, builds the plain and
# the sanitizer builds, runs every test in both, then every extra stage in
# scripts/ci.d/ (real-kernel tests, cross builds, packages), in name order.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
jobs=$(nproc)
"$top/scripts/install-deps.sh"

# ccache (scripts/deps/base.txt): paths below the tree hashed relative to it, so a
# later run in a fresh clone on the same machine reuses every unchanged object;
# a cold run on a new machine pays nothing more than the compiles.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$top CCACHE_NOHASHDIR=true
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

for preset in sim-release sim-asan; do
  echo "=== build $preset"
  cmake --preset "$preset" "${launcher[@]}" >/dev/null
  started=$SECONDS
  cmake --build --preset "$preset" -j "$jobs"
  echo "=== build $preset took $((SECONDS - started)) s"
  echo "=== test $preset"
  started=$SECONDS
  ctest --preset "$preset" -j "$jobs"
  echo "=== test $preset took $((SECONDS - started)) s"
done

shopt -s nullglob
for stage in "$top"/scripts/ci.d/*.sh; do
  echo "=== stage $(basename "$stage")"
  started=$SECONDS
  bash "$stage"
  echo "=== stage $(basename "$stage") took $((SECONDS - started)) s"
done
echo "=== all tests passed"
