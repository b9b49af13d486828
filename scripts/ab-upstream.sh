#!/usr/bin/env bash
# Relights shipped OpenArena maps with upstream q3map2 and with this light
# stage, the same light options for both, and prints per map how close this
# stage's lightmaps are to upstream's (Pearson / within 25% / median ratio at
# every lightmapped vertex, build/bin/lightmap_compare upstream.bsp ours.bsp)
# and how close each is to the shipped lightmaps. A tool for finding where
# the two light stages follow different rules: a map far from upstream has
# one. Upstream needs the BSP's entities as a .map and q3map2's .srf beside
# the BSP (written here with build/bin/srf_for_bsp), and a shader list that
# names every script (UPSTREAM_BASE, a base path whose baseoa/scripts holds
# that shaderlist.txt); this stage is run with -shaderorder alphabetical,
# which reads the scripts the same way.
#   UPSTREAM=/path/q3map2 UPSTREAM_BASE=/path scripts/ab-upstream.sh "-fast" map [map...]
#   KEEP=dir keeps the relit BSPs (dir/map.up.bsp, dir/map.ours.bsp).
#   SRF_BOTH=1 gives this stage the same .srf (as a BSP stage's output
#   folder would), so options the .srf overrides (-samplesize) compare alike.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
up="${UPSTREAM:?set UPSTREAM to an upstream q3map2 binary}"
upbase="${UPSTREAM_BASE:?set UPSTREAM_BASE to a base path with baseoa/scripts/shaderlist.txt naming every script}"
base=/usr/share/games/openarena
opts="$1"; shift
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/orig" "$work/up/baseoa/maps" "$work/ours/baseoa/maps"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/*.bsp" -d "$work/orig" 2>/dev/null; done
entities() { /usr/bin/python3 "$root/scripts/bsp-entities.py" "$1"; }
printf "| map | upstream s | s | this vs upstream | upstream vs shipped | this vs shipped |\n| --- | ---: | ---: | --- | --- | --- |\n"
for m in "$@"; do
    f="$work/orig/$m.bsp"
    [[ -f "$f" ]] || { echo "$m: not in the packages"; continue; }
    u="$work/up/baseoa/maps/$m.bsp"; o="$work/ours/baseoa/maps/$m.bsp"
    cp "$f" "$u"; cp "$f" "$o"
    entities "$f" > "${u%.bsp}.map"
    "$build/bin/srf_for_bsp" -fs_basepath "$base" -fs_game baseoa "$u" > /dev/null 2>&1
    if [[ -n "${SRF_BOTH:-}" ]]; then cp "${u%.bsp}.srf" "${o%.bsp}.srf"; fi
    s0=$(date +%s%N)
    # shellcheck disable=SC2086
    "$up" -fs_basepath "$upbase" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts "$u" > "$work/up.log" 2>&1
    s1=$(date +%s%N)
    # shellcheck disable=SC2086
    "$build/bin/q3map2" -shaderorder alphabetical -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts "$o" \
        > "$work/ours.log" 2>&1
    s2=$(date +%s%N)
    agree() { "$build/bin/lightmap_compare" "$1" "$2" 2>/dev/null | awk '/pearson/ {
        for (i = 1; i <= NF; ++i) { if ($i == "pearson") p = $(i+1); if ($i == "within25%") w = $(i+1); if ($i == "median_ratio") r = $(i+1) }
        sub("%", "", w); printf "%.3f/%.3f/%.3f", p, w / 100, r }'; }
    printf "| %s | %.1f | %.1f | %s | %s | %s |\n" "$m" "$(echo "($s1 - $s0) / 1000000000" | bc -l)" \
        "$(echo "($s2 - $s1) / 1000000000" | bc -l)" "$(agree "$u" "$o")" "$(agree "$f" "$u")" "$(agree "$f" "$o")"
    if [[ -n "${KEEP:-}" ]]; then
        mkdir -p "$KEEP"; cp "$u" "$KEEP/$m.up.bsp"; cp "$o" "$KEEP/$m.ours.bsp"
        cp "$work/up.log" "$KEEP/$m.up.log"; cp "$work/ours.log" "$KEEP/$m.ours.log"
    fi
done
