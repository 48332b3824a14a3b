// GPU images of the SSDO chain (src/passes/ssdo_*_pass): the downsampled G-buffer, the SSDO
// outputs at the SSDO resolution, their blurred copies, and the full-resolution upsampled results.
// All colour images are RGBA16F with STORAGE | SAMPLED | TRANSFER_SRC usage; the low-resolution
// depth is R32F (farthest depth of each block, the same z/w values as the D32 depth buffer).
//
// Chain, and where each image is written:
//   factor > 1: ssdo_downsample   G-buffer        -> depth, normal, light, albedo (low)
//               ssdo / ssao       (low) G-buffer  -> raw[]
//               ssdo_blur         raw[]           -> scratch[] -> blurred[]   (when blur is on)
//   factor > 1: ssdo_upsample     blurred[]/raw[] -> full[]
// result(i) is the image the frame should read for output i.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vk_resources.h"

namespace lpv {

class VulkanContext;

constexpr VkFormat kSsdoFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kSsdoDepthFormat = VK_FORMAT_R32_SFLOAT;

// Outputs of the SSDO pass, in binding order (ssdo.comp.glsl states their contents).
enum SsdoOutput : uint32_t { kSsdoGi = 0, kSsdoDirect = 1, kSsdoBounce = 2, kSsdoBentCone = 3, kSsdoOutputCount = 4 };

struct SsdoTargets {
    uint32_t width = 0, height = 0;        // full resolution
    uint32_t factor = 1;                   // 1 full, 2 half, 4 quarter
    uint32_t lowWidth = 0, lowHeight = 0;  // ceil(size / factor)
    bool blur = true;
    Image depth, normal, light, albedo;  // factor > 1 only
    std::array<Image, kSsdoOutputCount> raw;
    std::array<Image, kSsdoOutputCount> scratch;  // blur only: the horizontal pass
    std::array<Image, kSsdoOutputCount> blurred;  // blur only
    std::array<Image, kSsdoOutputCount> full;     // factor > 1 only

    const Image& atSsdoResolution(uint32_t output) const { return blur ? blurred[output] : raw[output]; }
    const Image& result(uint32_t output) const { return factor > 1 ? full[output] : atSsdoResolution(output); }
};

// factor must be 1, 2 or 4 (throws std::invalid_argument otherwise: the config validates it).
SsdoTargets createSsdoTargets(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t factor, bool blur);
// Only the downsampled G-buffer (depth, normal, light, albedo) of a factor > 1 chain, for another
// pass that runs at that resolution (the LPV resolve at lpv.resolve_resolution).
SsdoTargets createDownsampledGbuffer(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t factor);
void destroySsdoTargets(VulkanContext& ctx, SsdoTargets& targets);
uint64_t ssdoTargetBytes(const SsdoTargets& targets);
// What createSsdoTargets (or with gbufferOnly, createDownsampledGbuffer) will allocate.
uint64_t plannedSsdoTargetBytes(uint32_t width, uint32_t height, uint32_t factor, bool blur, bool gbufferOnly = false);

// Fills the sampler array `sourceBinding` and the storage-image array `destinationBinding`
// (`slots` elements each) of a filter set; slots past sources.size() repeat the first pair (they
// are bound because the layout has them, and the shader neither reads nor writes them).
void writeImageArrays(VulkanContext& ctx, VkDescriptorSet set, uint32_t sourceBinding, uint32_t destinationBinding,
                      VkSampler sampler, const std::vector<const Image*>& sources,
                      const std::vector<const Image*>& destinations, uint32_t slots);

}  // namespace lpv
