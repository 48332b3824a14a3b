#!/usr/bin/env bash
# Regenerates the committed path-traced references in tests/data/references/<scene>/ (320x240):
# direct, one_bounce and full EXRs (half float, ZIP) and reference.json with every setting and
# the noise floor (a second render with another seed, scored against the first).
# Usage: scripts/make_references.sh [--sky] [scene ...]   (default: every scene below; SPP=1024)
# --sky: the outdoor scenes lit by scenes/environments/sky.exr as well (full.exr only; see
# scripts/lpvlab/reference.py), into tests/data/references_sky/<scene>/; sweeps that name that
# folder light the renderer with the same map (configs/sweeps/environment.json).
# Runs one render at a time, nice'd. CI never runs this.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
spp="${SPP:-1024}"
folder=tests/data/references
lighting=()
if [[ "${1:-}" == "--sky" ]]; then
    shift
    folder=tests/data/references_sky
    lighting=(--environment scenes/environments/sky.exr --environment-scale 1.0)
fi
scenes=("$@")
if [[ ${#scenes[@]} -eq 0 ]]; then
    if [[ ${#lighting[@]} -gt 0 ]]; then
        scenes=(courtyard street_canyon reflective_spheres)
    else
        scenes=(cornell_box courtyard leak_wall offscreen_occluder cascade_span far_light open_plane plane_wall street_canyon)
    fi
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
for scene in "${scenes[@]}"; do
    out="$folder/$scene"
    common=(--scene "scenes/$scene.gltf" --width 320 --height 240 --spp "$spp" --pixel-type half --no-keep-meshes
            ${lighting[@]+"${lighting[@]}"})
    echo "== $scene ($spp spp)"
    rm -rf "$out"
    nice -n 10 scripts/lpvlab.sh reference "${common[@]}" --seed 0 --out "$out" --table
    nice -n 10 scripts/lpvlab.sh reference "${common[@]}" --seed 1 --images direct,full --out "$scratch/$scene" --table
    scripts/lpvlab.sh noise-floor --ref "$out" --other "$scratch/$scene" --write --table
done
