#include "passes/light_prepass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "renderer/draw_geometry.h"

namespace lpv {

void LightPrepass::create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& t,
                          const Buffer& lights) {
    const VkShaderStageFlags frag = VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    setLayout = createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frag},
                                      {1, sampled, frag},
                                      {2, sampled, frag},
                                      {3, sampled, frag},
                                      {4, sampled, frag},
                                      {5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}});
    set = allocateSet(ctx, pool, setLayout);
    writeBufferDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, scene.views.buffer, 0,
                          sizeof(gpu::ViewUniforms));  // the camera
    writeImageDescriptor(ctx, set, 1, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 2, sampled, t.normalSpecPower.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 3, sampled, t.shadowMaps.view, t.shadowSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 4, sampled, t.pointShadowMaps.view, t.shadowSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lights.buffer);
    layout = createPipelineLayout(ctx, {setLayout}, sizeof(gpu::LightPushConstants), VK_SHADER_STAGE_VERTEX_BIT);
    pipeline = createGraphicsPipeline(ctx, GraphicsPipelineDesc{.vertexShader = "light_prepass.vert",
                                                                .fragmentShader = "light_prepass.frag",
                                                                .layout = layout,
                                                                .colorFormats = {kLightFormat, kLightFormat},
                                                                .additiveBlend = true});
}

void LightPrepass::record(const PassRecorder& rec, const FrameData& frame) const {
    RenderTargets& t = *frame.targets;
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.depth, uses::kDepthReadOnly},
             {&t.normalSpecPower, uses::kSampled},
             {&t.shadowMaps, uses::kDepthReadOnly},
             {&t.pointShadowMaps, uses::kDepthReadOnly},
             {&t.diffuseLight, uses::kColorAttachment},
             {&t.specularLight, uses::kColorAttachment}});
    VkRenderingAttachmentInfo colors[2] = {colorAttachment(t.diffuseLight, true), colorAttachment(t.specularLight, true)};
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, {t.width, t.height}},
                              .layerCount = 1,
                              .colorAttachmentCount = 2,
                              .pColorAttachments = colors};
    vkCmdBeginRendering(cmd, &rendering);
    setViewportAndScissor(cmd, t.width, t.height);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    for (uint32_t i = 0; i < frame.lightScissors.size(); ++i) {
        const VkRect2D& scissor = frame.lightScissors[i];
        if (scissor.extent.width == 0 || scissor.extent.height == 0) continue;  // light off screen
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        gpu::LightPushConstants push{i, 0, 0, 0};
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    vkCmdEndRendering(cmd);
}

void LightPrepass::destroy(VulkanContext& ctx) {
    vkDestroyPipeline(ctx.device, pipeline, nullptr);
    vkDestroyPipelineLayout(ctx.device, layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, setLayout, nullptr);
    *this = {};  // destroying twice (a failed rebuild's clean-up) is harmless
}

}  // namespace lpv
