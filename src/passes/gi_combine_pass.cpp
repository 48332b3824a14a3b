#include "passes/gi_combine_pass.h"

#include <cstring>

#include "core/gpu_timer.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void GiCombinePass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, VkImageView lpvLight,
                           VkImageView screenSpaceGi) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    program = createComputeProgram(ctx, "gi_combine.comp", {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp},
                                      {1, sampled, comp},
                                      {2, sampled, comp},
                                      {3, sampled, comp},
                                      {4, sampled, comp},
                                      {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}});
    set = allocateSet(ctx, pool, program.setLayout);
    params = createBuffer(ctx, sizeof(gpu::GiCombineParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    writeBufferDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, params.buffer);
    writeImageDescriptor(ctx, set, 1, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 2, sampled, t.normalSpecPower.view, t.pointSampler, readOnly);
    if (lpvLight != VK_NULL_HANDLE)
        writeImageDescriptor(ctx, set, 3, sampled, lpvLight, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
    else
        writeImageDescriptor(ctx, set, 3, sampled, t.normalSpecPower.view, t.pointSampler, readOnly);
    writeImageDescriptor(ctx, set, 4, sampled, screenSpaceGi != VK_NULL_HANDLE ? screenSpaceGi : t.normalSpecPower.view,
                         t.pointSampler, readOnly);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.indirectLight.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
}

void GiCombinePass::update(const gpu::GiCombineParams& combineParams) {
    std::memcpy(params.mapped, &combineParams, sizeof(combineParams));
}

void GiCombinePass::record(VkCommandBuffer cmd, const RenderTargets& t, GpuTimer& timer) const {
    timer.begin(cmd, "gi_combine");
    // The previous frame's compose may still read the indirect light; this frame's LPV resolve and
    // SSDO chain have made their outputs visible to compute reads.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    dispatchCompute2D(cmd, program, set, t.width, t.height);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    timer.end(cmd);
}

void GiCombinePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    destroyBuffer(ctx, params);
    *this = {};
}

}  // namespace lpv
