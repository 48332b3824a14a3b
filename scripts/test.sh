#!/usr/bin/env bash
# Installs what is missing (Debian packages, the Python venv), builds, and runs the whole test
# suite with ctest on lavapipe: C++ unit, GPU and image tests (validation layer on) and the
# Python toolkit's tests.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
./scripts/setup_deps.sh
./scripts/setup_python.sh
./scripts/build.sh
source scripts/env.sh
cd build
ctest --output-on-failure --timeout 600 "$@"
