// Brute-force VPL gather (shaders/vpl_gather.comp.glsl): every VPL to every pixel, no visibility,
// as irradiance / pi into an RGBA16F storage image kept in GENERAL (RenderTargets::indirectLight).
// Inputs: G-buffer depth and normal, the views buffer, the VPL and surfel buffers that
// LpvExtractPass fills (the surfel of record i gives VPL i its area). Timer scope "vpl_gather".
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/render_targets.h"

namespace lpv {

class VulkanContext;
class GpuTimer;

struct VplGatherPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, const Buffer& views,
                const Buffer& vpls, const Buffer& surfels, const Image& output);
    void record(VkCommandBuffer cmd, const RenderTargets& targets, uint32_t vplCount, GpuTimer& timer) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
