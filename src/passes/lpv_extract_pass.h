// VPL and surfel extraction (shaders/lpv_vpls.comp.glsl): RSM texels become VPLs and RSM surfels,
// camera G-buffer pixels (one per stride x stride block) become G-buffer surfels, written at fixed
// indices of the VPL and surfel buffers that LpvInjectPass reads. Inputs: RsmTargets, the G-buffer
// (depth, normal, albedo), the views buffer. Outputs: the VPL and surfel buffers (`io`).
#pragma once

#include "core/vk_pipeline.h"
#include "core/resource_sync.h"
#include "core/vk_resources.h"
#include "passes/rsm_pass.h"
#include "renderer/render_targets.h"

namespace lpv {

class VulkanContext;

struct LpvExtractPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    PassIo io;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RsmTargets& rsm, const RenderTargets& targets,
                const Buffer& views, const Buffer& vpls, const Buffer& surfels);
    // One dispatch per RSM layer: records [layer * res^2, (layer + 1) * res^2) of both buffers.
    void recordRsm(const PassRecorder& rec, const RsmTargets& rsm, uint32_t layers) const;
    // G-buffer surfels from record `firstRecord` on; returns how many were written.
    uint32_t recordGbuffer(const PassRecorder& rec, const RenderTargets& targets, uint32_t stride, float pixelAngle,
                           uint32_t firstRecord) const;
    void destroy(VulkanContext& ctx);
};

// Surfels recordGbuffer writes for a width x height G-buffer.
uint32_t gbufferSurfelCount(uint32_t width, uint32_t height, uint32_t stride);

}  // namespace lpv
