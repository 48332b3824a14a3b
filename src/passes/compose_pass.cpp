#include "passes/compose_pass.h"

#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void ComposePass::create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& t,
                         const EnvironmentLighting& environment) {
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    lightSetLayout = createSetLayout(ctx, {{0, sampled, fragment},
                                           {1, sampled, fragment},
                                           {2, sampled, fragment},
                                           {3, sampled, fragment},
                                           {4, sampled, fragment},
                                           {5, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fragment}});
    lightSet = allocateSet(ctx, pool, lightSetLayout);
    writeImageDescriptor(ctx, lightSet, 0, sampled, t.diffuseLight.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, lightSet, 1, sampled, t.specularLight.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, lightSet, 2, sampled, t.indirectLight.view, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
    writeImageDescriptor(ctx, lightSet, 3, sampled, environment.prefiltered.view, environment.prefilteredSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, lightSet, 4, sampled, environment.specularAlbedo.view, environment.tableSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    params = createBuffer(ctx, sizeof(gpu::ComposeParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "the compose uniforms");
    writeBufferDescriptor(ctx, lightSet, 5, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, params.buffer);
    pipelines = createGeometryPipelines(ctx, scene,
                                        GraphicsPipelineDesc{.vertexShader = "geometry.vert",
                                                             .fragmentShader = "compose.frag",
                                                             .colorFormats = {kHdrFormat, kHdrFormat},
                                                             .depthFormat = kDepthFormat,
                                                             .depthTest = true,
                                                             .depthWrite = false,
                                                             .depthCompare = VK_COMPARE_OP_EQUAL},
                                        lightSetLayout, true, /*pointsAndLines=*/true);
}

void ComposePass::update(const gpu::ComposeParams& composeParams) const {
    std::memcpy(params.mapped, &composeParams, sizeof(composeParams));
}

void ComposePass::record(const PassRecorder& rec, const FrameData& frame) const {
    RenderTargets& t = *frame.targets;
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.depth, uses::kDepthReadOnly},
             {&t.diffuseLight, uses::kSampled},
             {&t.specularLight, uses::kSampled},
             {&t.indirectLight, uses::kSampledGeneral},
             {&t.hdr, uses::kColorAttachment},
             {&t.indirectRadiance, uses::kColorAttachment}});
    VkRenderingAttachmentInfo colors[2] = {colorAttachment(t.hdr, true), colorAttachment(t.indirectRadiance, true)};
    VkRenderingAttachmentInfo depth{.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                                    .imageView = t.depth.view,
                                    .imageLayout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_NONE};
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, {t.width, t.height}},
                              .layerCount = 1,
                              .colorAttachmentCount = 2,
                              .pColorAttachments = colors,
                              .pDepthAttachment = &depth};
    vkCmdBeginRendering(cmd, &rendering);
    setViewportAndScissor(cmd, t.width, t.height);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout, 2, 1, &lightSet, 0, nullptr);
    drawGeometry(cmd, frame, pipelines, frame.cameraDraws, 0);
    vkCmdEndRendering(cmd);
}

void ComposePass::destroy(VulkanContext& ctx) {
    destroyGeometryPipelines(ctx, pipelines);
    vkDestroyDescriptorSetLayout(ctx.device, lightSetLayout, nullptr);
    destroyBuffer(ctx, params);
    *this = {};  // destroying twice (a failed rebuild's clean-up) is harmless
}

}  // namespace lpv
