// LPV propagation (shaders/include/lpv_propagate.glsl, one wrapper per storage format:
// lpv_propagate.comp.glsl, lpv_propagate_rgba16f.comp.glsl): N gather steps on one volume, as the CPU
// reference's propagate() (src/lpv/lpv_reference.h): step k reads propagation[(k - 1) % 2],
// writes propagation[k % 2] and adds it to accumulated (which injection set to step 0). Step k
// applies the geometry volume's occlusion only when k >= occlusionFromStep. One dispatch per step,
// a memory barrier between steps.
#pragma once

#include <array>

#include "core/vk_resources.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct LpvPropagatePass {
    // sets[i] reads propagation[i] and writes propagation[1 - i].
    struct Bindings {
        std::array<VkDescriptorSet, 2> sets{};
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipelineRgba32f = VK_NULL_HANDLE;  // lpv_propagate.comp
    VkPipeline pipelineRgba16f = VK_NULL_HANDLE;  // lpv_propagate_rgba16f.comp
    VkSampler pointSampler = VK_NULL_HANDLE;      // geometry texelFetch only; no filtering

    // maxVolumes: how many bind() calls (one per cascade).
    void create(VulkanContext& ctx, uint32_t maxVolumes = 8);
    Bindings bind(VulkanContext& ctx, const LpvVolume& volume) const;
    // Records `steps` steps. Timer scope "lpv_propagate": one around all steps, or one per step
    // when timeEachStep (the timer's median is then the per-step time).
    void record(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings, int steps,
                int occlusionFromStep = 2, GpuTimer* timer = nullptr, bool timeEachStep = false) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
