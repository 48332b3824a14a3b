#include "passes/shadow_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void ShadowPass::create(VulkanContext& ctx, const GpuScene& scene) {
    // Casters are drawn two-sided: culling either face lets light leak through thin or open geometry.
    GraphicsPipelineDesc desc{.vertexShader = "shadow.vert",
                              .fragmentShader = "shadow.frag",
                              .depthFormat = kDepthFormat,
                              .depthTest = true,
                              .depthWrite = true,
                              .depthCompare = VK_COMPARE_OP_LESS,
                              .depthBias = true};
    pipelines = createGeometryPipelines(ctx, scene, desc, VK_NULL_HANDLE, false);
    // Opaque casters need no fragment shader: without the alpha test's discard the rasterizer
    // only writes depth (docs/BENCHMARKS.md, "Depth-only shadow casters").
    desc.fragmentShader = "";
    desc.layout = pipelines.layout;
    pipelines.unmasked = createGraphicsPipeline(ctx, desc);
}

void ShadowPass::record(const PassRecorder& rec, const FrameData& frame) const {
    RenderTargets& t = *frame.targets;
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.shadowMaps, uses::kDepthAttachment}, {&t.pointShadowMaps, uses::kDepthAttachment}});
    for (const ShadowView& view : frame.shadowViews) {
        const Image& image = view.cubeFace ? t.pointShadowMaps : t.shadowMaps;
        VkImageView target = view.cubeFace ? t.pointShadowLayerViews[view.layer] : t.shadowLayerViews[view.layer];
        uint32_t size = image.extent.width;
        VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                        .imageView = target,
                                        .imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                                        .loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                        .clearValue = {.depthStencil = {1.0f, 0}}};
        VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                                  .renderArea = {{0, 0}, {size, size}},
                                  .layerCount = 1,
                                  .pDepthAttachment = &depth};
        vkCmdBeginRendering(cmd, &rendering);
        setViewportAndScissor(cmd, size, size);
        vkCmdSetDepthBias(cmd, 0.0f, 0.0f, frame.shadowDepthBiasSlope);
        drawGeometry(cmd, frame, pipelines, view.draws, view.viewIndex);
        vkCmdEndRendering(cmd);
    }
}

void ShadowPass::destroy(VulkanContext& ctx) { destroyGeometryPipelines(ctx, pipelines); }

}  // namespace lpv
