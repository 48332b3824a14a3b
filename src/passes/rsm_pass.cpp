#include "passes/rsm_pass.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/resource_sync.h"
#include "renderer/light_setup.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "renderer/memory_plan.h"
#include "renderer/render_targets.h"

namespace lpv {

namespace {

constexpr VkFormat kColorFormats[4] = {kRsmPositionFormat, kRsmNormalFormat, kRsmFluxFormat, kRsmAlbedoFormat};

std::array<const Image*, 4> colorImages(const RsmTargets& t) { return {&t.positionArea, &t.normal, &t.flux, &t.albedo}; }

}  // namespace

std::array<ImageDesc, 5> rsmImageDescs(uint32_t resolution, uint32_t layers, const std::string& key) {
    std::array<ImageDesc, 5> descs;
    for (int i = 0; i < 5; ++i) {
        const bool depth = i == 4;
        descs[i] = ImageDesc{.format = depth ? kDepthFormat : kColorFormats[i],
                             .extent = {resolution, resolution, 1},
                             .usage = VkImageUsageFlags(depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT
                                                              : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) |
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             .layers = std::max(layers, 1u),
                             .viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                             .name = "the reflective shadow maps (" + std::to_string(std::max(layers, 1u)) +
                                     " light layers of " + std::to_string(resolution) + "^2, " + key + ")"};
    }
    return descs;
}

uint64_t RsmTargets::bytes() const {
    uint64_t total = 0;
    for (const Image* image : {&positionArea, &normal, &flux, &albedo, &depth}) total += image->memoryBytes;
    return total;
}

RsmTargets createRsmTargets(VulkanContext& ctx, uint32_t resolution, uint32_t layers, const std::string& key) {
    RsmTargets t;
    t.resolution = resolution;
    t.layers = std::max(layers, 1u);
    Image* images[5] = {&t.positionArea, &t.normal, &t.flux, &t.albedo, &t.depth};
    const std::array<ImageDesc, 5> descs = rsmImageDescs(resolution, layers, key);
    for (int i = 0; i < 5; ++i) {
        *images[i] = createImage(ctx, descs[i]);
        for (uint32_t layer = 0; layer < t.layers; ++layer)
            t.layerViews[i].push_back(createImageView(ctx, *images[i], VK_IMAGE_VIEW_TYPE_2D, layer, 1));
    }
    return t;
}

void planRsmMemory(uint32_t resolution, uint32_t layers, const std::string& key, MemoryPlan& plan) {
    const std::array<ImageDesc, 5> descs = rsmImageDescs(resolution, layers, key);
    plan.addImages(descs[0].name, {descs.begin(), descs.end()});
}

void destroyRsmTargets(VulkanContext& ctx, RsmTargets& t) {
    for (auto& views : t.layerViews)
        for (VkImageView v : views) vkDestroyImageView(ctx.device, v, nullptr);
    for (Image* image : {&t.positionArea, &t.normal, &t.flux, &t.albedo, &t.depth}) destroyImage(ctx, *image);
    t = {};
}

void RsmPass::create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const Buffer& lights, uint32_t layers) {
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    lightSetLayout = createSetLayout(ctx, {{0, storage, VK_SHADER_STAGE_FRAGMENT_BIT}, {1, storage, VK_SHADER_STAGE_FRAGMENT_BIT}});
    lightSet = allocateSet(ctx, pool, lightSetLayout);
    layerParams = createBuffer(ctx, std::max(layers, 1u) * sizeof(gpu::RsmLayerParams), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    writeBufferDescriptor(ctx, lightSet, 0, storage, lights.buffer);
    writeBufferDescriptor(ctx, lightSet, 1, storage, layerParams.buffer);
    // Two-sided like the shadow casters: the light sees whichever side faces it.
    pipelines = createGeometryPipelines(ctx, scene,
                                        GraphicsPipelineDesc{.vertexShader = "geometry.vert",
                                                             .fragmentShader = "rsm.frag",
                                                             .colorFormats = {std::begin(kColorFormats), std::end(kColorFormats)},
                                                             .depthFormat = kDepthFormat,
                                                             .depthTest = true,
                                                             .depthWrite = true,
                                                             .depthCompare = VK_COMPARE_OP_LESS},
                                        lightSetLayout, false);
}

void RsmPass::prepare(const Scene& scene, uint32_t resolution, bool snap, std::vector<gpu::ViewUniforms>& views,
                      FrameData& frame) {
    RsmSetup rsm = buildRsmSetup(scene, resolution, uint32_t(views.size()), snap);
    views.insert(views.end(), rsm.views.begin(), rsm.views.end());
    if (!rsm.layers.empty())
        std::memcpy(layerParams.mapped, rsm.layers.data(), rsm.layers.size() * sizeof(gpu::RsmLayerParams));
    frame.rsmViews = std::move(rsm.rsmViews);
}

void RsmPass::record(const PassRecorder& rec, const FrameData& frame, const RsmTargets& t) const {
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.positionArea, uses::kColorAttachment},
             {&t.normal, uses::kColorAttachment},
             {&t.flux, uses::kColorAttachment},
             {&t.albedo, uses::kColorAttachment},
             {&t.depth, uses::kDepthAttachment}});
    for (const RsmView& view : frame.rsmViews) {
        VkRenderingAttachmentInfo colors[4];
        for (int i = 0; i < 4; ++i) {
            colors[i] = colorAttachment(*colorImages(t)[i], true);
            colors[i].imageView = t.layerViews[i][view.layer];
        }
        VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                        .imageView = t.layerViews[4][view.layer],
                                        .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        .storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                        .clearValue = {.depthStencil = {1.0f, 0}}};
        VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                  .renderArea = {{0, 0}, {t.resolution, t.resolution}},
                                  .layerCount = 1,
                                  .colorAttachmentCount = 4,
                                  .pColorAttachments = colors,
                                  .pDepthAttachment = &depth};
        vkCmdBeginRendering(cmd, &rendering);
        setViewportAndScissor(cmd, t.resolution, t.resolution);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 2, 1, &lightSet, 0, nullptr);
        drawGeometry(cmd, frame, pipelines, view.draws, view.viewIndex, view.layer);
        vkCmdEndRendering(cmd);
    }
}

void RsmPass::destroy(VulkanContext& ctx) {
    destroyGeometryPipelines(ctx, pipelines);
    vkDestroyDescriptorSetLayout(ctx.device, lightSetLayout, nullptr);
    destroyBuffer(ctx, layerParams);
    pipelines = {};
}

}  // namespace lpv
