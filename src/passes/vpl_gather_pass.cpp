#include "passes/vpl_gather_pass.h"

#include <algorithm>

#include "core/gpu_timer.h"
#include "core/vk_context.h"
#include "lpv_types.h"

namespace lpv {

static_assert(sizeof(gpu::VplGatherParams) == 32);

void VplGatherPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Buffer& views,
                           const Buffer& vpls, const Buffer& surfels, const Image& output) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    program = createComputeProgram(ctx, "vpl_gather.comp",
                                   {{0, sampled, comp},
                                    {1, sampled, comp},
                                    {2, storage, comp},
                                    {3, storage, comp},
                                    {4, storage, comp},
                                    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}},
                                   sizeof(gpu::VplGatherParams));
    set = allocateSet(ctx, pool, program.setLayout);
    writeImageDescriptor(ctx, set, 0, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, t.normalSpecPower.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 2, storage, views.buffer);
    writeBufferDescriptor(ctx, set, 3, storage, vpls.buffer);
    writeBufferDescriptor(ctx, set, 4, storage, surfels.buffer);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
}

void VplGatherPass::record(VkCommandBuffer cmd, const RenderTargets& t, uint32_t vplCount, GpuTimer& timer) const {
    timer.begin(cmd, "vpl_gather");
    // The compose pass of the previous frame may still read the indirect light.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    gpu::VplGatherParams params{.width = t.width, .height = t.height};
    uint32_t first = 0;
    do {  // at least once: no VPLs still clear the image
        params.firstVpl = first;
        params.vplCount = std::min<uint32_t>(VPL_GATHER_VPLS_PER_DISPATCH, vplCount - first);
        params.accumulate = first > 0 ? 1u : 0u;
        if (first > 0)
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        dispatchCompute2D(cmd, program, set, t.width, t.height, 8, &params, sizeof(params));
        first += params.vplCount;
    } while (first < vplCount);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    timer.end(cmd);
}

void VplGatherPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
