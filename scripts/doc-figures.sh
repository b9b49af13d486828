#!/usr/bin/env bash
# Re-takes the figures the docs quote, in one command, before a release:
# every region of docs/*.md between "<!-- figure NAME -->" and
# "<!-- /figure -->" is replaced by what the figure's command below prints
# now (on this machine, from the Debian OpenArena packages). Review the diff
# (git diff docs) and commit it with the code it describes.
#   scripts/doc-figures.sh [NAME ...]   (default: every figure)
# Figures:
#   oa_ctf2-recorded  oa_ctf2 relit with its recorded options against its
#                     shipped lightmaps: "Pearson / within 25% / median ratio"
#   oa_ctf2-recorded-row  the same as table cells
#   bench-light       the light stage's benchmark table (scripts/bench-light.sh, its
#                     five maps; a quarter of an hour on 2 cores)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

fig_oa_ctf2_recorded() {
    mkdir -p "$work/a/baseoa/maps"
    # The game's copy: the last package that has it (as the engine reads them).
    for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" maps/oa_ctf2.bsp -d "$work/a/orig" 2>/dev/null || true; done
    cp "$work/a/orig/oa_ctf2.bsp" "$work/a/baseoa/maps/"
    local opts
    opts=$(strings "$work/a/orig/oa_ctf2.bsp" | grep -o '"_q3map2_cmdline" "[^"]*"' | head -1 |
           sed -E 's/.*-light //; s/;.*//; s/"$//; s/(^| )-dirt( |$)/ /g')
    # shellcheck disable=SC2086
    "$build/bin/q3map2" -shaderorder alphabetical -fs_basepath "$base" -fs_game baseoa -light $opts \
        "$work/a/baseoa/maps/oa_ctf2.bsp" > /dev/null 2>&1
    "$build/bin/lightmap_compare" "$work/a/orig/oa_ctf2.bsp" "$work/a/baseoa/maps/oa_ctf2.bsp" | awk '/pearson/ {
        for (i = 1; i <= NF; ++i) { if ($i == "pearson") p = $(i+1); if ($i == "within25%") w = $(i+1);
                                    if ($i == "median_ratio") m = $(i+1) }
        printf "%s / %s / %s", p, w, m }'
}

fig_bench_light() { "$root/scripts/bench-light.sh"; }

figure() {
    case "$1" in
        oa_ctf2-recorded) fig_oa_ctf2_recorded ;;
        oa_ctf2-recorded-row) fig_oa_ctf2_recorded | sed 's# / # | #g' ;;
        bench-light) fig_bench_light ;;
        *) echo "doc-figures: no figure $1" >&2; return 1 ;;
    esac
}

names=("$@")
[[ ${#names[@]} -eq 0 ]] && names=(oa_ctf2-recorded oa_ctf2-recorded-row bench-light)
for n in "${names[@]}"; do
    value="$(figure "$n")"
    printf '%s\n' "$value" > "$work/value"
    for doc in "$root"/docs/*.md; do
        grep -q "<!-- figure $n -->" "$doc" || continue
        /usr/bin/python3 - "$doc" "$n" "$work/value" <<'PY'
import re, sys
doc, name, valuefile = sys.argv[1:4]
value = open(valuefile).read().rstrip("\n")
text = open(doc).read()
pattern = re.compile(r"(<!-- figure %s -->)(.*?)(<!-- /figure -->)" % re.escape(name), re.S)
# A figure inside a line stays in the line; a block keeps its own lines.
def repl(m):
    inner = m.group(2)
    sep = "\n" if inner.startswith("\n") else ""
    return m.group(1) + sep + value + sep + m.group(3)
open(doc, "w").write(pattern.sub(repl, text))
PY
        echo "$n -> $(basename "$doc")"
    done
done
