#!/usr/bin/env bash
# Fuzzes every reader (tests/fuzz) with clang's libFuzzer under ASan and UBSan.
#   scripts/fuzz.sh [minutes] [harness...]
# minutes: the whole run's length (default 10), shared evenly between the
# harnesses, two at a time on two cores (FUZZ_JOBS=N for more).
# Seeds: tests/fuzz/seeds, tests/fuzz_regressions, and inputs made from the
# sample maps and OpenArena's packages (scripts/fuzz-seeds.py). Every crash,
# leak or timeout lands in build-fuzz/crashes/<harness>/; copy it (with its
# selector byte, as found) into tests/fuzz_regressions/<harness>/ once fixed,
# where the unit test fuzz_replay_<harness> replays it on every test run.
# The figures (executions, corpus size, crashes) are printed at the end and
# kept in build-fuzz/report.txt.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
minutes="${1:-10}"
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(bsp map text vfs model image hdr pages cache)
jobs="${FUZZ_JOBS:-$(nproc)}"
fuzz="${FUZZ_BUILD_DIR:-$root/build-fuzz}"

"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" >/dev/null
CC=clang-19 CXX=clang++-19 cmake -S "$root" -B "$fuzz" -DQ3L_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >/dev/null
cmake --build "$fuzz" -j"$(nproc)" --target "${harnesses[@]/#/fuzz_}"

seeds="$fuzz/seeds"
if [ ! -d "$seeds" ]; then
    "$root/scripts/fuzz-seeds.py" "$seeds" --q3map2 "${BUILD_DIR:-$root/build}/bin/q3map2" \
        --openarena /usr/share/games/openarena --per-kind 12
fi
seconds=$(( minutes * 60 * jobs / ${#harnesses[@]} ))
[ "$seconds" -ge 10 ] || seconds=10
echo "fuzzing ${harnesses[*]}: $seconds s each, $jobs at a time"

run_one() {
    h="$1"
    corpus="$fuzz/corpus/$h"
    mkdir -p "$corpus" "$fuzz/crashes/$h"
    for d in "$root/tests/fuzz/seeds/$h" "$root/tests/fuzz_regressions/$h" "$seeds/$h"; do
        [ -d "$d" ] && cp -n "$d"/* "$corpus/" 2>/dev/null || true
    done
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
        ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer || true)" \
        "$fuzz/fuzz/fuzz_$h" "$corpus" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2560 \
        -max_len=1048576 -print_final_stats=1 -artifact_prefix="$fuzz/crashes/$h/" -close_fd_mask=3 \
        > "$fuzz/log_$h.txt" 2>&1 || true
}
export -f run_one
export fuzz root seeds seconds
printf '%s\n' "${harnesses[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$1"' _ {}

{
    echo "harness  executions  seconds  corpus  findings"
    for h in "${harnesses[@]}"; do
        log="$fuzz/log_$h.txt"
        execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
        rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
        ran=$(( ${rate:-0} > 0 ? ${execs:-0} / ${rate:-1} : 0 ))
        findings=$(find "$fuzz/crashes/$h" -type f | wc -l)
        printf '%-8s %11s %8s %7s %9s\n' "$h" "${execs:-0}" "$ran" "$(ls "$fuzz/corpus/$h" | wc -l)" "$findings"
    done
} | tee "$fuzz/report.txt"
