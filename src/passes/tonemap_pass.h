// Exposure and tone mapping (Schneider 2013, chapter 5), two compute dispatches:
//   exposure: log-average luminance of the HDR image -> LuminanceStats (exposure scale);
//   tonemap:  scale, operator and display encode into the 8-bit display image (or a debug view).
// Inputs: hdr, depth, G-buffer and light buffers (debug views). Output: display (GENERAL).
#pragma once

#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class VulkanContext;

struct TonemapPass {
    Buffer stats;  // gpu::LuminanceStats, host-visible so the stats JSON can report it
    VkDescriptorSetLayout exposureSetLayout = VK_NULL_HANDLE, tonemapSetLayout = VK_NULL_HANDLE;
    VkDescriptorSet exposureSet = VK_NULL_HANDLE, tonemapSet = VK_NULL_HANDLE;
    VkPipelineLayout exposureLayout = VK_NULL_HANDLE, tonemapLayout = VK_NULL_HANDLE;
    VkPipeline exposurePipeline = VK_NULL_HANDLE, tonemapPipeline = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets);
    void record(VkCommandBuffer cmd, const FrameData& frame, const gpu::TonemapParams& params) const;
    void destroy(VulkanContext& ctx);
    gpu::LuminanceStats lastStats() const;
};

}  // namespace lpv
