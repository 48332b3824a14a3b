#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/: glTF and GLB, config and --set, EXR and environment)
# with clang, AddressSanitizer and UndefinedBehaviorSanitizer in build-fuzz/, and runs each for a
# bounded time on a copy of its committed corpus (tests/fuzz/corpus/<target>/).
# Usage: scripts/fuzz.sh [SECONDS per target, default 60] [target ...]   (docs/RELIABILITY.md)
# A crash leaves its input in build-fuzz/findings/<target>/ and the script exits non-zero.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
seconds="${1:-60}"
shift || true
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then targets=(gltf config exr); fi
./scripts/setup_deps.sh clang-14 libclang-rt-14-dev
echo "fuzz: configuring and building build-fuzz/ (clang, ASan, UBSan, libFuzzer)"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLPV_FUZZ=ON \
    -DLPV_BUILD_TESTS=OFF > /dev/null
cmake --build build-fuzz --target $(printf 'fuzz_%s ' "${targets[@]}") > /dev/null
status=0
for target in "${targets[@]}"; do
    work="build-fuzz/corpus/$target"
    findings="build-fuzz/findings/$target"
    rm -rf "$work" && mkdir -p "$work" "$findings"
    cp tests/fuzz/corpus/"$target"/* "$work"/
    echo "fuzz: $target for ${seconds} s"
    if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "build-fuzz/tests/fuzz/fuzz_$target" "$work" -max_total_time="$seconds" -rss_limit_mb=4096 -max_len=65536 \
        -timeout=20 -artifact_prefix="$findings/" -print_final_stats=1 2> "build-fuzz/fuzz_$target.log"; then
        echo "fuzz: $target FOUND A CRASH: see build-fuzz/fuzz_$target.log and $findings/"
        status=1
    fi
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "build-fuzz/fuzz_$target.log" | tail -3 || true
done
exit $status
