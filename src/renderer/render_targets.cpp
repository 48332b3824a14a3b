#include "renderer/render_targets.h"

#include <algorithm>

#include "core/vk_check.h"
#include "core/vk_context.h"

namespace lpv {

namespace {

Image createTarget(VulkanContext& ctx, VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage) {
    return createImage(ctx, ImageDesc{.format = format,
                                      .extent = {width, height, 1},
                                      .usage = usage | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                      .name = "a " + std::to_string(width) + "x" + std::to_string(height) +
                                              " render target (render.width x render.height)"});
}

uint64_t bytesPerTexel(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
        default: return 4;
    }
}

uint64_t imageBytes(const Image& image) {
    return uint64_t(image.extent.width) * image.extent.height * image.extent.depth * image.layers * bytesPerTexel(image.format);
}

}  // namespace

RenderTargets createRenderTargets(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t shadowLayers,
                                  uint32_t shadowResolution, uint32_t pointLights, uint32_t pointResolution) {
    RenderTargets t;
    t.width = width;
    t.height = height;
    const VkImageUsageFlags color = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    t.depth = createTarget(ctx, kDepthFormat, width, height, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    t.normalSpecPower = createTarget(ctx, kNormalFormat, width, height, color);
    t.albedo = createTarget(ctx, kAlbedoFormat, width, height, color);
    t.diffuseLight = createTarget(ctx, kLightFormat, width, height, color);
    t.specularLight = createTarget(ctx, kLightFormat, width, height, color);
    t.hdr = createTarget(ctx, kHdrFormat, width, height, color);
    t.display = createTarget(ctx, kDisplayFormat, width, height, VK_IMAGE_USAGE_STORAGE_BIT);
    t.indirectLight = createTarget(ctx, kLightFormat, width, height, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    t.indirectRadiance = createTarget(ctx, kHdrFormat, width, height, color);

    uint32_t layers = std::max(shadowLayers, 1u);
    t.shadowMaps = createImage(ctx, ImageDesc{.format = kDepthFormat,
                                              .extent = {shadowResolution, shadowResolution, 1},
                                              .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                              .layers = layers,
                                              .viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                                              .name = "the shadow maps (" + std::to_string(shadowLayers) +
                                                      " spot and directional light layers of " +
                                                      std::to_string(shadowResolution) + "^2, shadow.resolution)"});
    for (uint32_t i = 0; i < layers; ++i)
        t.shadowLayerViews.push_back(createImageView(ctx, t.shadowMaps, VK_IMAGE_VIEW_TYPE_2D, i, 1));
    uint32_t cubes = std::max(pointLights, 1u);
    t.pointShadowMaps = createImage(ctx, ImageDesc{.format = kDepthFormat,
                                                   .extent = {pointResolution, pointResolution, 1},
                                                   .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                                   .layers = cubes * 6,
                                                   .viewType = VK_IMAGE_VIEW_TYPE_CUBE_ARRAY,
                                                   .flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT,
                                                   .name = "the point-light shadow cube maps (" + std::to_string(pointLights) +
                                                           " point lights x 6 faces of " + std::to_string(pointResolution) +
                                                           "^2, shadow.point_resolution)"});
    for (uint32_t i = 0; i < cubes * 6; ++i)
        t.pointShadowLayerViews.push_back(createImageView(ctx, t.pointShadowMaps, VK_IMAGE_VIEW_TYPE_2D, i, 1));
    t.pointSampler = createClampSampler(ctx, false);
    t.shadowSampler = createClampSampler(ctx, true);
    return t;
}

void destroyRenderTargets(VulkanContext& ctx, RenderTargets& t) {
    for (VkImageView v : t.shadowLayerViews) vkDestroyImageView(ctx.device, v, nullptr);
    for (VkImageView v : t.pointShadowLayerViews) vkDestroyImageView(ctx.device, v, nullptr);
    for (Image* image : {&t.depth, &t.normalSpecPower, &t.albedo, &t.diffuseLight, &t.specularLight, &t.hdr, &t.display,
                         &t.indirectLight, &t.indirectRadiance, &t.shadowMaps, &t.pointShadowMaps})
        destroyImage(ctx, *image);
    vkDestroySampler(ctx.device, t.pointSampler, nullptr);
    vkDestroySampler(ctx.device, t.shadowSampler, nullptr);
    t = {};
}

uint64_t renderTargetBytes(const RenderTargets& t) {
    uint64_t total = 0;
    for (const Image* image : {&t.depth, &t.normalSpecPower, &t.albedo, &t.diffuseLight, &t.specularLight, &t.hdr,
                               &t.display, &t.indirectLight, &t.indirectRadiance, &t.shadowMaps, &t.pointShadowMaps})
        total += imageBytes(*image);
    return total;
}

}  // namespace lpv
