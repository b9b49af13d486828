#!/usr/bin/env bash
# The corpus report: relights every shipped OpenArena BSP with the given
# light options (default -fast) and prints, per map, wall seconds and the
# agreement with its shipped lightmaps (Pearson / within 25% / median ratio
# at every lightmapped vertex, build/bin/lightmap_compare) next to upstream
# q3map2's figures for -fast (tests/baselines/corpus-upstream-fast.md, made
# with scripts/ab-upstream.sh), then the
# totals and the median Pearson. Common options (e.g. -shaderorder) go before
# the light options after a --.
#   scripts/corpus-agreement.sh [common options --] [light options]
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
cmp="${BUILD_DIR:-$root/build}/bin/lightmap_compare"
table="${UPSTREAM_TABLE:-$root/tests/baselines/corpus-upstream-fast.md}"
base=/usr/share/games/openarena
common=()
if [[ " $* " == *" -- "* ]]; then
    while [[ $# -gt 0 && "$1" != "--" ]]; do common+=("$1"); shift; done
    shift
fi
opts=("$@")
[[ ${#opts[@]} -eq 0 ]] && opts=(-fast)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/all" "$work/baseoa/maps"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/*.bsp" -d "$work/all" 2>/dev/null; done
echo "| map | upstream s | s | upstream vs shipped | this vs shipped |"
echo "| --- | ---: | ---: | --- | --- |"
total=0; utotal=0; pearsons=()
for f in "$work"/all/*.bsp; do
    m=$(basename "$f" .bsp)
    cp "$f" "$work/baseoa/maps/"
    start=$(date +%s%N)
    "$bin" "${common[@]}" -fs_basepath "$base" -fs_game baseoa -threads 2 -light "${opts[@]}" "$work/baseoa/maps/$m.bsp" \
        > "$work/log" 2>&1
    rc=$?
    end=$(date +%s%N)
    s=$(echo "scale=1; ($end - $start) / 1000000000" | bc)
    agree="rc=$rc"
    if [[ $rc -eq 0 ]]; then
        agree=$("$cmp" "$f" "$work/baseoa/maps/$m.bsp" 2>/dev/null |
                awk '/pearson/ {for (i = 1; i <= NF; ++i) {if ($i == "pearson") p = $(i+1); if ($i == "within25%") w = $(i+1); if ($i == "median_ratio") r = $(i+1)}
                                sub("%", "", w); printf "%.3f/%.3f/%.3f", p, w / 100, r}')
        pearsons+=("${agree%%/*}")
    fi
    row=$(grep "^| $m |" "$table" 2>/dev/null | head -1)
    us=$(echo "$row" | awk -F'|' '{gsub(/ /, "", $3); print $3}')
    ua=$(echo "$row" | awk -F'|' '{gsub(/ /, "", $4); print $4}')
    printf "| %s | %s | %s | %s | %s |\n" "$m" "${us:--}" "$s" "${ua:--}" "$agree"
    total=$(echo "$total + $s" | bc)
    [[ -n "$us" ]] && utotal=$(echo "$utotal + $us" | bc)
done
median=$(printf "%s\n" "${pearsons[@]}" | sort -n | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
echo
echo "total: upstream ${utotal} s, this project ${total} s; median Pearson ${median} over ${#pearsons[@]} maps"
