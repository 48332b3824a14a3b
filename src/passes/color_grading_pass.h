// Colour grading (a post effect of the colour pipeline; docs/CONVENTIONS.md), after the tone map
// on the display image: table A (post.grading_lut, identity without one) blended towards table B
// (post.grading_lut_b) by post.grading_blend, then levels, shaders/color_grading.comp.glsl. The
// tables are RGBA32F texel buffers read with a trilinear lookup written out in the shader (exact
// against the CPU reference lpv::gradeColor; a hardware filter's few fraction bits would not be).
// Input and output: display (GENERAL, in place).
#pragma once

#include "color/color_grading.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct ColorGradingPass {
    ComputeProgram program;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    Buffer lutA, lutB;  // lutB: a one-entry placeholder without a second table

    void create(VulkanContext& ctx, const RenderTargets& targets, const GradingLuts& luts);
    void record(const PassRecorder& rec, const FrameData& frame, const gpu::ColorGradingParams& params) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
