#!/usr/bin/env bash
# Lists every function of the q3map2 stages (tools/quake3/q3map2) longer than
# a limit (default 80 lines, comments included), with clang-tidy's
# readability-function-size check over the build's compile commands; exits 1
# when there is one. ctest runs it (label "lint").
#   scripts/function-sizes.sh [build-dir] [limit]
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-${BUILD_DIR:-$root/build}}"
limit="${2:-80}"
if ! command -v run-clang-tidy > /dev/null; then
    echo "function-sizes: run-clang-tidy not found (Debian package clang-tidy)"
    exit 77
fi
out="$(run-clang-tidy -p "$build" -j"$(nproc)" -quiet -header-filter="$root/tools/quake3/q3map2/.*" \
        -checks='-*,readability-function-size' \
        -config="{CheckOptions: [{key: readability-function-size.LineThreshold, value: $limit}]}" \
        "$root/tools/quake3/q3map2/" 2>&1 | sed 's/\x1b\[[0-9;]*m//g')"
# "file:line:col: warning: function 'name' exceeds ..." then "...: note: N lines including ..."
long="$(grep -A3 'readability-function-size' <<< "$out" | grep -E 'warning: function|lines including' | paste - - |
        sed -E "s|$root/||; s|^([^:]+:[0-9]+):[0-9]+: warning: function '([^']+)'.*note: ([0-9]+) lines.*|\\1 \\2: \\3 lines|" |
        sort -u)"
if [[ -n "$long" ]]; then
    echo "functions over $limit lines:"
    echo "$long"
    exit 1
fi
echo "function-sizes: no function of the stages is over $limit lines"
