#!/usr/bin/env bash
# Builds the renderer and the test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc, -DLPV_SANITIZE=ON) in build-asan/ and runs the tests under them (docs/RELIABILITY.md).
# Usage: scripts/test_sanitized.sh [ctest arguments, e.g. -R 'Cli|GltfLoader']
# Leak checking is off: the Vulkan loader and lavapipe keep allocations until exit that
# LeakSanitizer reports; every other ASan and UBSan finding fails the test that triggers it.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
./scripts/setup_deps.sh
./scripts/setup_python.sh
echo "sanitized: configuring and building build-asan/ (ASan, UBSan)"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLPV_SANITIZE=ON > /dev/null
cmake --build build-asan > /dev/null
source scripts/env.sh
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LPV_BINARY="$repo_root/build-asan/lpv"
cd build-asan
ctest --output-on-failure --timeout 1800 "$@"
