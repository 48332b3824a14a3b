// Depth- and normal-aware upsampling of low-resolution SSDO outputs to the full resolution
// (shaders/ssdo_upsample.comp.glsl): bilinear weights of the four low-resolution neighbours times
// the tangent-plane and normal weights against the full-resolution pixel, falling back to the
// neighbour nearest the pixel's plane. One job upsamples up to four images with one set of weights.
// Inputs: full-resolution depth (D32) and normal, the low-resolution depth (R32F) and normal of
// ssdo_downsample_pass, the low-resolution sources. Destinations: full-resolution RGBA16F.
#pragma once

#include <vector>

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoUpsamplePass {
    static constexpr uint32_t kMaxImages = 4;
    struct Job {
        VkDescriptorSet set = VK_NULL_HANDLE;
        std::vector<const Image*> destinations;
        PassIo io;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxJobs = 4);
    // sources[i] (low resolution) is upsampled into destinations[i]; 1 to kMaxImages pairs.
    Job bind(VulkanContext& ctx, const Image& depth, const Image& normal, const Image& lowDepth, const Image& lowNormal,
             const std::vector<const Image*>& sources, const std::vector<const Image*>& destinations) const;
    // params.factor is the resolution factor.
    void record(const PassRecorder& rec, const Job& job, const gpu::SsdoFilterParams& params) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
