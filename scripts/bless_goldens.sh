#!/usr/bin/env bash
# Re-blesses the image goldens (tests/goldens/*.png): rebuilds, then runs the golden image
# tests with LPV_BLESS_GOLDENS=1, which makes each comparison write its rendered image as the
# new golden instead of comparing. Goldens are rendered on Mesa lavapipe (the test helper
# picks the llvmpipe device), so run this on the reference machine, look at every changed PNG
# (git diff --stat tests/goldens) and commit them with the change that explains them.
# Extra arguments go to the test binary, e.g. --gtest_filter='RenderImages.Courtyard*'.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
./scripts/build.sh
if [[ -z "${VK_ICD_FILENAMES:-}" && -z "${VK_DRIVER_FILES:-}" ]]; then
    export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
fi
filter='RenderImages*'  # also the parameterised RenderImages/GiMethodGolden.*
if [[ $# -gt 0 && "$1" == --gtest_filter=* ]]; then
    filter="${1#--gtest_filter=}"
    shift
fi
LPV_BLESS_GOLDENS=1 ./build/tests/lpv_tests --gtest_filter="$filter" "$@"
echo "goldens in tests/goldens/ updated; review them before committing:"
git -C "$repo_root" status --short tests/goldens || true
