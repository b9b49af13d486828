#!/usr/bin/env bash
# What vertex lighting costs: the "vertex light" stage of q3map2 -light -fast
# (and the whole run) on the OpenArena maps with the most vertex-lit
# vertices and on the md3_statue sample, with q3map2's rule (the default)
# and with -areavertex; the best of `rounds` runs each. With BASELINE set to
# another q3map2 binary of this project, its default run is printed beside.
#   scripts/bench-vertex.sh [rounds] [maps...]
# (default: 2 rounds, the nine OpenArena maps with the most vertex-lit vertices)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
rounds="${1:-2}"
shift || true
maps=("$@")
[[ ${#maps[@]} -eq 0 ]] && maps=(oa_thor czest2ctf am_galmevish oa_dm5 am_underworks2 oasago1 mlca1 am_lavactfxl islandctf)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/orig" "$work/baseoa/maps" "$work/statue/baseq3/maps"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/*.bsp" -d "$work/orig" 2>/dev/null || true; done

# The statue sample, compiled once.
cp -r "$root/maps/scripts" "$root/maps/textures" "$root/maps/models" "$work/statue/baseq3/"
cp "$root/maps/md3_statue.map" "$work/statue/baseq3/maps/"
statue=(-fs_basepath "$work/statue" -fs_basepath "$base" -fs_game baseoa)
"$bin" "${statue[@]}" -bsp "$work/statue/baseq3/maps/md3_statue.map" > /dev/null 2>&1
cp "$work/statue/baseq3/maps/md3_statue.bsp" "$work/orig/md3_statue.bsp"

# One run: prints "<vertex stage s> <total s> <vertexes lit>".
run() {
    local b="$1" m="$2" opts="$3" f game=(-shaderorder alphabetical -fs_basepath "$base" -fs_game baseoa)
    if [[ "$m" == md3_statue ]]; then
        f="$work/statue/baseq3/maps/md3_statue.bsp"
        game=("${statue[@]}")
    else
        f="$work/baseoa/maps/$m.bsp"
    fi
    cp "$work/orig/$m.bsp" "$f"
    # shellcheck disable=SC2086
    "$b" "${game[@]}" -threads 2 -light -fast $opts "$f" > "$work/log" 2>&1
    awk '/^  vertex light/ {v = $3} /^  total/ {t = $2} /vertexes lit/ {n = $3} END {print v, t, n}' "$work/log"
}
best() {
    local out="" r
    for ((r = 0; r < rounds; ++r)); do out+="$(run "$@")"$'\n'; done
    printf "%s" "$out" | sort -n -k1,1 | head -1
}
printf "| map | vertexes | q3map2's rule s (total s) | -areavertex s (total s) |%s\n" "${BASELINE:+ baseline s (total s) |}"
printf "| --- | ---: | ---: | ---: |%s\n" "${BASELINE:+ ---: |}"
sumv=0; suma=0; sumb=0
for m in md3_statue "${maps[@]}"; do
    [[ -f "$work/orig/$m.bsp" ]] || { echo "$m: not in the packages"; continue; }
    read -r v t n <<< "$(best "$bin" "$m" "")"
    read -r va ta _ <<< "$(best "$bin" "$m" -areavertex)"
    line="| $m | $n | $v ($t) | $va ($ta) |"
    sumv=$(echo "$sumv + $v" | bc -l); suma=$(echo "$suma + $va" | bc -l)
    if [[ -n "${BASELINE:-}" ]]; then
        read -r vb tb _ <<< "$(best "$BASELINE" "$m" "")"
        line+=" $vb ($tb) |"
        sumb=$(echo "$sumb + $vb" | bc -l)
    fi
    echo "$line"
done
printf "| all | | %.2f | %.2f |%s\n" "$sumv" "$suma" "${BASELINE:+ $(printf "%.2f" "$sumb") |}"
