#!/usr/bin/env bash
# Incremental relight benchmark (not a test): a mapper's loop. Each map is lit
# once with -incremental (the cache primed), then one point light is moved
# 64 units along x and the map relit, interleaved: incrementally (with the
# cache of the unmoved light) and in full (no cache), RUNS times each. Prints
# per map and option set the median wall seconds of both, their ratio, the
# share of raw lightmaps reused, and whether the two outputs are the same
# bytes. Sets: oa_ctf2 with its recorded options (-bounce 8 among them),
# oa_thor -fast and -fast -bounce 8 (RUNS, default 3; BUILD_DIR, default build).
#   scripts/bench-incremental.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
runs="${RUNS:-3}"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
extract() {
    for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/$1.bsp" -d "$work/orig" 2>/dev/null || true; done
}
recorded() {
    strings "$work/orig/$1.bsp" | grep -o '"_q3map2_cmdline" "[^"]*"' | head -1 |
        sed -E 's/.*-light //; s/;.*//; s/"$//; s/(^| )-dirt( |$)/ /g'
}
# Moves the first point light (classname light, no target) 64 units along x;
# with "add", a map without one (oa_thor's BSP keeps none) first gets a
# light of 300 64 units above its first player spawn.
move_light() {
    python3 - "$1" "${2:-move}" <<'PY'
import re, struct, sys
p, what = sys.argv[1], sys.argv[2]
d = bytearray(open(p, 'rb').read())
off, ln = struct.unpack_from('<ii', d, 8)
text = d[off:off + ln].rstrip(b'\0').decode('latin1')
blocks = text.split('}')
lights = [i for i, b in enumerate(blocks) if '"classname" "light"' in b and '"target"' not in b and '"origin"' in b]
if what == 'add':
    if lights:
        sys.exit(0)
    spawns = [b for b in blocks if re.search(r'"classname" "(info_player_deathmatch|team_CTF_\w*spawn)"', b)]
    spawn = (spawns or [b for b in blocks if '"origin"' in b])[0]
    o = [float(v) for v in re.search(r'"origin" "([^"]+)"', spawn).group(1).split()]
    blocks.insert(len(blocks) - 1, '\n{\n"classname" "light"\n"light" "300"\n"origin" "%g %g %g"\n' % (o[0], o[1], o[2] + 64))
else:
    i = lights[0]
    b = blocks[i]
    m = re.search(r'"origin" "([-\d.e]+) ([-\d.e]+) ([-\d.e]+)"', b)
    blocks[i] = b[:m.start()] + '"origin" "%g %s %s"' % (float(m.group(1)) + 64, m.group(2), m.group(3)) + b[m.end():]
new = '}'.join(blocks).encode('latin1') + b'\0'
while len(d) % 4:
    d.append(0)
struct.pack_into('<ii', d, 8, len(d), len(new))
d += new
open(p, 'wb').write(d)
PY
}
seconds() { local s e; s=$(date +%s%N); "$@" > "$work/log" 2>&1; e=$(date +%s%N); echo "scale=3; ($e - $s) / 1000000000" | bc; }
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
light() { "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light $1 -incremental "$2"; }

echo "| map | options | full s | incremental s | ratio | raw lightmaps reused | same bytes |"
echo "| --- | --- | ---: | ---: | ---: | ---: | --- |"
extract oa_ctf2; extract oa_thor
# oa_ctf2's recorded options ask for -bounce 8 already.
for job in "oa_ctf2|$(recorded oa_ctf2)" "oa_thor|-fast" "oa_thor|-fast -bounce 8"; do
    m="${job%%|*}"; opts="${job#*|}"
    {
        inc="$work/inc/baseoa/maps"; full="$work/full/baseoa/maps"
        rm -rf "$work/inc" "$work/full"; mkdir -p "$inc" "$full"
        cp "$work/orig/$m.bsp" "$inc/"
        move_light "$inc/$m.bsp" add
        light "$opts" "$inc/$m.bsp" > /dev/null 2>&1       # the map as last lit
        cp "$inc/$m.bsp" "$work/lit.bsp"
        light "$opts" "$inc/$m.bsp" > /dev/null 2>&1       # relit in place: the cache for this input
        cp "$work/lit.bsp" "$work/moved.bsp"; move_light "$work/moved.bsp"
        cache="$inc/$m/lightcache/$m.q3lc"; cp "$cache" "$work/cache"
        ti=(); tf=(); reused=""
        for ((r = 0; r < runs; ++r)); do
            cp "$work/moved.bsp" "$inc/$m.bsp"; cp "$work/cache" "$cache"
            ti+=("$(seconds light "$opts" "$inc/$m.bsp")")
            reused=$(grep -o "[0-9]* raw lightmaps' direct light reused, [0-9]* lit" "$work/log" | awk '{printf "%d of %d", $1, $1 + $7}')
            cp "$work/moved.bsp" "$full/$m.bsp"; rm -rf "$full/$m/lightcache"
            tf+=("$(seconds light "$opts" "$full/$m.bsp")")
        done
        same=no; cmp -s "$inc/$m.bsp" "$full/$m.bsp" && same=yes
        fm=$(median "${tf[@]}"); im=$(median "${ti[@]}")
        echo "| $m | \`$opts\` | $fm | $im | $(echo "scale=2; $im / $fm" | bc) | $reused | $same |"
    }
done
