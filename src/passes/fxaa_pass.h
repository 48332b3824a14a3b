// Screen-space anti-aliasing (a post effect of the colour pipeline; docs/CONVENTIONS.md): FXAA
// on the display image after the tone map and grading, before film grain (grain is not an edge).
// The display image is copied to a scratch image, which shaders/fxaa.comp.glsl reads with whole-
// texel fetches (shaders/shared/fxaa.h, also the CPU reference lpv::fxaaImage) while it writes
// the display image. Input and output: display (GENERAL).
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

// The copy of the display image FXAA reads (made whether or not FXAA is on).
ImageDesc fxaaSourceDesc(uint32_t width, uint32_t height);

struct FxaaPass {
    ComputeProgram program;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    Image source;  // the display image as the tone map (and grading) left it

    void create(VulkanContext& ctx, const RenderTargets& targets);
    void record(const PassRecorder& rec, const FrameData& frame, const gpu::FxaaParams& params) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
