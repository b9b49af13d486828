#!/usr/bin/env bash
# README command 1: installs dependencies, builds, and runs the light stage
# on a sample map (an OpenArena map from the Debian packages), printing where
# the outputs are.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
work="${DEMO_DIR:-$root/build/demo}"
mkdir -p "$work/baseoa/maps"
map=oa_dm1
unzip -o -q -j "$base/baseoa/pak1-maps.pk3" "maps/$map.bsp" -d "$work/baseoa/maps"
echo "== q3map2 -info"
"$bin" -game quake3 -fs_basepath "$base" -fs_game baseoa -info "$work/baseoa/maps/$map.bsp" > "$work/info.txt"
head -25 "$work/info.txt"
echo "... (full report in $work/info.txt)"
echo "== q3map2 -light"
"$bin" -game quake3 -fs_basepath "$base" -fs_game baseoa -threads "$(nproc)" -light -fast -patchshadows -hdr \
    "$work/baseoa/maps/$map.bsp"
echo "== outputs"
echo "relit BSP:    $work/baseoa/maps/$map.bsp"
echo "HDR sidecars: $work/baseoa/maps/$map/ (OpenEXR pages, RGBE32 set, float vertex light and grid; docs/formats.md)"
ls -l "$work/baseoa/maps" "$work/baseoa/maps/$map"
