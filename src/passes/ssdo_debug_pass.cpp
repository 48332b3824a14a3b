#include "passes/ssdo_debug_pass.h"

#include <glm/glm.hpp>

#include "core/gpu_timer.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void SsdoDebugPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, VkImageView gi,
                           VkImageView bentCone) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    program = createComputeProgram(ctx, "ssdo_debug.comp", {{0, sampled, comp}, {1, sampled, comp}, {2, sampled, comp},
                                      {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}}, sizeof(glm::uvec4));
    set = allocateSet(ctx, pool, program.setLayout);
    writeImageDescriptor(ctx, set, 0, sampled, gi, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, bentCone, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 2, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
}

void SsdoDebugPass::record(VkCommandBuffer cmd, const RenderTargets& t, uint32_t view, GpuTimer& timer) const {
    timer.begin(cmd, "ssdo_debug");
    // After the tone map's writes to the display image; before whatever reads it next.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    glm::uvec4 params(view, t.width, t.height, 0u);
    dispatchCompute2D(cmd, program, set, t.width, t.height, 8, &params, sizeof(params));
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
    timer.end(cmd);
}

void SsdoDebugPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
