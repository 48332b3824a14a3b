#!/usr/bin/env bash
# Configures and builds the project in Release into build/ (Ninja). Used by run.sh and test.sh.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
# What it is doing goes to stderr, so that run.sh, which hides the compiler's output, still says it.
echo "build: configuring build/ (Release, Ninja)" >&2
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
rm -f build.configure.log
steps="$(ninja -C build -n 2>/dev/null | grep -c '^\[' || true)"
if [[ "$steps" -gt 0 ]]; then
    echo "build: compiling and linking, $steps steps on $(nproc) cores (a fresh build takes a few minutes)" >&2
fi
cmake --build build --parallel "$(nproc)"
