#include "renderer/render_targets.h"

#include <algorithm>
#include <string>

#include "core/vk_check.h"
#include "core/vk_context.h"
#include "renderer/memory_plan.h"

namespace lpv {

namespace {

// The screen-sized targets, one row each: created, counted and destroyed from this table.
struct ScreenTarget {
    Image RenderTargets::*image;
    VkFormat format;
    VkImageUsageFlags usage;
};
constexpr VkImageUsageFlags kColor = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
constexpr ScreenTarget kScreenTargets[] = {
    {&RenderTargets::depth, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT},
    {&RenderTargets::normalSpecPower, kNormalFormat, kColor},
    {&RenderTargets::albedo, kAlbedoFormat, kColor},
    {&RenderTargets::specularRoughness, kSpecularFormat, kColor},
    {&RenderTargets::diffuseLight, kLightFormat, kColor},
    {&RenderTargets::specularLight, kLightFormat, kColor},
    {&RenderTargets::hdr, kHdrFormat, kColor},
    {&RenderTargets::display, kDisplayFormat, VK_IMAGE_USAGE_STORAGE_BIT},
    {&RenderTargets::indirectLight, kLightFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT},
    {&RenderTargets::indirectRadiance, kHdrFormat, kColor},
};

ImageDesc screenTargetDesc(const ScreenTarget& target, uint32_t width, uint32_t height) {
    return ImageDesc{.format = target.format,
                     .extent = {width, height, 1},
                     .usage = target.usage | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     .name = "a " + std::to_string(width) + "x" + std::to_string(height) +
                             " render target (render.width x render.height)"};
}

// Without lights of a kind, its array is a 1x1 placeholder that the shaders bind and never read.
ImageDesc shadowMapDesc(uint32_t shadowLayers, uint32_t resolution) {
    if (shadowLayers == 0) resolution = 1;
    return ImageDesc{.format = kDepthFormat,
                     .extent = {resolution, resolution, 1},
                     .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                     .layers = std::max(shadowLayers, 1u),
                     .viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                     .name = "the shadow maps (" + std::to_string(shadowLayers) + " spot and directional light layers of " +
                             std::to_string(resolution) + "^2, shadow.resolution)"};
}

ImageDesc pointShadowMapDesc(uint32_t pointLights, uint32_t resolution) {
    if (pointLights == 0) resolution = 1;
    return ImageDesc{.format = kDepthFormat,
                     .extent = {resolution, resolution, 1},
                     .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                     .layers = std::max(pointLights, 1u) * 6,
                     .viewType = VK_IMAGE_VIEW_TYPE_CUBE_ARRAY,
                     .flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT,
                     .name = "the point-light shadow cube maps (" + std::to_string(pointLights) + " point lights x 6 faces of " +
                             std::to_string(resolution) + "^2, shadow.point_resolution)"};
}

}  // namespace

RenderTargets createRenderTargets(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t shadowLayers,
                                  uint32_t shadowResolution, uint32_t pointLights, uint32_t pointResolution) {
    RenderTargets t;
    t.width = width;
    t.height = height;
    for (const ScreenTarget& target : kScreenTargets) t.*target.image = createImage(ctx, screenTargetDesc(target, width, height));
    t.shadowMaps = createImage(ctx, shadowMapDesc(shadowLayers, shadowResolution));
    for (uint32_t i = 0; i < t.shadowMaps.layers; ++i)
        t.shadowLayerViews.push_back(createImageView(ctx, t.shadowMaps, VK_IMAGE_VIEW_TYPE_2D, i, 1));
    t.pointShadowMaps = createImage(ctx, pointShadowMapDesc(pointLights, pointResolution));
    for (uint32_t i = 0; i < t.pointShadowMaps.layers; ++i)
        t.pointShadowLayerViews.push_back(createImageView(ctx, t.pointShadowMaps, VK_IMAGE_VIEW_TYPE_2D, i, 1));
    t.pointSampler = createClampSampler(ctx, false);
    t.shadowSampler = createClampSampler(ctx, true);
    return t;
}

void planRenderTargetMemory(uint32_t width, uint32_t height, uint32_t shadowLayers, uint32_t shadowResolution,
                            uint32_t pointLights, uint32_t pointResolution, MemoryPlan& plan) {
    std::vector<ImageDesc> screen;
    for (const ScreenTarget& target : kScreenTargets) screen.push_back(screenTargetDesc(target, width, height));
    plan.addImages(std::to_string(screen.size()) + " render targets of " + std::to_string(width) + "x" + std::to_string(height) +
                       " (render.width x render.height)",
                   screen);
    plan.addImage(shadowMapDesc(shadowLayers, shadowResolution));
    plan.addImage(pointShadowMapDesc(pointLights, pointResolution));
}

void destroyRenderTargets(VulkanContext& ctx, RenderTargets& t) {
    for (VkImageView v : t.shadowLayerViews) vkDestroyImageView(ctx.device, v, nullptr);
    for (VkImageView v : t.pointShadowLayerViews) vkDestroyImageView(ctx.device, v, nullptr);
    for (const ScreenTarget& target : kScreenTargets) destroyImage(ctx, t.*target.image);
    destroyImage(ctx, t.shadowMaps);
    destroyImage(ctx, t.pointShadowMaps);
    vkDestroySampler(ctx.device, t.pointSampler, nullptr);
    vkDestroySampler(ctx.device, t.shadowSampler, nullptr);
    t = {};
}

uint64_t renderTargetBytes(const RenderTargets& t) {
    uint64_t total = t.shadowMaps.memoryBytes + t.pointShadowMaps.memoryBytes;
    for (const ScreenTarget& target : kScreenTargets) total += (t.*target.image).memoryBytes;
    return total;
}

}  // namespace lpv
