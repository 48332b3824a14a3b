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
    program = createComputeProgram(ctx, "lpv_resolve.comp",
                                   {{0, sampled, comp},
                                    {1, sampled, comp},
                                    {2, storage, comp},
                                    {3, storage, comp},
                                    {4, storage, comp, LPV_MAX_CASCADES},
                                    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp},
                                    {6, sampled, comp}});
    set = allocateSet(ctx, pool, program.setLayout);
    params = createBuffer(ctx, sizeof(gpu::LpvResolveParams), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    writeImageDescriptor(ctx, set, 0, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, t.normalSpecPower.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 2, storage, views.buffer);
    writeBufferDescriptor(ctx, set, 3, storage, params.buffer);
    // Slots of absent cascades repeat the last one; the shader never reads past cascadeCount.
    std::vector<VkBuffer> accumulated;
    for (const LpvVolume& v : volumes) accumulated.push_back(v.accumulated.buffer);
    writeBufferArrayDescriptor(ctx, set, 4, storage, accumulated, LPV_MAX_CASCADES);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    // Without a bent cone the slot holds the normal image (valid, never read).
    bentCone = bentConeView != VK_NULL_HANDLE;
    writeImageDescriptor(ctx, set, 6, sampled, bentCone ? bentConeView : t.normalSpecPower.view, t.pointSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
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
    dispatchCompute2D(cmd, program, set, t.width, t.height);
    // Read by compose (fragment) or by the GI combine pass (compute).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    timer.end(cmd);
}

void LpvResolvePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    destroyBuffer(ctx, params);
    *this = {};
}

}  // namespace lpv
