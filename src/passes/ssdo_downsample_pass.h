// G-buffer downsampling for half- and quarter-resolution SSDO (shaders/ssdo_downsample.comp.glsl):
// per factor x factor block, the pixel with the farthest depth, and that pixel's normal, direct
// light and albedo, into the low-resolution images of SsdoTargets.
// Inputs at entry: depth D32 in DEPTH_READ_ONLY_OPTIMAL; normal, light, albedo in
// SHADER_READ_ONLY_OPTIMAL; unchanged at exit. Outputs: targets.depth (R32F), normal, light,
// albedo (RGBA16F, albedo linear), any layout at entry, SHADER_READ_ONLY_OPTIMAL at exit.
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "passes/ssdo_pass.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct SsdoDownsamplePass {
    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxBindings = 2);
    // `sources` at full resolution; targets.factor > 1.
    VkDescriptorSet bind(VulkanContext& ctx, const SsdoSources& sources, const SsdoTargets& targets) const;
    // Timer scope "ssdo_downsample".
    void record(VkCommandBuffer cmd, VkDescriptorSet set, const SsdoTargets& targets, GpuTimer* timer = nullptr) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
