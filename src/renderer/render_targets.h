// Every image the frame writes, sized for one output resolution and one light set. Images start
// in UNDEFINED layout; each pass declares the layout it needs (core/resource_sync.h), and the
// renderer's ResourceSync transitions them.
#pragma once

#include <vector>

#include "core/vk_resources.h"

namespace lpv {

class VulkanContext;
struct MemoryPlan;

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // world normal xyz, specular power w
// The material targets are half floats, not 8-bit sRGB: compose multiplies the light by them, and
// 8 bits cost the analytic oracles 0.6 % (albedo 0.5 read back as 0.497; a 0.04 specular colour
// as 0.0405).
constexpr VkFormat kAlbedoFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // diffuse albedo, a: GBUFFER_*
constexpr VkFormat kSpecularFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // specular colour, roughness in a
constexpr VkFormat kLightFormat = VK_FORMAT_R16G16B16A16_SFLOAT;   // HDR light buffers (Schneider 2013: two RGBA16F)
constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;     // linear scene radiance
constexpr VkFormat kDisplayFormat = VK_FORMAT_R8G8B8A8_UNORM;      // display-encoded output

struct RenderTargets {
    uint32_t width = 0, height = 0;
    Image depth;
    Image normalSpecPower;
    Image albedo;
    Image specularRoughness;  // the material's specular colour and roughness, for compose
    Image diffuseLight;
    Image specularLight;
    Image hdr;
    Image display;
    // Global illumination: the GI technique's irradiance / pi (like diffuseLight; kept apart so
    // that the indirect AOV is exact), zero without GI (the renderer clears it once); and
    // the compose pass's second output, albedo * indirectLight: the indirect radiance AOV.
    Image indirectLight;
    Image indirectRadiance;

    Image shadowMaps;      // 2-D array, one layer per spot/directional light (at least one)
    Image pointShadowMaps; // cube array, six layers per point light (at least one cube)
    std::vector<VkImageView> shadowLayerViews;       // one 2-D view per layer, for rendering
    std::vector<VkImageView> pointShadowLayerViews;  // one 2-D view per cube face, for rendering
    VkSampler pointSampler = VK_NULL_HANDLE;   // nearest, clamp: texelFetch-style reads
    VkSampler shadowSampler = VK_NULL_HANDLE;  // depth compare LESS_OR_EQUAL, bilinear (hardware PCF)
};

RenderTargets createRenderTargets(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t shadowLayers,
                                  uint32_t shadowResolution, uint32_t pointLights, uint32_t pointResolution);
void destroyRenderTargets(VulkanContext& ctx, RenderTargets& targets);

// Adds what createRenderTargets with the same arguments will allocate to `plan`.
void planRenderTargetMemory(uint32_t width, uint32_t height, uint32_t shadowLayers, uint32_t shadowResolution,
                            uint32_t pointLights, uint32_t pointResolution, MemoryPlan& plan);

// Bytes of GPU memory held by the targets (for the stats JSON).
uint64_t renderTargetBytes(const RenderTargets& targets);

}  // namespace lpv
