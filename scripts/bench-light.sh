#!/usr/bin/env bash
# Light stage benchmark (not a test): wall time and peak memory of
# `q3map2 -light` on OpenArena maps for q3map2's common option sets, the
# bounced-light sets (-radiosity, and each map's own recorded options, which
# ask for -bounce 8 on most of the corpus) with the rays per second of the
# radiosity transfer pass, with 1 and 2 threads. Prints a markdown table.
#   scripts/bench-light.sh [maps...]   (default: oa_dm1 oa_ctf2 oa_minia oa_shine oa_thor)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${BUILD_DIR:-$root/build}/bin/q3map2"
base=/usr/share/games/openarena
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
maps=("$@")
[[ ${#maps[@]} -eq 0 ]] && maps=(oa_dm1 oa_ctf2 oa_minia oa_shine oa_thor)
sets=("-fast" "-fast -samples 2 -patchshadows" "-fast -filter -patchshadows -dirty -samples 3"
      "-samples 2 -patchshadows" "-fast -radiosity -samples 2 -patchshadows" "recorded")
mkdir -p "$work/baseoa/maps"
echo "| map | options | threads | wall s | peak MB | transfer rays/s |"
echo "| --- | --- | ---: | ---: | ---: | ---: |"
for m in "${maps[@]}"; do
    for pk3 in pak1-maps.pk3 pak6-patch085.pk3 pak6-patch088.pk3; do
        unzip -o -q -j "$base/baseoa/$pk3" "maps/$m.bsp" -d "$work/orig" 2>/dev/null || true
    done
    recorded=$( (strings "$work/orig/$m.bsp" | grep -o '"_q3map2_cmdline" "[^"]*"' || true) | head -1 |
               sed -E 's/.*-light //; s/;.*//; s/"$//; s/(^| )-dirt( |$)/ /g')
    [[ "$recorded" == *_q3map2_cmdline* ]] && recorded=""
    for s in "${sets[@]}"; do
        opts="$s"
        if [[ "$s" == "recorded" ]]; then
            [[ -z "$recorded" ]] && continue
            opts="$recorded"
        fi
        for t in 1 2; do
            cp "$work/orig/$m.bsp" "$work/baseoa/maps/$m.bsp"
            # shellcheck disable=SC2086
            /usr/bin/time -f "%e %M" -o "$work/time" "$bin" -fs_basepath "$base" -fs_game baseoa -threads "$t" \
                -light $opts "$work/baseoa/maps/$m.bsp" > "$work/log" 2>&1
            read -r wall kb < "$work/time"
            # "bounced light: ... 23.38 M rays in 4.60 s"
            rate=$(sed -n 's/^bounced light:.* \([0-9.]*\) M rays in \([0-9.]*\) s$/\1 \2/p' "$work/log" |
                   awk '$2 > 0 {printf "%.1f M", $1 / $2}')
            label="\`$opts\`"
            [[ "$s" == "recorded" ]] && label="recorded: \`$opts\`"
            echo "| $m | $label | $t | $wall | $((kb / 1024)) | ${rate:--} |"
        done
    done
done
