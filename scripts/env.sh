# Sourced by the scripts: selects Mesa's lavapipe when no other Vulkan driver is asked for,
# so that the renderer runs headless on machines without a GPU (CI, containers).
if [[ -z "${VK_ICD_FILENAMES:-}" && -z "${VK_DRIVER_FILES:-}" ]]; then
    lavapipe=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
    if [[ -f "$lavapipe" ]] && ! ls /usr/share/vulkan/icd.d/ 2>/dev/null | grep -qi nvidia; then
        export VK_ICD_FILENAMES="$lavapipe"
    fi
fi
