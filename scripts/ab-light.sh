#!/usr/bin/env bash
# Interleaved A/B timing of two q3map2 binaries on one OpenArena map: runs
# A, B, A, B, ... (N rounds, 2 threads) and prints each one's minimum wall
# time and peak memory, and B/A. Single runs on a shared VM vary by 20% or
# more, so compare builds this way.
#   scripts/ab-light.sh old/q3map2 new/q3map2 oa_minia "-fast -samples 2 -patchshadows" [rounds]
set -euo pipefail
a="$1"; b="$2"; map="$3"; opts="$4"; rounds="${5:-4}"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/baseoa/maps" "$work/orig"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/$map.bsp" -d "$work/orig" 2>/dev/null || true; done
best() { sort -n | head -1; }
ta=(); tb=(); ma=(); mb=()
for ((i = 0; i < rounds; ++i)); do
    for which in a b; do
        bin=$a; [[ $which == b ]] && bin=$b
        cp "$work/orig/$map.bsp" "$work/baseoa/maps/$map.bsp"
        # shellcheck disable=SC2086
        /usr/bin/time -f "%e %M" -o "$work/time" "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts \
            "$work/baseoa/maps/$map.bsp" > /dev/null 2>&1
        read -r wall kb < "$work/time"
        if [[ $which == a ]]; then ta+=("$wall"); ma+=("$kb"); else tb+=("$wall"); mb+=("$kb"); fi
    done
done
wa=$(printf "%s\n" "${ta[@]}" | best); wb=$(printf "%s\n" "${tb[@]}" | best)
ka=$(printf "%s\n" "${ma[@]}" | best); kb=$(printf "%s\n" "${mb[@]}" | best)
printf "%s [%s]: A %.2f s %d MB, B %.2f s %d MB, B/A %.3f\n" "$map" "$opts" "$wa" $((ka / 1024)) "$wb" $((kb / 1024)) \
    "$(echo "$wb / $wa" | bc -l)"
