#!/usr/bin/env bash
# What -rnm costs: wall time of q3map2 -light with -hdr against the same run
# with -rnm (which adds the three basis lightmaps), on the bump_corridor
# sample (one normal-mapped wall) and on OpenArena maps with a flat normal
# map beside every texture (an overlay game folder gives each shader and
# stage image a <name>_n.tga, so every surface is bumped and nothing else
# changes), with their recorded options and with bounced light. Runs are interleaved, `rounds` of each; prints the medians and
# their ratio.
#   scripts/bench-rnm.sh [rounds] [maps...]   (default: 3 rounds, oa_minia)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
rounds="${1:-3}"
shift || true
maps=("$@")
[[ ${#maps[@]} -eq 0 ]] && maps=(oa_minia)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# A 4x4 flat normal map (128 128 255), uncompressed TGA.
flat="$work/flat_n.tga"
/usr/bin/python3 - "$flat" <<'PY'
import struct, sys
w = h = 4
head = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 24, 0x20)
open(sys.argv[1], "wb").write(head + bytes([255, 128, 128]) * (w * h))
PY

median() { sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
time_run() {  # prints wall seconds of one light run
    local start end
    start=$(date +%s%N)
    "$@" > "$work/log" 2>&1 || { cat "$work/log" >&2; exit 1; }
    end=$(date +%s%N)
    echo "scale=3; ($end - $start) / 1000000000" | bc
}
bench() {  # name, then the command without -hdr/-rnm (the BSP last)
    local name="$1"; shift
    local bsp="${*: -1}" head=("${@:1:$#-1}") a=() b=()
    for ((r = 0; r < rounds; ++r)); do
        a+=("$(time_run "${head[@]}" -hdr "$bsp")")
        b+=("$(time_run "${head[@]}" -rnm "$bsp")")
    done
    local bumped
    bumped=$(grep -o 'rnm: [0-9]* bumped surfaces' "$work/log" | grep -o '[0-9]*' || echo 0)
    local ma mb
    ma=$(printf "%s\n" "${a[@]}" | median)
    mb=$(printf "%s\n" "${b[@]}" | median)
    printf "| %s | %s | %s | %s | %.2f |\n" "$name" "$bumped" "$ma" "$mb" "$(echo "$mb / $ma" | bc -l)"
}

echo "| map | bumped surfaces | -hdr s | -rnm s | ratio |"
echo "| --- | ---: | ---: | ---: | ---: |"

# The sample map.
game="$work/sample/baseq3"
mkdir -p "$game/maps"
cp -r "$root/maps/scripts" "$root/maps/textures" "$root/maps/models" "$game/"
cp "$root/maps/bump_corridor.map" "$game/maps/"
"$bin" -bsp "$game/maps/bump_corridor.map" > /dev/null
bench "bump_corridor (-super 4 -samples 3)" "$bin" -threads 2 -light -super 4 -samples 3 "$game/maps/bump_corridor.bsp"
bench "bump_corridor (-bounce 4)" "$bin" -threads 2 -light -bounce 4 "$game/maps/bump_corridor.bsp"

# OpenArena maps, every texture with a flat normal map beside it.
over="$work/over/baseoa"
mkdir -p "$over" "$work/oa/baseoa/maps"
for pk3 in "$base"/baseoa/*.pk3; do
    unzip -p "$pk3" 'scripts/*.shader' 2>/dev/null | tr -d '\r' | grep -ioE '^[[:space:]]*(map|clampmap)[[:space:]]+[^ $*]+' |
        awk '{print tolower($2)}' >> "$work/images.txt" || true
done
for m in "${maps[@]}"; do
    for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/$m.bsp" -d "$work/oa/baseoa/maps" 2>/dev/null || true; done
    /usr/bin/python3 - "$work/oa/baseoa/maps/$m.bsp" >> "$work/images.txt" <<'PY'
import struct, sys
d = open(sys.argv[1], "rb").read()
off, length = struct.unpack_from("<ii", d, 8 + 8 * 1)
for i in range(length // 72):
    print(d[off + 72 * i: off + 72 * i + 64].split(b"\0")[0].decode("latin1").lower())
PY
done
sort -u "$work/images.txt" | while read -r img; do
    img="${img%.tga}"; img="${img%.jpg}"; img="${img%.png}"
    mkdir -p "$over/$(dirname "$img")"
    cp "$flat" "$over/${img}_n.tga"
done
for m in "${maps[@]}"; do
    bsp="$work/oa/baseoa/maps/$m.bsp"
    opts=$(strings "$bsp" | grep -o '"_q3map2_cmdline" "[^"]*"' | head -1 | sed 's/.*-light //; s/;.*//; s/"$//' || true)
    [[ "$opts" == *_q3map2_cmdline* ]] && opts=""
    opts=$(echo "$opts" | sed -E 's/(^| )-dirt( |$)/ /g; s/  +/ /g')
    # shellcheck disable=SC2086
    bench "$m ($opts)" "$bin" -fs_basepath "$base" -fs_homepath "$work/over" -fs_game baseoa -threads 2 -light $opts "$bsp"
    bench "$m (-fast -bounce 4)" "$bin" -fs_basepath "$base" -fs_homepath "$work/over" -fs_game baseoa -threads 2 -light \
        -fast -bounce 4 "$bsp"
done
