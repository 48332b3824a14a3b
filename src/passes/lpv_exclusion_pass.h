// Self-exclusion lookup grids (shaders/lpv_exclusion.comp.glsl): after a volume's light is final
// (propagated, or gathered by radiance hints), writes LpvVolume::exclusive, slot b = the sum of all
// bins minus bin b, which the resolve and the SSDO gather read for a receiver of normal bin b.
// Only for volumes with bins (lpv.self_exclusion).
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class VulkanContext;

struct LpvExclusionPass {
    struct Bindings {
        VkDescriptorSet set = VK_NULL_HANDLE;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;

    // maxVolumes: how many bind() calls (one per cascade).
    void create(VulkanContext& ctx, uint32_t maxVolumes);
    Bindings bind(VulkanContext& ctx, const LpvVolume& volume) const;
    void record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
