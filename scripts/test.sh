#!/usr/bin/env bash
# README command 2: installs dependencies, builds, and runs every test:
#  - build/: the fast `unit` group, the labelled slow `corpus` group (real
#    OpenArena maps), `lint` and `pictures`;
#  - build-asan/: the whole unit group again under AddressSanitizer and
#    UBSan (clang; label `sanitize`), fuzz regressions included;
#  - build-tsan/: the threaded passes on two sample maps under
#    ThreadSanitizer (label `tsan`).
# Run one group by hand with `ctest -L unit` (or corpus, lint, pictures) in
# build/, `ctest -L sanitize` in build-asan/, `ctest -L tsan` in build-tsan/.
# Extra arguments go to the first ctest. SANITIZERS=0 skips the last two.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
jobs="$(nproc)"

(cd "$build" && ctest --output-on-failure -j"$jobs" "$@")
[ "${SANITIZERS:-1}" = 1 ] || exit 0

# Sanitizer builds with clang: it compiles instrumented code several times
# faster than g++ does; -O1 and line tables keep stacks readable.
sanitizer_build() {
    local dir="$1"
    shift
    CC=clang-19 CXX=clang++-19 cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
        -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" "$@" >/dev/null
}
# Readable stacks where an llvm-symbolizer is installed.
symbolizer="$(command -v llvm-symbolizer || true)"

asan="${ASAN_BUILD_DIR:-$root/build-asan}"
sanitizer_build "$asan" -DQ3L_SANITIZE=ON
cmake --build "$asan" -j"$jobs"
(cd "$asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ASAN_SYMBOLIZER_PATH="$symbolizer" \
    ctest --output-on-failure -j"$jobs" -L sanitize)

tsan="${TSAN_BUILD_DIR:-$root/build-tsan}"
sanitizer_build "$tsan" -DQ3L_TSAN=ON
cmake --build "$tsan" -j"$jobs" --target q3map2
(cd "$tsan" && TSAN_SYMBOLIZER_PATH="$symbolizer" ctest --output-on-failure -L tsan)
