#!/usr/bin/env bash
# README command 2: installs dependencies, builds, and runs every test:
# the fast `unit` group and the labelled slow `corpus` group (real OpenArena
# maps). Run one group by hand with `ctest -L unit` or `ctest -L corpus`.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
