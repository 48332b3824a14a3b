#include "passes/gi_combine_pass.h"

#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void GiCombinePass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Image* lpvLight,
                           const Image* screenSpaceGi) {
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
    if (lpvLight)
        writeImageDescriptor(ctx, set, 3, sampled, lpvLight->view, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
    else
        writeImageDescriptor(ctx, set, 3, sampled, t.normalSpecPower.view, t.pointSampler, readOnly);
    writeImageDescriptor(ctx, set, 4, sampled, screenSpaceGi ? screenSpaceGi->view : t.normalSpecPower.view,
                         t.pointSampler, readOnly);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.indirectLight.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    io.images = {{&t.depth, uses::kDepthReadOnly},
                 {&t.normalSpecPower, uses::kSampled},
                 {&t.indirectLight, uses::kStorageImageWrite}};
    if (lpvLight) io.images.push_back({lpvLight, uses::kSampledGeneral});
    if (screenSpaceGi) io.images.push_back({screenSpaceGi, uses::kSampled});
}

void GiCombinePass::update(const gpu::GiCombineParams& combineParams) {
    std::memcpy(params.mapped, &combineParams, sizeof(combineParams));
}

void GiCombinePass::record(const PassRecorder& rec, const RenderTargets& t) const {
    rec.use(io);
    dispatchCompute2D(rec.cmd(), program, set, t.width, t.height);
}

void GiCombinePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    destroyBuffer(ctx, params);
    *this = {};
}

}  // namespace lpv
