#!/usr/bin/env bash
# README command 1: installs dependencies, builds, compiles the sample map
# maps/sun_courtyard.map with this project's BSP stage, lights it with -hdr,
# draws it with -preview and prints where the outputs are. `scripts/demo.sh <sample>` picks another
# map of maps/ (point_room, cornell_box, ...); `scripts/demo.sh oa_dm1`
# relights that OpenArena map from the Debian packages instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
work="${DEMO_DIR:-$root/build/demo}"
map="${1:-sun_courtyard}"

if [ -f "$root/maps/$map.map" ]; then
    # A game directory holding the sample's shaders, textures and models.
    game="$work/baseq3"
    mkdir -p "$game/maps"
    cp -r "$root/maps/scripts" "$root/maps/textures" "$root/maps/models" "$game/"
    cp "$root/maps/$map.map" "$game/maps/"
    # A sample that uses OpenArena's models finds them in the Debian packages.
    gameopts=()
    points="$root/maps/$map.points"
    if [ -f "$points" ] && grep -q '^game openarena' "$points"; then
        gameopts=(-fs_basepath "$work" -fs_basepath /usr/share/games/openarena -fs_game baseoa)
    fi
    echo "== q3map2 -bsp maps/$map.map"
    "$bin" "${gameopts[@]}" -bsp "$game/maps/$map.map"
    echo "== q3map2 -light -hdr"
    "$bin" "${gameopts[@]}" -threads "$(nproc)" -light -hdr -patchshadows -super 2 "$game/maps/$map.bsp"
    maps="$game/maps"
    # The picture from the camera the map's picture check uses.
    camera=()
    if [ -f "$points" ]; then read -r -a camera <<< "$(grep -m1 '^camera ' "$points" | cut -d' ' -f2-)"; fi
    echo "== q3map2 -preview"
    "$bin" "${gameopts[@]}" -preview ${camera[0]+-camera "${camera[@]}"} "$game/maps/$map.bsp" "$work/$map.png"
else
    base=/usr/share/games/openarena
    game="$work/baseoa"
    mkdir -p "$game/maps"
    unzip -o -q -j "$base/baseoa/pak1-maps.pk3" "maps/$map.bsp" -d "$game/maps"
    echo "== q3map2 -info"
    "$bin" -game quake3 -fs_basepath "$base" -fs_game baseoa -info "$game/maps/$map.bsp" > "$work/info.txt"
    head -25 "$work/info.txt"
    echo "... (full report in $work/info.txt)"
    echo "== q3map2 -light -hdr"
    "$bin" -game quake3 -fs_basepath "$base" -fs_game baseoa -threads "$(nproc)" -light -fast -patchshadows -hdr \
        "$game/maps/$map.bsp"
    maps="$game/maps"
    echo "== q3map2 -preview"
    "$bin" -game quake3 -fs_basepath "$base" -fs_game baseoa -preview "$game/maps/$map.bsp" "$work/$map.png"
fi
echo "== outputs"
echo "BSP (lit, loads in ioquake3): $maps/$map.bsp"
[ -f "$maps/$map.srf" ] && echo "surface extras:               $maps/$map.srf"
echo "HDR sidecars:                 $maps/$map/ (OpenEXR pages, RGBE32 set, float vertex light and grid, ambient cubes,"
echo "                              ioquake3 opengl2's .hdr/.raw files; docs/formats.md)"
echo "preview picture:              $work/$map.png (docs/preview.md)"
ls -l "$maps" "$maps/$map"
