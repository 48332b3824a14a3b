#!/usr/bin/env bash
# Benchmark: renders a scene (default: the Cornell box) at 640x360, RUNS times, each with
# warm-up and counted frames, then prints a per-pass table of medians (the median over runs of
# each run's median) and writes out/bench/bench.json. Extra arguments go to `lpv render`.
# Environment: RUNS (default 5), FRAMES (default 30), WARMUP (default 5), SCENE, WIDTH (640), HEIGHT (360).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
./scripts/setup_deps.sh
./scripts/build.sh > /dev/null
source scripts/env.sh
runs="${RUNS:-5}"
scene="${SCENE:-scenes/cornell_box.gltf}"
rm -rf out/bench
mkdir -p out/bench
for ((i = 0; i < runs; i++)); do
    ./build/lpv render --scene "$scene" --width "${WIDTH:-640}" --height "${HEIGHT:-360}" --warmup "${WARMUP:-5}" --frames "${FRAMES:-30}" \
        --out out/bench/run$i --stats out/bench/run$i.json "$@" > /dev/null
done
python3 scripts/bench_table.py out/bench/bench.json out/bench/run*.json
