#!/usr/bin/env bash
# Re-blesses the picture regression's baselines (tests/baselines/previews/):
# rebuilds, reruns tests/preview_pictures_test.cpp writing each sample map's
# preview as its new baseline, and lists what changed. Review the pictures
# (git diff --stat, an image viewer) before committing them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
cmake --build "$build" -j"$(nproc)" --target q3map2 preview_pictures_test
Q3L_BLESS_PREVIEWS=1 "$build/tests/preview_pictures_test"
git -C "$root" status --short tests/baselines/previews
