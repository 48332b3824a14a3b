// LPV lookup grids (shaders/lpv_lookup_grid.comp.glsl): after a volume's light is final
// (propagated, or gathered by radiance hints), writes LpvVolume::lookupGrid, the half-precision
// grid the resolve and the SSDO gather read: slot 0 the accumulated light, or with self-exclusion
// bins, slot b the sum of all bins minus bin b (what a receiver of normal bin b reads).
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class VulkanContext;

struct LpvLookupGridPass {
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
