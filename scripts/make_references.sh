#!/usr/bin/env bash
# Regenerates the committed path-traced references in tests/data/references/<scene>/ (320x240):
# direct, one_bounce and full EXRs (half float, ZIP) and reference.json with every setting and
# the noise floor (a second render with another seed, scored against the first).
# Usage: scripts/make_references.sh [scene ...]   (default: every scene below; SPP=1024)
# Runs one render at a time, nice'd. CI never runs this.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
spp="${SPP:-1024}"
scenes=("$@")
if [[ ${#scenes[@]} -eq 0 ]]; then
    scenes=(cornell_box courtyard leak_wall offscreen_occluder cascade_span far_light open_plane plane_wall street_canyon)
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for scene in "${scenes[@]}"; do
    out="tests/data/references/$scene"
    common=(--scene "scenes/$scene.gltf" --width 320 --height 240 --spp "$spp" --pixel-type half --no-keep-meshes)
    echo "== $scene ($spp spp)"
    rm -rf "$out"
    nice -n 10 scripts/lpvlab.sh reference "${common[@]}" --seed 0 --out "$out" --table
    nice -n 10 scripts/lpvlab.sh reference "${common[@]}" --seed 1 --images direct,full --out "$scratch/$scene" --table
    scripts/lpvlab.sh noise-floor --ref "$out" --other "$scratch/$scene" --write --table
done
