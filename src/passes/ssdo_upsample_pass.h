// Depth- and normal-aware upsampling of low-resolution SSDO outputs to the full resolution
// (shaders/ssdo_upsample.comp.glsl): bilinear weights of the four low-resolution neighbours times
// the tangent-plane and normal weights against the full-resolution pixel, falling back to the
// neighbour nearest the pixel's plane. One descriptor set per (source, destination) pair.
// Inputs at entry: full-resolution depth (D32, DEPTH_READ_ONLY_OPTIMAL) and normal, the
// low-resolution depth (R32F) and normal of ssdo_downsample_pass, the low-resolution source, all
// but the depth in SHADER_READ_ONLY_OPTIMAL; unchanged at exit. Destination: full-resolution
// RGBA16F, any layout at entry, SHADER_READ_ONLY_OPTIMAL at exit.
#pragma once

#include <vector>

#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct SsdoUpsamplePass {
    struct Job {
        VkDescriptorSet set = VK_NULL_HANDLE;
        const Image* destination = nullptr;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxJobs = 8);
    Job bind(VulkanContext& ctx, VkImageView depth, VkImageView normal, const Image& lowDepth, const Image& lowNormal,
             const Image& source, const Image& destination) const;
    // All jobs inside one timer scope "ssdo_upsample"; params.factor is the resolution factor.
    void record(VkCommandBuffer cmd, const std::vector<Job>& jobs, const gpu::SsdoFilterParams& params,
                GpuTimer* timer = nullptr) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
