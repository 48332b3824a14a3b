// Film grain (a post effect of the colour pipeline; docs/CONVENTIONS.md): per-pixel uniform noise
// of amplitude post.grain_strength added to the tone-mapped display image, from a hash of the
// pixel and a seed (post.grain_seed, or a new seed every frame), shaders/film_grain.comp.glsl.
// Input and output: display (GENERAL, in place).
#pragma once

#include "core/vk_pipeline.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct FilmGrainPass {
    ComputeProgram program;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, const RenderTargets& targets);
    void record(const PassRecorder& rec, const FrameData& frame, uint32_t seed, float strength) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
