// G-buffer downsampling for half- and quarter-resolution SSDO (shaders/ssdo_downsample.comp.glsl):
// per factor x factor block, the pixel with the farthest depth, and that pixel's normal, direct
// light and albedo, into the low-resolution images of SsdoTargets.
// Inputs: depth D32; normal, light, albedo. Outputs: targets.depth (R32F), normal, light,
// albedo (RGBA16F, albedo linear).
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "passes/ssdo_pass.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoDownsamplePass {
    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxBindings = 2);
    struct Job {
        VkDescriptorSet set = VK_NULL_HANDLE;
        PassIo io;
    };
    // `sources` at full resolution; targets.factor > 1.
    Job bind(VulkanContext& ctx, const SsdoSources& sources, const SsdoTargets& targets) const;
    void record(const PassRecorder& rec, const Job& job, const SsdoTargets& targets) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
