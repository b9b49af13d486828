#!/usr/bin/env bash
# The preview against the real engine: relights oa_ctf2 and oa_dm1 from the
# Debian packages with their recorded light options (oa_dm1 lost its light
# entities when it was compiled, so relit it is lit by its shaders alone and
# mostly dark; its shipped lightmaps, by q3map2, are drawn as well), then
# draws each from three cameras with q3map2 -preview and with ioquake3's opengl1 renderer
# (the headless rig in ../shared/engine, fullscreen so the overbright gamma
# ramp is on, entities hidden), both at 640x360, and prints the mean absolute
# difference per channel in grey levels. Side-by-side pairs (preview left,
# engine right) go to OUT (default: a temporary folder, printed).
#   scripts/preview-vs-engine.sh [OUT]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
rig="${SHOT_RIG:-$root/../shared/engine/shot.sh}"
base=/usr/share/games/openarena
out="${1:-$(mktemp -d)}"
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/baseoa/maps" "$work/shipped"
for pk3 in "$base"/baseoa/*.pk3; do
    unzip -o -q -j "$pk3" "maps/oa_ctf2.bsp" "maps/oa_dm1.bsp" -d "$work/shipped" 2>/dev/null || true
done
cp "$work/shipped/"*.bsp "$work/baseoa/maps/"

# map  lighting  name  x y z yaw pitch
cameras="oa_ctf2 relit centre 2200 1152 300 180 5
oa_ctf2 relit bridge 1504 1760 706 180 5
oa_ctf2 relit redbase 3763 1438 729 180 5
oa_dm1 relit altar 296 1152 200 180 20
oa_dm1 relit hall 324 1156 50 180 5
oa_dm1 relit corridor -560 768 50 0 5
oa_dm1 shipped altar 296 1152 200 180 20
oa_dm1 shipped hall 324 1156 50 180 5
oa_dm1 shipped corridor -560 768 50 0 5"

for m in oa_ctf2 oa_dm1; do
    f="$work/baseoa/maps/$m.bsp"
    opts=$(strings "$f" | grep -o '"_q3map2_cmdline" "[^"]*"' | head -1 | sed 's/.*-light //; s/;.*//; s/"$//' || true)
    [[ "$opts" == *_q3map2_cmdline* ]] && opts=""
    opts=$(echo "$opts" | sed -E 's/(^| )-dirt( |$)/ /g; s/  +/ /g')
    echo "relight $m: -light $opts"
    # shellcheck disable=SC2086
    "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $opts "$f" > "$work/$m.light.log" 2>&1
done

printf "%-8s %-8s %-9s %-34s %8s %8s %8s\n" map lighting view camera "|diff|" "preview" "engine"
while read -r m lit name x y z yaw pitch; do
    bsp="$work/baseoa/maps/$m.bsp"
    [[ "$lit" == shipped ]] && { mkdir -p "$work/s/baseoa/maps"; cp "$work/shipped/$m.bsp" "$work/s/baseoa/maps/"; bsp="$work/s/baseoa/maps/$m.bsp"; }
    tag="${m}_${lit}_$name"
    p="$work/$tag.preview.png"
    e="$work/$tag.engine.png"
    "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -preview -size 640x360 -camera "$x" "$y" "$z" "$yaw" "$pitch" \
        "$bsp" "$p" > "$work/preview.log" 2>&1 || { cat "$work/preview.log"; exit 1; }
    SHOT_SIZE=640x360 SHOT_CVARS="+set r_drawentities 0" "$rig" "$bsp" "$m" "$x" "$y" "$z" "$yaw" "$pitch" "$e" opengl1 \
        > "$work/shot.log" 2>&1 || { cat "$work/shot.log"; exit 1; }
    /usr/bin/python3 - "$p" "$e" "$out/$tag.png" "$m" "$lit" "$name" "$x $y $z yaw $yaw pitch $pitch" <<'PY'
import sys
from PIL import Image, ImageChops, ImageStat
p = Image.open(sys.argv[1]).convert("RGB"); e = Image.open(sys.argv[2]).convert("RGB")
d = ImageStat.Stat(ImageChops.difference(p, e)).mean
pair = Image.new("RGB", (p.width * 2 + 8, p.height), (255, 255, 255))
pair.paste(p, (0, 0)); pair.paste(e, (p.width + 8, 0))
pair.save(sys.argv[3], optimize=True)
lum = lambda im: ImageStat.Stat(im.convert("L")).mean[0]
print("%-8s %-8s %-9s %-34s %8.2f %8.1f %8.1f" % (sys.argv[4], sys.argv[5], sys.argv[6], sys.argv[7], sum(d) / 3,
                                                  lum(p), lum(e)))
PY
done <<< "$cameras"
echo "pairs (preview | engine) in $out"
