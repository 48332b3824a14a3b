// Depth- and normal-aware blur of SSDO outputs (shaders/ssdo_blur.comp.glsl): a 5x5 footprint
// that weights the 16 interleave patterns equally, times the tangent-plane and normal weights of
// shaders/include/ssdo_filter.glsl, as two separable dispatches (horizontal into a scratch image,
// then vertical). One job blurs up to four images with one set of weights per dispatch (the
// weights cost more than the extra fetches).
// Inputs at entry: depth (D32 in DEPTH_READ_ONLY_OPTIMAL or R32F in SHADER_READ_ONLY_OPTIMAL),
// normal and source in SHADER_READ_ONLY_OPTIMAL, all at the SSDO resolution; unchanged at exit.
// Scratch and destination: RGBA16F of the same size, any layout at entry, SHADER_READ_ONLY_OPTIMAL
// at exit (scratch holds the horizontal pass).
#pragma once

#include <vector>

#include "ssdo/ssdo_targets.h"

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

// Filter parameters for r_max = radius: the plane weight reaches zero at radius / 4 from the
// centre's tangent plane, the normal weight is cos^8 (3 squarings). factor: the SSDO resolution
// factor (view.viewport holds the full size).
gpu::SsdoFilterParams ssdoFilterParamsFor(const gpu::ViewUniforms& view, float radius, uint32_t factor = 1);

struct SsdoBlurPass {
    static constexpr uint32_t kMaxImages = 4;
    struct Job {
        VkDescriptorSet horizontal = VK_NULL_HANDLE;  // sources -> scratch
        VkDescriptorSet vertical = VK_NULL_HANDLE;    // scratch -> destinations
        std::vector<const Image*> scratch;
        std::vector<const Image*> destinations;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxJobs = 2);
    // sources[i] is blurred into destinations[i] through scratch[i]; 1 to kMaxImages of each, all
    // the size of the depth.
    Job bind(VulkanContext& ctx, VkImageView depth, VkImageLayout depthLayout, VkImageView normal,
             const std::vector<const Image*>& sources, const std::vector<const Image*>& scratch,
             const std::vector<const Image*>& destinations) const;
    // Timer scope "ssdo_blur".
    void record(VkCommandBuffer cmd, const Job& job, const gpu::SsdoFilterParams& params, GpuTimer* timer = nullptr) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
