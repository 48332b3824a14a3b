// SSAO/SSDO debug views (shaders/ssdo_debug.comp.glsl): the visibility (render.debug_view = ao) or
// the bent normal (bent_normal), written over RenderTargets::display (GENERAL) after the tone map.
// Reads the full-resolution SSDO results in SHADER_READ_ONLY_OPTIMAL. Timer scope "ssdo_debug".
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/render_targets.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct SsdoDebugPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, VkImageView gi,
                VkImageView bentCone);
    // view: DEBUG_VIEW_AO or DEBUG_VIEW_BENT_NORMAL.
    void record(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t view, GpuTimer& timer) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
