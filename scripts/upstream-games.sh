#!/bin/bash
# This build's light beside upstream q3map2's, game by game, on the sample
# maps compiled by upstream's own BSP stage: for each game and map, upstream
# -game G -bsp -meta, then upstream's -light and this build's -light with the
# same options on copies of that one BSP, and the named luxels of
# maps/<map>.points read from both outputs the same way (tools/bench/luxel_probe).
#
#   scripts/upstream-games.sh /path/to/upstream/q3map2 [game ...]
#
# Environment: MAPS (sample maps, default below), OPTS (light options,
# default -fast), BUILD_DIR (default build), RECORD (a folder to write the
# unlit upstream BSPs and upstream's named luxels to, as
# tests/data/upstream-games holds them for game_upstream_test).
# Prints per point: game map point upstream ours ratio; per map the whole
# lightmaps compared (tools/bench/lightmap_compare); per game the worst ratio
# over points above 8 (the byte scale's mean of R, G, B).
set -euo pipefail
UP=${1:?usage: upstream-games.sh UPSTREAM_Q3MAP2 [game ...]}
shift
GAMES=${*:-quake3 quakelive xonotic tenebrae et ja qfusion}
MAPS=${MAPS:-point_room spot_wall surface_light_room sun_courtyard patch_arch bright_room}
OPTS=${OPTS:--fast}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD_DIR:-build}
OURS=$ROOT/$BUILD/bin/q3map2
PROBE=$ROOT/$BUILD/bin/luxel_probe
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

folder_of() {
  case $1 in
    quake3|quakelive) echo baseq3 ;;
    xonotic|nexuiz) echo data ;;
    et) echo etmain ;;
    wolf) echo main ;;
    *) echo base ;;
  esac
}
shaders_of() { case $1 in ja|jk2|sof2) echo shaders ;; *) echo scripts ;; esac; }
page_of() { case $1 in tenebrae|qfusion) echo 512 ;; *) echo 128 ;; esac; }

for game in $GAMES; do
  dir=$WORK/$game
  base=$dir/$(folder_of "$game")
  mkdir -p "$base/maps"
  cp -r "$ROOT/maps/scripts" "$base/$(shaders_of "$game")"
  cp -r "$ROOT/maps/textures" "$ROOT/maps/models" "$base/"
  worst=1
  for map in $MAPS; do
    cp "$ROOT/maps/$map.map" "$base/maps/"
    "$UP" -game "$game" -fs_basepath "$dir" -bsp -meta "$base/maps/$map.map" > "$dir/$map.bsp.log" 2>&1
    cp "$base/maps/$map.bsp" "$dir/$map.unlit.bsp"
    # shellcheck disable=SC2086
    "$UP" -game "$game" -fs_basepath "$dir" -threads 2 -light $OPTS "$base/maps/$map.bsp" > "$dir/$map.up.log" 2>&1
    cp "$base/maps/$map.bsp" "$dir/$map.up.bsp"
    cp "$dir/$map.unlit.bsp" "$base/maps/$map.bsp"
    # shellcheck disable=SC2086
    "$OURS" -game "$game" -fs_basepath "$dir" -threads 2 -light $OPTS "$base/maps/$map.bsp" > "$dir/$map.ours.log" 2>&1
    cp "$base/maps/$map.bsp" "$dir/$map.ours.bsp"
    page=$(page_of "$game")
    "$PROBE" "$dir/$map.up.bsp" "$ROOT/maps/$map.points" -page "$page" > "$dir/$map.up.txt"
    "$PROBE" "$dir/$map.ours.bsp" "$ROOT/maps/$map.points" -page "$page" > "$dir/$map.ours.txt"
    if [ -n "${RECORD:-}" ]; then
      mkdir -p "$RECORD/$game"
      cp "$dir/$map.unlit.bsp" "$RECORD/$game/$map.bsp"
      { echo "# upstream q3map2 -game $game -light $OPTS, named luxels of maps/$map.points (luxel_probe)"
        cat "$dir/$map.up.txt"; } > "$RECORD/$game/$map.upstream"
    fi
    echo "$game $map lightmaps: $("$ROOT/$BUILD/bin/lightmap_compare" "$dir/$map.up.bsp" "$dir/$map.ours.bsp" -page "$page" 2>&1 | head -1)"
    while read -r name up && read -r _ ours <&3; do
      if [ "$up" = - ] || [ "$ours" = - ]; then
        printf '%-10s %-20s %-18s %8s %8s\n' "$game" "$map" "$name" "$up" "$ours"
        continue
      fi
      ratio=$(awk -v a="$up" -v b="$ours" 'BEGIN { if (a > 0) printf "%.3f", b / a; else print "-" }')
      printf '%-10s %-20s %-18s %8s %8s %7s\n' "$game" "$map" "$name" "$up" "$ours" "$ratio"
      worst=$(awk -v w="$worst" -v a="$up" -v b="$ours" 'BEGIN {
        if (a > 8) { d = b / a; if (d < 1) d = 1 / d; if (d > w) w = d } print w }')
    done < "$dir/$map.up.txt" 3< "$dir/$map.ours.txt"
  done
  echo "== $game: worst ratio (points above 8) $worst"
done
