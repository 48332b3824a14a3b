// SSAO/SSDO debug views (shaders/ssdo_debug.comp.glsl): the visibility (render.debug_view = ao) or
// the bent normal (bent_normal), written over RenderTargets::display after the tone map.
// Reads the full-resolution SSDO results.
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/render_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoDebugPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    PassIo io;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, const Image& gi,
                const Image& bentCone);
    // view: DEBUG_VIEW_AO or DEBUG_VIEW_BENT_NORMAL.
    void record(const PassRecorder& rec, const RenderTargets& targets, uint32_t view) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
