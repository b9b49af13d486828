#!/usr/bin/env bash
# Many-lights benchmark (not a test): wall time and peak memory of
# `q3map2 -light` on the maps and option sets where the light grid's many
# area lights decide the run time, next to upstream q3map2's times measured
# side by side on this kind of machine (2 threads), with the ratio, and the
# same run with -nolighttree (every light exhaustively) for comparison.
# Prints a markdown table.
#   scripts/bench-many-lights.sh [--no-exhaustive]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
exhaustive=1
[[ "${1:-}" == "--no-exhaustive" ]] && exhaustive=0
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/baseoa/maps"
# map | options | upstream seconds
rows=(
    "oa_ctf2|-fast|7.1"
    "oa_ctf2|-fast -samples 2 -patchshadows|7.8"
    "oa_ctf2|-fast -filter -patchshadows -dirty -samples 3|9.6"
    "oa_thor|-fast|78"
    "oa_minia|-fast|4.9"
    "oa_minia|-fast -samples 2 -patchshadows|5.3"
    "oa_minia|-fast -filter -patchshadows -dirty -samples 3|20.3"
    "oa_minia|-samples 2 -patchshadows|109"
    # Without -fast (q3map2's default): luxels take cuts too; no upstream figure.
    "oa_ctf2||-"
    "oa_thor||-"
)
run() {  # map, options -> "wall KB"
    cp "$work/orig/$1.bsp" "$work/baseoa/maps/$1.bsp"
    # shellcheck disable=SC2086
    /usr/bin/time -f "%e %M" -o "$work/time" "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $2 \
        "$work/baseoa/maps/$1.bsp" > "$work/log" 2>&1
    cat "$work/time"
}
echo "| map | options | upstream s | s | ratio | peak MB | -nolighttree s | -nolighttree MB |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"
for row in "${rows[@]}"; do
    IFS='|' read -r m opts up <<< "$row"
    if [[ ! -f "$work/orig/$m.bsp" ]]; then
        for pk3 in pak1-maps.pk3 pak6-patch085.pk3 pak6-patch088.pk3; do
            unzip -o -q -j "$base/baseoa/$pk3" "maps/$m.bsp" -d "$work/orig" 2>/dev/null || true
        done
    fi
    read -r wall kb <<< "$(run "$m" "$opts")"
    ratio="-"
    [[ "$up" != "-" ]] && ratio=$(echo "scale=2; $wall / $up" | bc)
    ex="-"; exmb="-"
    if [[ $exhaustive -eq 1 ]]; then
        read -r exw exkb <<< "$(run "$m" "$opts -nolighttree")"
        ex=$exw; exmb=$((exkb / 1024))
    fi
    echo "| $m | \`${opts:-(none)}\` | $up | $wall | $ratio | $((kb / 1024)) | $ex | $exmb |"
done
