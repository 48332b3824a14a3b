// GI combine pass (shaders/gi_combine.comp.glsl): writes RenderTargets::indirectLight (GENERAL)
// from the parts the gi.method uses: the SH ambient irradiance, the LPV resolve's light image and
// the SSAO/SSDO gi image (docs/SSDO.md, "Composition order"). Inputs keep their layouts: depth
// DEPTH_READ_ONLY_OPTIMAL, normal and the screen-space gi SHADER_READ_ONLY_OPTIMAL, the LPV light
// GENERAL. Timer scope "gi_combine".
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"
#include "renderer/render_targets.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct GiCombinePass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    Buffer params;  // host-visible GiCombineParams

    // lpvLight, screenSpaceGi: VK_NULL_HANDLE when the method has no such part (the slot then
    // holds the normal image, which the shader does not read).
    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, VkImageView lpvLight,
                VkImageView screenSpaceGi);
    void update(const gpu::GiCombineParams& combineParams);
    void record(VkCommandBuffer cmd, const RenderTargets& targets, GpuTimer& timer) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
