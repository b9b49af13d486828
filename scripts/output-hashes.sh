#!/usr/bin/env bash
# Prints a SHA-256 per output file of a fixed set of light runs: every sample
# map compiled by this project's -bsp and lit with three option sets (the
# -hdr sidecars included) and drawn by -preview, and five OpenArena maps
# relit with q3map2's common option sets and with bounced light. Two builds that print the same lines wrote the same bytes; a
# refactoring that must not change output is checked by diffing the listing
# before and after:
#   scripts/output-hashes.sh > before.txt; (change, rebuild); scripts/output-hashes.sh | diff before.txt -
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

game="$work/samples/baseq3"
mkdir -p "$game/maps"
cp -r "$root/maps/scripts" "$root/maps/textures" "$root/maps/models" "$game/"
sets=("-fast" "-super 2 -samples 2 -patchshadows -hdr" "-fast -dirty -deluxe -filter -hdr"
      "-fast -bounce 2 -rnm -hdr" "-fast -radiosity -floodlight -shade")
for m in "$root"/maps/*.map; do
    name=$(basename "$m" .map)
    for i in "${!sets[@]}"; do
        cp "$m" "$game/maps/"
        "$bin" -bsp "$game/maps/$name.map" > /dev/null 2>&1 || echo "$name: -bsp failed"
        # shellcheck disable=SC2086
        "$bin" -threads 2 -light ${sets[$i]} "$game/maps/$name.bsp" > /dev/null 2>&1 || echo "$name: -light failed"
        if [[ $i -eq 1 ]]; then
            "$bin" -fs_basepath "$work/samples" -preview -size 160x120 "$game/maps/$name.bsp" \
                "$game/maps/$name/preview.png" > /dev/null 2>&1 || echo "$name: -preview failed"
        fi
        for f in "$game/maps/$name.bsp" "$game/maps/$name"/*; do
            [[ -f "$f" ]] && echo "$(sha256sum < "$f" | cut -c1-16)  sample $name [${sets[$i]}] ${f#"$game/maps/"}"
        done
        rm -rf "$game/maps/$name" "$game/maps/$name.bsp"
    done
done

if [[ -d "$base/baseoa" ]]; then
    mkdir -p "$work/oa/baseoa/maps"
    for spec in "oa_ctf2|-dark -fast -filter -patchshadows -dirty -samples 3 -gamma 1" \
                "oa_minia|-fast -filter -patchshadows -samples 3" \
                "aggressor|-fast -patchshadows" "q3dm6ish|-fast -patchshadows -hdr" \
                "oa_thor|-fast -bounce 2 -deluxe -hdr"; do
        name="${spec%%|*}"; opts="${spec#*|}"
        for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/$name.bsp" -d "$work/oa/baseoa/maps" 2>/dev/null; done
        # shellcheck disable=SC2086
        "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts "$work/oa/baseoa/maps/$name.bsp" \
            > /dev/null 2>&1 || echo "$name: -light failed"
        for f in "$work/oa/baseoa/maps/$name.bsp" "$work/oa/baseoa/maps/$name"/*; do
            [[ -f "$f" ]] && echo "$(sha256sum < "$f" | cut -c1-16)  corpus $name [$opts] ${f#"$work/oa/baseoa/maps/"}"
        done
    done
fi
