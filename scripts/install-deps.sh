#!/usr/bin/env bash
# Installs every build, test and corpus dependency from Debian packages.
# Idempotent: when everything is present it only runs dpkg-query and exits.
set -euo pipefail

BUILD_PKGS=(cmake g++ make pkg-config libglm-dev libopenexr-dev openexr libembree-dev libjemalloc-dev
            libminizip-dev zlib1g-dev libstb-dev libgtest-dev libxml2-dev libassimp-dev time unzip clang-tidy)
# clang with its runtimes: the sanitizer builds of the tests (ASan, UBSan,
# TSan) and the libFuzzer harnesses (scripts/fuzz.sh).
SANITIZER_PKGS=(clang-19 libclang-rt-19-dev)
# The real-world corpus: OpenArena maps, shaders and textures, and the
# dedicated server used to check that relit maps still load.
CORPUS_PKGS=(openarena-081-maps openarena-085-data openarena-088-data
             openarena-081-textures openarena-data ioquake3-server openarena-server)

want=("${BUILD_PKGS[@]}" "${SANITIZER_PKGS[@]}")
if [[ "${1:-}" != "--build-only" ]]; then
    want+=("${CORPUS_PKGS[@]}")
fi

missing=()
for p in "${want[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
    echo "install-deps: all ${#want[@]} packages present"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
