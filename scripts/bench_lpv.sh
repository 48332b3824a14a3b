#!/usr/bin/env bash
# LPV benchmark: per-pass GPU medians of the LPV passes over a set of variants (docs/BENCHMARKS.md).
# Every run renders every variant once, in turn, so that the variants share the machine's state;
# the table takes, per variant and pass, the median over runs of each run's per-frame median.
# Writes out/bench_lpv/bench_lpv.json and prints Markdown tables.
# Environment: RUNS (default 3), FRAMES (default 10), WARMUP (default 2), SCENE (default the
# Cornell box). Extra arguments go to every `lpv render`.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
./scripts/setup_deps.sh
./scripts/build.sh > /dev/null
source scripts/env.sh
runs="${RUNS:-3}"
scene="${SCENE:-scenes/cornell_box.gltf}"
out=out/bench_lpv
rm -rf "$out"
mkdir -p "$out"
manual="lpv.mode=manual lpv.extent=1.28 lpv.view_offset=0.5"  # the innermost cascade holds most of the Cornell box
# name|settings (space-separated key=value)
variants=(
    "direct only|gi.method=none"
    "auto (default)|"
    "manual defaults: 3 x 32^3, 8 it, RSM 256|$manual"
    "cells 16|$manual lpv.cells=16"
    "cells 64|$manual lpv.cells=64"
    "iterations 4|$manual lpv.iterations=4"
    "iterations 16|$manual lpv.iterations=16"
    "cascades 1|$manual lpv.cascades=1"
    "RSM 128|$manual lpv.rsm_resolution=128"
    "RSM 512|$manual lpv.rsm_resolution=512"
    "multiple bounces|$manual lpv.multiple_bounces=true"
    "G-buffer occlusion|$manual lpv.gbuffer_occlusion=true"
)
for ((r = 0; r < runs; r++)); do
    for i in "${!variants[@]}"; do
        IFS='|' read -r name settings <<< "${variants[$i]}"
        args=()
        for s in $settings; do args+=(--set "$s"); done
        ./build/lpv render --scene "$scene" --width 640 --height 360 --warmup "${WARMUP:-2}" --frames "${FRAMES:-10}" \
            --out "$out/v$i" --stats "$out/v${i}_run$r.json" "${args[@]}" "$@" > /dev/null
        printf '%s\n' "$name" > "$out/v$i.name"
    done
done
python3 scripts/bench_lpv_table.py "$out" "${#variants[@]}"
