// Depth- and normal-aware blur of SSDO outputs (shaders/ssdo_blur.comp.glsl): a 5x5 footprint
// that weights the 16 interleave patterns equally, times the tangent-plane and normal weights of
// shaders/include/ssdo_filter.glsl, as two separable dispatches (horizontal into a scratch image,
// then vertical). One job blurs up to four images with one set of weights per dispatch (the
// weights cost more than the extra fetches).
// Inputs: depth (D32 or R32F), normal and sources, all at the SSDO resolution. Scratch and
// destination: RGBA16F of the same size (scratch holds the horizontal pass).
#pragma once

#include <vector>

#include "ssdo/ssdo_targets.h"

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class PassRecorder;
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
        PassIo horizontalIo, verticalIo;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, uint32_t maxJobs = 2);
    // sources[i] is blurred into destinations[i] through scratch[i]; 1 to kMaxImages of each, all
    // the size of the depth.
    Job bind(VulkanContext& ctx, const Image& depth, const Image& normal, const std::vector<const Image*>& sources,
             const std::vector<const Image*>& scratch, const std::vector<const Image*>& destinations) const;
    void record(const PassRecorder& rec, const Job& job, const gpu::SsdoFilterParams& params) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
