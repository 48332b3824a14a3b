#include "passes/gbuffer_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void GBufferPass::create(VulkanContext& ctx, const GpuScene& scene) {
    pipelines = createGeometryPipelines(ctx, scene,
                                        GraphicsPipelineDesc{.vertexShader = "geometry.vert",
                                                             .fragmentShader = "gbuffer.frag",
                                                             .colorFormats = {kNormalFormat, kAlbedoFormat, kSpecularFormat},
                                                             .depthFormat = kDepthFormat,
                                                             .depthTest = true,
                                                             .depthWrite = true,
                                                             .depthCompare = VK_COMPARE_OP_LESS},
                                        VK_NULL_HANDLE, true, /*pointsAndLines=*/true);
}

void GBufferPass::record(const PassRecorder& rec, const FrameData& frame) const {
    RenderTargets& t = *frame.targets;
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.normalSpecPower, uses::kColorAttachment},
             {&t.albedo, uses::kColorAttachment},
             {&t.specularRoughness, uses::kColorAttachment},
             {&t.depth, uses::kDepthAttachment}});
    VkRenderingAttachmentInfo colors[3] = {colorAttachment(t.normalSpecPower, true), colorAttachment(t.albedo, true),
                                           colorAttachment(t.specularRoughness, true)};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = t.depth.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .clearValue = {.depthStencil = {1.0f, 0}}};
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, {t.width, t.height}},
                              .layerCount = 1,
                              .colorAttachmentCount = 3,
                              .pColorAttachments = colors,
                              .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &rendering);
    setViewportAndScissor(cmd, t.width, t.height);
    drawGeometry(cmd, frame, pipelines, frame.cameraDraws, 0);
    vkCmdEndRendering(cmd);
}

void GBufferPass::destroy(VulkanContext& ctx) { destroyGeometryPipelines(ctx, pipelines); }

}  // namespace lpv
