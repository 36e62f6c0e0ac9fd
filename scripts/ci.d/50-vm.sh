#!/usr/bin/env bash
# CI stage: real-kernel integration tests (vcan, USB gadget via dummy_hcd, gpio-sim)
# in Debian 12's kernel under qemu, against the sim-release build. See tests/vm/README.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
exec tests/vm/run.sh --build build/sim-release --cache build/vm --timeout 400
