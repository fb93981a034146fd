#!/usr/bin/env bash
# Renders the references of TestStochasticTranslucentSurfaces.py with the main
# build's exact reference renderer: Examples/Scenes/bluntfin-isosurface.json at
# 128 x 128, and the same scene without its surface (the volume alone), each
# written as spt-render's 8-bit PNG (the float image rounded to the nearest
# 1/255, as a screenshot of ParaView's 8-bit framebuffer holds it).
#   ParaView/Testing/make-translucent-reference.sh [BUILD_DIR]   (default build/)
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$repo/build}"
data="${SPT_DATA_DIR:-$repo/../shared/data}"
out="$repo/ParaView/Testing/Data/Baseline"
scene="$repo/Examples/Scenes/bluntfin-isosurface.json"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$scene" "$work/volume.json" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["surfaces"] = []
json.dump(scene, open(sys.argv[2], "w"), indent=2)
PY
"$build/bin/spt-render" "$scene" --method reference --size 128x128 --data-dir "$data" \
  -o "$out/BluntfinIsosurfaceReference.png"
"$build/bin/spt-render" "$work/volume.json" --method reference --size 128x128 --data-dir "$data" \
  -o "$out/BluntfinIsosurfaceVolumeReference.png"
