#!/usr/bin/env bash
# Light styles beside upstream q3map2 on the style_room sample map: both
# tools light the same BSP (compiled by this project's -bsp), then for each
# named luxel of maps/style_room.points the static and each styled
# lightmap's value as the engine draws them (build/bin/style_probe reads the
# generated shader stages), and the two generated shader scripts' stages.
#   UPSTREAM=/path/q3map2 scripts/styles-side-by-side.sh [light options]
# SHOTS=dir also renders both in ioquake3 (../shared/engine/shot.sh), with
# the styles held steady (_style<N>rgbGen identity) so frames compare.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
up="${UPSTREAM:?set UPSTREAM to an upstream q3map2 binary}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
steady() { sed 's/"_style2rgbGen" "wave square 0 1 0 0.5"/"_style1rgbGen" "identity"\n"_style2rgbGen" "identity"/'; }
for tool in ours up; do
    g="$work/$tool/baseq3"
    mkdir -p "$g/maps"
    cp -r "$root/maps/scripts" "$root/maps/textures" "$g/"
    if [ -n "${SHOTS:-}" ]; then steady < "$root/maps/style_room.map" > "$g/maps/style_room.map"
    else cp "$root/maps/style_room.map" "$g/maps/"; fi
    "$build/bin/q3map2" -bsp "$g/maps/style_room.map" > /dev/null
    if [ "$tool" = ours ]; then "$build/bin/q3map2" -light "$@" "$g/maps/style_room.bsp" > "$work/$tool.log"
    else (cd "$work/$tool" && "$up" -fs_basepath "$work/$tool" -game quake3 -light "$@" "$g/maps/style_room.bsp" > "$work/$tool.log"); fi
done
paste <("$build/bin/style_probe" "$work/ours/baseq3/maps/style_room.bsp" "$work/ours/baseq3/scripts/q3map2_style_room.shader" \
            "$work/ours/baseq3" "$root/maps/style_room.points" | sed 's/^/this_stage: /') \
      <("$build/bin/style_probe" "$work/up/baseq3/maps/style_room.bsp" "$work/up/baseq3/scripts/q3map2_style_room.shader" \
            "$work/up/baseq3" "$root/maps/style_room.points" | sed 's/^[^ ]*/upstream:/') | column -t
echo "stages (tcMod offsets follow each tool's page packing):"
for tool in ours up; do
    printf '%-10s' "$tool"; grep -E "^\s*(map|rgbGen|blendFunc|tcGen|depthFunc|alphaGen)" "$work/$tool/baseq3/scripts/q3map2_style_room.shader" | tr -s '\t ' ' ' | tr '\n' '|'; echo
done
if [ -n "${SHOTS:-}" ]; then
    mkdir -p "$SHOTS"
    for tool in ours up; do
        x="$work/extra_$tool"; mkdir -p "$x/scripts" "$x/textures" "$x/maps"
        cp "$work/$tool/baseq3/scripts/q3map2_style_room.shader" "$x/scripts/"
        cp -r "$root/maps/textures/samples" "$x/textures/"
        cp -r "$work/$tool/baseq3/maps/style_room" "$x/maps/"
        SHOT_EXTRA_DIR="$x" SHOT_SIZE=640x360 "$root/../shared/engine/shot.sh" "$work/$tool/baseq3/maps/style_room.bsp" \
            style_room -240 -200 180 30 25 "$SHOTS/$tool.png" > /dev/null
    done
    /usr/bin/python3 "$root/../shared/engine/imgstats.py" "$SHOTS/ours.png" "$SHOTS/up.png" | grep -A6 "diff:"
fi
