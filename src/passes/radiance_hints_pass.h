// Radiance hints (shaders/radiance_hints.comp.glsl; docs/RADIANCE_HINTS.md): every VPL gathered at
// every cell centre of a cascade, written to the volume's accumulated buffer (the sum, and each VPL
// normal bin with self-exclusion) as the LPV resolve reads it. Inputs: the VPL and surfel buffers LpvExtractPass fills (surfel i gives VPL i
// its area) and, with occlusion, the volume's geometry (LpvInjectPass::recordSurfels). Owns one
// descriptor set per volume, from a pool sized by its binding list.
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "lpv/lpv_reference.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct RadianceHintsPass {
    struct Bindings {
        VkDescriptorSet set = VK_NULL_HANDLE;
        const Buffer* vpls = nullptr;  // the inputs bound
        const Buffer* surfels = nullptr;
    };

    ComputeProgram program;
    VkDescriptorPool pool = VK_NULL_HANDLE;

    // maxBindings: how many bind() calls (one per cascade).
    void create(VulkanContext& ctx, uint32_t maxBindings);
    Bindings bind(VulkanContext& ctx, const LpvVolume& volume, const Buffer& vpls, const Buffer& surfels) const;
    // Replaces the volume's accumulated grid with the gathered light of `vplCount` VPLs: slot 0,
    // and with normal bins (volume.bins > 1) each bin's slot.
    void record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings, const GridPlacement& placement,
                uint32_t vplCount, bool occlusion) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
