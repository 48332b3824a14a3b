#!/usr/bin/env bash
# Installs the Debian packages the build, the renderer and the tests need. Idempotent and
# quiet: packages already installed are skipped, and apt runs only when something is missing.
# Extra package names given as arguments are installed too (scripts/fuzz.sh asks for clang).
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config git
    libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
    glslang-tools spirv-tools
    libglfw3-dev libglm-dev libtinygltf-dev libopenexr-dev libimgui-dev
    xvfb xauth
    nlohmann-json3-dev libstb-dev libgtest-dev
    python3 python3-venv python3-pip
)
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if ((${#missing[@]} == 0)); then
    exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "installing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
