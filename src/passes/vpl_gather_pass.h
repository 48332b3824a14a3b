// Brute-force VPL gather (shaders/vpl_gather.comp.glsl): every VPL to every pixel, no visibility,
// as irradiance / pi into an RGBA16F storage image (RenderTargets::indirectLight).
// Inputs: G-buffer depth and normal, the views buffer, the VPL and surfel buffers that
// LpvExtractPass fills (the surfel of record i gives VPL i its area).
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/render_targets.h"

namespace lpv {

class VulkanContext;
class PassRecorder;

struct VplGatherPass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    PassIo io;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, const Buffer& views,
                const Buffer& vpls, const Buffer& surfels, const Image& output);
    void record(const PassRecorder& rec, const RenderTargets& targets, uint32_t vplCount) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
