// Reflective shadow maps (shaders/rsm.frag.glsl, Dachsbacher and Stamminger 2005, "Reflective shadow maps"): every spot and
// directional light's view into one layer of four colour arrays (position + surfel area, normal,
// reflected flux, albedo) with its own depth. Inputs: scene, FrameData::rsmViews, the lights
// buffer and the per-layer RsmLayerParams. Outputs: RsmTargets (colour and depth attachments).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/vk_resources.h"
#include "lpv_types.h"
#include "renderer/draw_geometry.h"

namespace lpv {

class PassRecorder;
class VulkanContext;
struct MemoryPlan;

constexpr VkFormat kRsmPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // world position, surfel area
constexpr VkFormat kRsmNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
// Float32: a texel's flux is E * A_texel, often below float16's normal range (6e-5).
constexpr VkFormat kRsmFluxFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kRsmAlbedoFormat = VK_FORMAT_R8G8B8A8_UNORM;  // linear albedo

struct RsmTargets {
    uint32_t resolution = 0, layers = 0;
    Image positionArea, normal, flux, albedo, depth;  // 2-D arrays, one layer per RSM light
    std::vector<VkImageView> layerViews[5];          // per image above, one 2-D view per layer

    uint64_t bytes() const;
};

// The five arrays of `layers` (at least one) RSMs of resolution^2; `key` (the config key that
// sets the resolution) goes into their names for error lines.
std::array<ImageDesc, 5> rsmImageDescs(uint32_t resolution, uint32_t layers, const std::string& key);
RsmTargets createRsmTargets(VulkanContext& ctx, uint32_t resolution, uint32_t layers,
                            const std::string& key = "lpv.rsm_resolution");
// Adds what createRsmTargets will allocate to `plan`.
void planRsmMemory(uint32_t resolution, uint32_t layers, const std::string& key, MemoryPlan& plan);
void destroyRsmTargets(VulkanContext& ctx, RsmTargets& targets);

struct RsmPass {
    GeometryPipelines pipelines;
    VkDescriptorSetLayout lightSetLayout = VK_NULL_HANDLE;
    VkDescriptorSet lightSet = VK_NULL_HANDLE;
    Buffer layerParams;  // host-visible RsmLayerParams per layer

    void create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const Buffer& lights, uint32_t layers);
    // Per frame, before recording: places the RSMs of `resolution` texels (renderer/light_setup's
    // buildRsmSetup), appends their views to `views`, uploads the layer parameters and fills
    // frame.rsmViews (without draws). Shared by the LPV and the VPL gather.
    void prepare(const Scene& scene, uint32_t resolution, bool snap, std::vector<gpu::ViewUniforms>& views,
                 FrameData& frame);
    void record(const PassRecorder& rec, const FrameData& frame, const RsmTargets& targets) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
