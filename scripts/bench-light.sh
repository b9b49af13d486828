#!/usr/bin/env bash
# Light stage benchmark (not a test): wall time and peak memory of
# `q3map2 -light` on OpenArena maps for q3map2's common option sets, with
# 1 and 2 threads. Prints a markdown table.
#   scripts/bench-light.sh [maps...]   (default: oa_dm1 oa_ctf2 oa_minia)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
maps=("$@")
[[ ${#maps[@]} -eq 0 ]] && maps=(oa_dm1 oa_ctf2 oa_minia)
sets=("-fast" "-fast -samples 2 -patchshadows" "-fast -filter -patchshadows -dirty -samples 3" "-samples 2 -patchshadows")
mkdir -p "$work/baseoa/maps"
echo "| map | options | threads | wall s | peak MB |"
echo "| --- | --- | ---: | ---: | ---: |"
for m in "${maps[@]}"; do
    for pk3 in pak1-maps.pk3 pak6-patch085.pk3 pak6-patch088.pk3; do
        unzip -o -q -j "$base/baseoa/$pk3" "maps/$m.bsp" -d "$work/orig" 2>/dev/null || true
    done
    for s in "${sets[@]}"; do
        for t in 1 2; do
            cp "$work/orig/$m.bsp" "$work/baseoa/maps/$m.bsp"
            /usr/bin/time -f "%e %M" -o "$work/time" "$bin" -fs_basepath "$base" -fs_game baseoa -threads "$t" \
                -light $s "$work/baseoa/maps/$m.bsp" >/dev/null 2>&1
            read -r wall kb < "$work/time"
            echo "| $m | \`$s\` | $t | $wall | $((kb / 1024)) |"
        done
    done
done
