// LPV propagation (shaders/lpv_propagate.comp.glsl): N gather steps on one volume, as the CPU
// reference's propagate() (src/lpv/lpv_reference.h): step k reads propagation[(k - 1) % 2],
// writes propagation[k % 2] and adds it to accumulated (which injection set to step 0). Step k
// applies the geometry volume's occlusion (and, with bounces, its reflectance) only when
// k >= occlusionFromStep. One dispatch per step,
// each ordered after the one before by its declared buffer uses. A volume with self-exclusion bins (LpvVolume::bins) propagates
// every bin in the same dispatch, as the reference's propagateBins().
#pragma once

#include <array>

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "lpv/lpv_reference.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct LpvPropagatePass {
    // sets[i] reads propagation[i] and writes propagation[1 - i].
    struct Bindings {
        std::array<VkDescriptorSet, 2> sets{};
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;

    // maxVolumes: how many bind() calls (one per cascade).
    void create(VulkanContext& ctx, uint32_t maxVolumes = 8);
    Bindings bind(VulkanContext& ctx, const LpvVolume& volume) const;
    // Records `steps` steps. bounces: re-emit blocked light with the volume's reflectance (on the
    // steps that apply occlusion). propagation: the kernel (gpu::LPV_PROPAGATION_*).
    void record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings, int steps,
                int occlusionFromStep = 2, bool bounces = false, int propagation = kDefaultPropagation) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
