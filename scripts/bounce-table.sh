#!/usr/bin/env bash
# How much -bounce changes each packaged OpenArena map, for this light stage
# and for upstream q3map2: every map is relit without bounce and with each
# bounce set, and each bounce run is compared with the same tool's run
# without it (build/bin/lightmap_compare: median ratio and Pearson at every
# lightmapped vertex). Prints a markdown table; each map's figures are kept
# (this stage's in CACHE, default build/bounce-table; upstream's, which do
# not change, in UPSTREAM_CACHE, default tests/data/upstream-bounce) so an
# interrupted run goes on where it stopped, and TOOLS=ours (or upstream)
# runs one side only.
#   UPSTREAM=/path/q3map2 UPSTREAM_BASE=/path scripts/bounce-table.sh [map ...]
# UPSTREAM_BASE is a base path whose baseoa/scripts/shaderlist.txt names
# every script (as scripts/ab-upstream.sh needs); upstream gets the .srf and
# the entities as a .map beside the BSP, this stage -shaderorder alphabetical.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
base=/usr/share/games/openarena
cache="${CACHE:-$build/bounce-table}"
upcache="${UPSTREAM_CACHE:-$root/tests/data/upstream-bounce}"
tools="${TOOLS:-ours upstream}"
threads="${THREADS:-2}"
common="-fast -patchshadows"
sets=("-bounce 8" "-bounce 8 -fastbounce -bouncescale 1" "-bounce 8 -bouncescale 3")
mkdir -p "$cache" "$upcache"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/orig" "$work/run/baseoa/maps"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/*.bsp" -d "$work/orig" 2>/dev/null; done
maps=("$@")
if [[ ${#maps[@]} -eq 0 ]]; then
    for f in "$work"/orig/*.bsp; do maps+=("$(basename "$f" .bsp)"); done
fi

entities() { /usr/bin/python3 "$root/scripts/bsp-entities.py" "$1"; }

# light TOOL BSP OPTIONS...: relights BSP in place.
light() {
    local tool="$1" bsp="$2"; shift 2
    if [[ "$tool" == upstream ]]; then
        "${UPSTREAM:?set UPSTREAM to an upstream q3map2 binary}" \
            -fs_basepath "${UPSTREAM_BASE:?set UPSTREAM_BASE}" -fs_basepath "$base" -fs_game baseoa \
            -threads "$threads" -light "$@" "$bsp" > "$work/log" 2>&1
    else
        "$build/bin/q3map2" -shaderorder alphabetical -fs_basepath "$base" -fs_game baseoa -threads "$threads" \
            -light "$@" "$bsp" > "$work/log" 2>&1
    fi
}

# compare A B: "median pearson" of B against A.
compare() {
    "$build/bin/lightmap_compare" "$1" "$2" 2>/dev/null | awk '/pearson/ {
        for (i = 1; i <= NF; ++i) { if ($i == "pearson") p = $(i+1); if ($i == "median_ratio") r = $(i+1) }
        printf "%.3f %.3f", r, p }'
}

# Figures of one map for one tool: a line "median pearson" per bounce set.
measure() {
    local tool="$1" m="$2"
    local out="$cache/$m.$tool"
    [[ "$tool" == upstream ]] && out="$upcache/$m.upstream"
    [[ -s "$out" ]] && return
    local d="$work/run/baseoa/maps" f="$work/orig/$m.bsp"
    cp "$f" "$d/$m.bsp"
    entities "$f" > "$d/$m.map"
    "$build/bin/srf_for_bsp" -fs_basepath "$base" -fs_game baseoa "$d/$m.bsp" > /dev/null 2>&1
    # shellcheck disable=SC2086
    light "$tool" "$d/$m.bsp" $common || { echo "$m: $tool failed without bounce" >&2; return; }
    cp "$d/$m.bsp" "$work/nobounce.bsp"
    : > "$out.tmp"
    for s in "${sets[@]}"; do
        cp "$f" "$d/$m.bsp"
        # shellcheck disable=SC2086
        if light "$tool" "$d/$m.bsp" $common $s; then
            echo "$(compare "$work/nobounce.bsp" "$d/$m.bsp")" >> "$out.tmp"
        else
            echo "fail fail" >> "$out.tmp"
        fi
    done
    mv "$out.tmp" "$out"
}

for m in "${maps[@]}"; do
    [[ -f "$work/orig/$m.bsp" ]] || { echo "$m: not in the packages" >&2; continue; }
    for t in $tools; do measure "$t" "$m"; done
done

# The floors: this stage's median ratio within 5% of upstream's and its
# Pearson within 0.02, per map and set.
printf "| map | set | upstream median | this median | upstream Pearson | this Pearson | floors |\n"
printf "| --- | --- | ---: | ---: | ---: | ---: | --- |\n"
met=0; rows=0
for m in "${maps[@]}"; do
    [[ -s "$cache/$m.ours" && -s "$upcache/$m.upstream" ]] || continue
    for i in 0 1 2; do
        read -r um up < <(sed -n "$((i + 1))p" "$upcache/$m.upstream")
        read -r om op < <(sed -n "$((i + 1))p" "$cache/$m.ours")
        ok=$(awk -v um="$um" -v om="$om" -v up="$up" -v op="$op" 'BEGIN {
            if (um == "fail" || om == "fail") { print "-"; exit }
            dm = (om - um) / um; if (dm < 0) dm = -dm; dp = op - up; if (dp < 0) dp = -dp
            print (dm <= 0.05 && dp <= 0.02) ? "met" : "missed" }')
        rows=$((rows + 1)); [[ "$ok" == met ]] && met=$((met + 1))
        printf "| %s | %s | %s | %s | %s | %s | %s |\n" "$m" "${sets[$i]}" "$um" "$om" "$up" "$op" "$ok"
    done
done
echo
echo "floors met in $met of $rows map and set pairs"
