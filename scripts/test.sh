#!/usr/bin/env bash
# README command 2: installs dependencies, builds, and runs every test:
# the fast `unit` group and the labelled slow `corpus` group (real OpenArena
# maps), then the BSP fuzz tests again under AddressSanitizer and UBSan.
# Run one group by hand with `ctest -L unit` or `ctest -L corpus`.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"

# Sanitizer build of the reader and its fuzz tests only (a minute of build).
asan="${ASAN_BUILD_DIR:-$root/build-asan}"
cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQ3L_SANITIZE=ON >/dev/null
cmake --build "$asan" -j"$(nproc)" --target bsp_fuzz_test bsp_file_test
(cd "$asan/tests" && ASAN_OPTIONS=detect_leaks=1 ./bsp_file_test && ASAN_OPTIONS=detect_leaks=1 ./bsp_fuzz_test)

cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
