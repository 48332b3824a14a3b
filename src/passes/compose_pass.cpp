#include "passes/compose_pass.h"

#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "renderer/draw_geometry.h"
#include "renderer/gpu_scene.h"

namespace lpv {

void ComposePass::create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& t,
                         const EnvironmentLighting& environment) {
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType uniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    setLayout = createSetLayout(ctx, {{0, sampled, fragment},
                                      {1, sampled, fragment},
                                      {2, sampled, fragment},
                                      {3, sampled, fragment},
                                      {4, sampled, fragment},
                                      {5, uniform, fragment},
                                      {6, uniform, fragment},
                                      {7, sampled, fragment},
                                      {8, sampled, fragment},
                                      {9, sampled, fragment},
                                      {10, sampled, fragment}});
    set = allocateSet(ctx, pool, setLayout);
    const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writeImageDescriptor(ctx, set, 0, sampled, t.diffuseLight.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 1, sampled, t.specularLight.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 2, sampled, t.indirectLight.view, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
    writeImageDescriptor(ctx, set, 3, sampled, environment.prefiltered.view, environment.prefilteredSampler, read);
    writeImageDescriptor(ctx, set, 4, sampled, environment.specularAlbedo.view, environment.tableSampler, read);
    params = createBuffer(ctx, sizeof(gpu::ComposeParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "the compose uniforms");
    writeBufferDescriptor(ctx, set, 5, uniform, params.buffer);
    writeBufferDescriptor(ctx, set, 6, uniform, scene.views.buffer, 0, sizeof(gpu::ViewUniforms));  // the camera
    writeImageDescriptor(ctx, set, 7, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 8, sampled, t.normalSpecPower.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 9, sampled, t.albedo.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 10, sampled, t.specularRoughness.view, t.pointSampler, read);
    layout = createPipelineLayout(ctx, {setLayout}, 0, 0);
    GraphicsPipelineDesc desc{.vertexShader = "fullscreen.vert",
                              .fragmentShader = "compose.frag",
                              .layout = layout,
                              .colorFormats = {kHdrFormat, kHdrFormat},
                              .fragmentSpecialization = {0u}};
    pipeline = createGraphicsPipeline(ctx, desc);
    desc.fragmentSpecialization = {1u};
    environmentPipeline = createGraphicsPipeline(ctx, desc);
}

void ComposePass::update(const gpu::ComposeParams& composeParams) {
    std::memcpy(params.mapped, &composeParams, sizeof(composeParams));
    flags = composeParams.flags;
}

void ComposePass::record(const PassRecorder& rec, const FrameData& frame) const {
    RenderTargets& t = *frame.targets;
    const VkCommandBuffer cmd = rec.cmd();
    rec.use({{&t.depth, uses::kDepthReadOnly},
             {&t.normalSpecPower, uses::kSampled},
             {&t.albedo, uses::kSampled},
             {&t.specularRoughness, uses::kSampled},
             {&t.diffuseLight, uses::kSampled},
             {&t.specularLight, uses::kSampled},
             {&t.indirectLight, uses::kSampledGeneral},
             {&t.hdr, uses::kColorAttachment},
             {&t.indirectRadiance, uses::kColorAttachment}});
    VkRenderingAttachmentInfo colors[2] = {colorAttachment(t.hdr, true), colorAttachment(t.indirectRadiance, true)};
    VkRenderingInfo rendering{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                              .renderArea = {{0, 0}, {t.width, t.height}},
                              .layerCount = 1,
                              .colorAttachmentCount = 2,
                              .pColorAttachments = colors};
    vkCmdBeginRendering(cmd, &rendering);
    setViewportAndScissor(cmd, t.width, t.height);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      (flags & COMPOSE_ENVIRONMENT_SPECULAR) != 0u ? environmentPipeline : pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
}

void ComposePass::destroy(VulkanContext& ctx) {
    vkDestroyPipeline(ctx.device, pipeline, nullptr);
    vkDestroyPipeline(ctx.device, environmentPipeline, nullptr);
    vkDestroyPipelineLayout(ctx.device, layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, setLayout, nullptr);
    destroyBuffer(ctx, params);
    *this = {};  // destroying twice (a failed rebuild's clean-up) is harmless
}

}  // namespace lpv
