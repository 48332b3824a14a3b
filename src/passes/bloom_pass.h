// Bloom (a post effect of the colour pipeline; docs/CONVENTIONS.md): after the exposure, the HDR
// image's bright pass (exposure-scaled luminance above post.bloom_threshold) goes down a chain
// of half-size levels (2x2 means, shaders/bloom_downsample.comp.glsl) and back up (each level
// plus the bilinearly filtered coarser one, shaders/bloom_upsample.comp.glsl); the tone-mapping
// pass adds the first level, divided by the level count, times post.bloom_intensity.
// Inputs: hdr, the luminance stats. Output: levels[0] (GENERAL), read by the tone map.
#pragma once

#include <vector>

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

// The levels BloomPass::create makes for a width x height frame: levelCount halvings, or one
// 1x1 placeholder without bloom.
std::vector<ImageDesc> bloomLevelDescs(uint32_t width, uint32_t height, uint32_t levelCount);

struct BloomPass {
    // Level i: ceil(w / 2^(i+1)) x ceil(h / 2^(i+1)), RGBA16F. Without bloom one 1x1 level, so
    // that the tone map always has an image to bind.
    std::vector<Image> levels;
    ComputeProgram downsampleProgram, upsampleProgram;
    std::vector<VkDescriptorSet> downsampleSets, upsampleSets;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkSampler linearSampler = VK_NULL_HANDLE;

    // `levelCount` 0: no bloom (the 1x1 placeholder, nothing recorded).
    void create(VulkanContext& ctx, const RenderTargets& targets, const Buffer& stats, uint32_t levelCount);
    void record(const PassRecorder& rec, const FrameData& frame, const Buffer& stats, float threshold) const;
    void destroy(VulkanContext& ctx);
    bool enabled() const { return !downsampleSets.empty(); }
    const Image& result() const { return levels.front(); }
};

}  // namespace lpv
