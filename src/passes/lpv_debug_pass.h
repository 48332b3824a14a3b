// LPV debug views (shaders/lpv_debug.comp.glsl): RSM flux, normal and position of the first RSM
// layer, or a z slice of one cascade's accumulated SH or geometry volume, drawn into
// RenderTargets::display after the tone map.
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "lpv/lpv_volume.h"
#include "lpv_types.h"
#include "passes/rsm_pass.h"
#include "renderer/render_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct LpvDebugPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    PassIo io;

    // volume: the cascade the slice views show.
    void create(VulkanContext& ctx, VkDescriptorPool pool, const RsmTargets& rsm, const LpvVolume& volume,
                const RenderTargets& targets);
    void record(const PassRecorder& rec, const gpu::LpvDebugParams& params) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
