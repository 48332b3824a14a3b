#!/usr/bin/env bash
# Main job: installs what is missing, builds in Release, renders the default scene (the Cornell
# box) and prints the paths of the PNG, the EXR and the stats JSON it wrote under out/.
# Extra arguments are passed to `lpv render` (e.g. --scene scenes/courtyard.gltf).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
echo "run: checking the Debian packages" >&2
./scripts/setup_deps.sh
./scripts/build.sh > /dev/null
source scripts/env.sh
echo "run: rendering the default scene" >&2
./build/lpv render --scene scenes/cornell_box.gltf --config configs/default.json --out out \
    --stats out/stats.json --warmup 1 --frames 3 "$@"
