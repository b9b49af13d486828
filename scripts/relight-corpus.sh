#!/usr/bin/env bash
# Relights every OpenArena map the Debian packages ship with the light
# options recorded in its worldspawn `_q3map2_cmdline` (`-bounce N` and the
# other bounce options included; without `-dirt`, which q3map2 itself does
# not know), and prints one line per map: exit code, wall seconds, warnings,
# the radiosity bounces run (- without bounce), options; then the total time.
# A robustness sweep, not a test: it takes about ten minutes on two cores.
#   scripts/relight-corpus.sh [-skip map,map] [maps...]
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
skip=""
if [[ "${1:-}" == "-skip" ]]; then skip=",$2,"; shift 2; fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/all" "$work/baseoa/maps"
for pk3 in "$base"/baseoa/*.pk3; do unzip -o -q -j "$pk3" "maps/*.bsp" -d "$work/all" 2>/dev/null; done
maps=("$@")
if [[ ${#maps[@]} -eq 0 ]]; then
    for f in "$work"/all/*.bsp; do maps+=("$(basename "$f" .bsp)"); done
fi
failed=0
total_ms=0
for m in "${maps[@]}"; do
    [[ "$skip" == *",$m,"* ]] && continue
    f="$work/all/$m.bsp"
    [[ -f "$f" ]] || { echo "$m: not in the packages"; failed=1; continue; }
    opts=$(strings "$f" | grep -o '"_q3map2_cmdline" "[^"]*"' | head -1 | sed 's/.*-light //; s/;.*//; s/"$//')
    [[ "$opts" == *_q3map2_cmdline* ]] && opts=""
    opts=$(echo "$opts" | sed -E 's/(^| )-dirt( |$)/ /g; s/  +/ /g')
    cp "$f" "$work/baseoa/maps/"
    start=$(date +%s%N)
    # shellcheck disable=SC2086
    "$bin" -fs_basepath "$base" -fs_game baseoa -threads 2 -light -v $opts "$work/baseoa/maps/$m.bsp" > "$work/log" 2>&1
    rc=$?
    end=$(date +%s%N)
    [[ $rc -ne 0 ]] && failed=1
    ms=$(( (end - start) / 1000000 ))
    total_ms=$((total_ms + ms))
    bounces=$(awk '/^  radiosity bounces/ {print $3}' "$work/log")
    printf "%-20s rc=%d %4d.%d s  warnings=%-2d bounces=%-2s %s\n" "$m" "$rc" $((ms / 1000)) $((ms % 1000 / 100)) \
        "$(grep -c WARNING "$work/log")" "${bounces:--}" "${opts:-(no recorded options)}"
    [[ $rc -ne 0 ]] && grep -m3 ERROR "$work/log"
done
printf "total: %d maps, %d.%d s\n" "${#maps[@]}" $((total_ms / 1000)) $((total_ms % 1000 / 100))
exit $failed
