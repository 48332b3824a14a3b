#!/usr/bin/env bash
# Variant benchmark: per-pass GPU medians over a list of settings (docs/BENCHMARKS.md).
#   scripts/bench_variants.sh configs/bench/lpv.txt [extra lpv render arguments]
# The variant file has one "name|key=value key=value ..." per line (# comments). Every run
# renders every variant once, in turn, so the variants share the machine's state; the table takes,
# per variant and pass, the median over runs of each run's per-frame median GPU time.
# Writes out/bench_<file name>/bench.json and prints a Markdown table.
# Environment: RUNS (default 3), FRAMES (default 10), WARMUP (default 2), SCENE (default the
# Cornell box), WIDTH x HEIGHT (default 640 x 360).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
if [[ $# -lt 1 || ! -f "$1" ]]; then
    echo "usage: scripts/bench_variants.sh VARIANTS.txt [lpv render arguments...]" >&2
    exit 1
fi
variant_file="$1"
shift
./scripts/setup_deps.sh
./scripts/build.sh > /dev/null
source scripts/env.sh
runs="${RUNS:-3}"
scene="${SCENE:-scenes/cornell_box.gltf}"
out="out/bench_$(basename "$variant_file" .txt)"
rm -rf "$out"
mkdir -p "$out"
mapfile -t variants < <(grep -v '^\s*#' "$variant_file" | grep -v '^\s*$')
for ((r = 0; r < runs; r++)); do
    for i in "${!variants[@]}"; do
        IFS='|' read -r name settings <<< "${variants[$i]}"
        args=()
        for s in $settings; do args+=(--set "$s"); done
        ./build/lpv render --scene "$scene" --width "${WIDTH:-640}" --height "${HEIGHT:-360}" --warmup "${WARMUP:-2}" \
            --frames "${FRAMES:-10}" --out "$out/v$i" --stats "$out/v${i}_run$r.json" "${args[@]}" "$@" > /dev/null
        printf '%s\n' "$name" > "$out/v$i.name"
    done
done
python3 scripts/bench_variants_table.py "$out" "${#variants[@]}"
