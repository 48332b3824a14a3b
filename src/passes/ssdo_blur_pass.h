// Depth- and normal-aware blur of SSDO outputs (shaders/ssdo_blur.comp.glsl): a 5x5 footprint
// that weights the 16 interleave patterns equally, times the tangent-plane and normal weights of
// shaders/include/ssdo_filter.glsl. One descriptor set per (source, destination) pair.
// Inputs at entry: depth (D32 in DEPTH_READ_ONLY_OPTIMAL or R32F in SHADER_READ_ONLY_OPTIMAL),
// normal and source in SHADER_READ_ONLY_OPTIMAL, all at the SSDO resolution; unchanged at exit.
// Destination: RGBA16F of the same size, any layout at entry, SHADER_READ_ONLY_OPTIMAL at exit.
#pragma once

#include <vector>

#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

// Filter parameters for r_max = radius: the plane weight reaches zero at radius / 4 from the
// centre's tangent plane, the normal weight is cos^8.
gpu::SsdoFilterParams ssdoFilterParamsFor(const gpu::ViewUniforms& view, float radius, uint32_t factor = 1);

struct SsdoBlurPass {
    struct Job {
        VkDescriptorSet set = VK_NULL_HANDLE;
        const Image* destination = nullptr;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxJobs = 16);
    Job bind(VulkanContext& ctx, VkImageView depth, VkImageLayout depthLayout, VkImageView normal, const Image& source,
             const Image& destination) const;
    // All jobs inside one timer scope "ssdo_blur".
    void record(VkCommandBuffer cmd, const std::vector<Job>& jobs, const gpu::SsdoFilterParams& params,
                GpuTimer* timer = nullptr) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
