#!/usr/bin/env bash
# The threaded passes under ThreadSanitizer: three sample maps compiled and lit
# by a q3map2 built with -DQ3L_TSAN=ON, on several threads, with the options
# that use every pool (luxels, vertexes, grid, bounce, radiosity, dirt,
# supersampling, RNM, HDR, light styles). Any data race report fails the run.
#   scripts/tsan-maps.sh <q3map2 built with TSan>
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
game="$work/baseq3"
mkdir -p "$game/maps"
cp -r "$root/maps/scripts" "$root/maps/textures" "$root/maps/models" "$game/"
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1"
run() {
    echo "== q3map2 $*"
    "$bin" -fs_basepath "$work" -fs_game baseq3 "$@" > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; exit 1; }
    grep -E "threads$|^  total|rays traced" "$work/log.txt" || true
}
for map in cornell_box bump_corridor style_room; do
    cp "$root/maps/$map.map" "$game/maps/"
    run -bsp "$game/maps/$map.map"
done
run -light -threads 3 -radiosity -hdr -super 2 "$game/maps/cornell_box.bsp"
run -light -threads 3 -rnm -bounce 2 -dirty -deluxe -samples 2 -hdr "$game/maps/bump_corridor.bsp"
run -light -threads 3 -fast -bounce 1 -filter "$game/maps/cornell_box.bsp"
run -light -threads 3 -bounce 1 -hdr "$game/maps/style_room.bsp"
# A real map's many raw lightmaps and surface lights keep every worker busy
# and stealing (when Debian's OpenArena packages are installed).
oa=/usr/share/games/openarena
if ls "$oa"/baseoa/*.pk3 >/dev/null 2>&1; then
    mkdir -p "$work/baseoa/maps"
    for pak in "$oa"/baseoa/*.pk3; do
        unzip -o -q -j "$pak" maps/oa_minia.bsp -d "$work/baseoa/maps" 2>/dev/null && break
    done
    if [ -f "$work/baseoa/maps/oa_minia.bsp" ]; then
        echo "== q3map2 -light -threads 3 -fast -bounce 1 oa_minia.bsp"
        "$bin" -fs_basepath "$oa" -fs_game baseoa -light -threads 3 -fast -bounce 1 "$work/baseoa/maps/oa_minia.bsp" \
            > "$work/log.txt" 2>&1 || { cat "$work/log.txt"; exit 1; }
        grep -E "threads$|^  total|rays traced" "$work/log.txt" || true
    fi
fi
echo "tsan-maps: no data race reported"
