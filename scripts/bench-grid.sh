#!/usr/bin/env bash
# The light grid stage's time (the run summary's "light grid" line) of two
# q3map2 binaries on OpenArena maps, interleaved rounds, 2 threads, with each
# map's recorded options (else -fast; OPTS replaces them) plus EXTRA. Prints a markdown table
# with each round's seconds, the medians and their ratio (B / A).
#   A=old/q3map2 B=build/bin/q3map2 ROUNDS=3 EXTRA="-hdr" scripts/bench-grid.sh oa_ctf2 oa_thor
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
a="${A:?set A to the reference q3map2 binary}"
b="${B:-${BUILD_DIR:-$root/build}/bin/q3map2}"
rounds="${ROUNDS:-3}"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/baseoa/maps" "$work/orig"
gridtime() { sed -n 's/^  light grid  *\([0-9.]*\) s$/\1/p' "$1"; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
echo "| map | options | A s | B s | A median | B median | B / A |"
echo "| --- | --- | --- | --- | ---: | ---: | ---: |"
for m in "$@"; do
    for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/$m.bsp" -d "$work/orig" 2>/dev/null || true; done
    recorded=$( (strings "$work/orig/$m.bsp" | grep -o '"_q3map2_cmdline" "[^"]*"' || true) | head -1 |
               sed -E 's/.*-light //; s/;.*//; s/"$//; s/(^| )-dirt( |$)/ /g')
    [[ -z "$recorded" || "$recorded" == *_q3map2_cmdline* ]] && recorded="-fast"
    [[ -n "${OPTS:-}" ]] && recorded="$OPTS"
    opts="$recorded ${EXTRA:-}"
    ta="" tb=""
    for ((r = 0; r < rounds; ++r)); do
        for which in a b; do
            bin=$a; [[ $which == b ]] && bin=$b
            cp "$work/orig/$m.bsp" "$work/baseoa/maps/$m.bsp"
            # shellcheck disable=SC2086
            "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts "$work/baseoa/maps/$m.bsp" > "$work/log" 2>&1
            t=$(gridtime "$work/log")
            if [[ $which == a ]]; then ta="$ta $t"; else tb="$tb $t"; fi
        done
    done
    ma=$(echo "$ta" | median) mb=$(echo "$tb" | median)
    echo "| $m | \`$opts\` |$ta |$tb | $ma | $mb | $(awk -v x="$ma" -v y="$mb" 'BEGIN {printf "%.2f", y / x}') |"
done
