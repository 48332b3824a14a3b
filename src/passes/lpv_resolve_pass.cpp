#include "passes/lpv_resolve_pass.h"

#include <cassert>
#include <algorithm>
#include <cstring>

#include "core/gpu_timer.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void LpvResolvePass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Buffer& views,
                            const std::vector<LpvVolume>& volumes, const Image& output, VkImageView bentConeView) {
    assert(!volumes.empty() && volumes.size() <= LPV_MAX_CASCADES);
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    setLayout = createSetLayout(ctx, {{0, sampled, comp},
                                      {1, sampled, comp},
                                      {2, storage, comp},
                                      {3, storage, comp},
                                      {4, storage, comp, LPV_MAX_CASCADES},
                                      {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp},
                                      {6, sampled, comp}});
    set = allocateSet(ctx, pool, setLayout);
    params = createBuffer(ctx, sizeof(gpu::LpvResolveParams), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    writeImageDescriptor(ctx, set, 0, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, t.normalSpecPower.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 2, storage, views.buffer);
    writeBufferDescriptor(ctx, set, 3, storage, params.buffer);
    // Slots of absent cascades repeat the last one: every descriptor must be valid, and the shader
    // never reads past cascadeCount.
    VkDescriptorBufferInfo infos[LPV_MAX_CASCADES];
    for (int i = 0; i < LPV_MAX_CASCADES; ++i)
        infos[i] = {volumes[std::min<size_t>(i, volumes.size() - 1)].accumulated.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = 4,
                               .descriptorCount = LPV_MAX_CASCADES,
                               .descriptorType = storage,
                               .pBufferInfo = infos};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    // Without a bent cone the slot holds the normal image (valid, never read).
    bentCone = bentConeView != VK_NULL_HANDLE;
    writeImageDescriptor(ctx, set, 6, sampled, bentCone ? bentConeView : t.normalSpecPower.view, t.pointSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    layout = createPipelineLayout(ctx, {setLayout}, 0, comp);
    pipeline = createComputePipeline(ctx, "lpv_resolve.comp", layout);
}

void LpvResolvePass::update(const gpu::LpvResolveParams& resolveParams) {
    gpu::LpvResolveParams withCone = resolveParams;
    withCone.bentCone = bentCone ? 1u : 0u;
    std::memcpy(params.mapped, &withCone, sizeof(withCone));
}

void LpvResolvePass::record(VkCommandBuffer cmd, const RenderTargets& t, GpuTimer& timer) const {
    timer.begin(cmd, "lpv_resolve");
    // The compose pass of the previous frame may still read the indirect light.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cmd, (t.width + 7) / 8, (t.height + 7) / 8, 1);
    // Read by compose (fragment) or by the GI combine pass (compute).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    timer.end(cmd);
}

void LpvResolvePass::destroy(VulkanContext& ctx) {
    vkDestroyPipeline(ctx.device, pipeline, nullptr);
    vkDestroyPipelineLayout(ctx.device, layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, setLayout, nullptr);
    destroyBuffer(ctx, params);
    *this = {};
}

}  // namespace lpv
