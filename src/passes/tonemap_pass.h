// Exposure and tone mapping (Schneider 2013, chapter 5), three compute dispatches:
//   exposure: log-average luminance and luminance histogram of the HDR image, per block of
//             EXPOSURE_BLOCK_PIXELS pixels (exposure.comp), then over the blocks
//             (exposure_reduce.comp) -> LuminanceStats (trimmed range, key, adapted luminance,
//             exposure scale);
//   tonemap:  bloom (BloomPass, when on), scale, operator and display encode into the 8-bit
//             display image (or a debug view); Duiker's operator reads its film curve table.
// Inputs: hdr, depth, G-buffer and light buffers (debug views). Output: display (GENERAL).
#pragma once

#include <array>
#include <vector>

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct TonemapPass {
    Buffer stats;     // gpu::LuminanceStats, host-visible so the stats JSON can report it
    Buffer partials;  // one vec4 per exposure block: log sum, count, min, max
    Buffer histogram;  // LUMINANCE_HISTOGRAM_BINS counts of lit pixels by log2 luminance; zero between frames
    Buffer filmCurve;  // Duiker's table (lpv::loadFilmCurve / builtinFilmCurve), an R32F texel buffer
    uint32_t exposureBlocks = 0;
    ComputeProgram exposureProgram, exposureReduceProgram;
    ComputeProgram tonemapProgram;  // its layouts; the pipeline is per operator:
    std::array<VkPipeline, TONEMAP_OPERATOR_COUNT> operatorPipelines{};  // made on first use
    VkDescriptorSet exposureSet = VK_NULL_HANDLE, exposureReduceSet = VK_NULL_HANDLE, tonemapSet = VK_NULL_HANDLE;

    const Image* bloom = nullptr;  // the bloom pass's result (bindBloom)

    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets,
                const std::vector<float>& filmCurveTable);
    // The image the tone map adds as bloom (BloomPass::result(); a 1x1 placeholder without bloom).
    void bindBloom(VulkanContext& ctx, const Image& bloomImage, VkSampler linearSampler);
    // Makes the tone map's pipeline for operator `op` (TONEMAP_*) unless it exists; before a
    // frame that uses it.
    void prepareOperator(VulkanContext& ctx, uint32_t op);
    void recordExposure(const PassRecorder& rec, const FrameData& frame, const gpu::TonemapParams& params) const;
    void recordTonemap(const PassRecorder& rec, const FrameData& frame, const gpu::TonemapParams& params) const;
    void destroy(VulkanContext& ctx);
    gpu::LuminanceStats lastStats() const;
};

}  // namespace lpv
