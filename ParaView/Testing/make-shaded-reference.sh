#!/usr/bin/env bash
# Renders the reference of TestShadedVolume.py with the main build's exact
# reference renderer: Examples/Scenes/bluntfin-shaded.json at 128 x 128,
# written as spt-render's 8-bit PNG (the float image rounded to the nearest
# 1/255, as a screenshot of ParaView's 8-bit framebuffer holds it).
#   ParaView/Testing/make-shaded-reference.sh [BUILD_DIR]   (default build/)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$repo/build}"
data="${SPT_DATA_DIR:-$repo/../shared/data}"
"$build/bin/spt-render" "$repo/Examples/Scenes/bluntfin-shaded.json" --method reference \
  --size 128x128 --data-dir "$data" -o "$repo/ParaView/Testing/Data/Baseline/BluntfinShadedReference.png"
