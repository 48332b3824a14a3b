#include "passes/lpv_debug_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void LpvDebugPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RsmTargets& rsm, const LpvVolume& volume,
                          const RenderTargets& t) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    program = createComputeProgram(ctx, "lpv_debug.comp", {{0, sampled, comp},
                                      {1, sampled, comp},
                                      {2, sampled, comp},
                                      {3, storage, comp},
                                      {4, storage, comp},
                                      {5, storage, comp},
                                      {6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}}, sizeof(gpu::LpvDebugParams));
    set = allocateSet(ctx, pool, program.setLayout);
    const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writeImageDescriptor(ctx, set, 0, sampled, rsm.positionArea.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 1, sampled, rsm.normal.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 2, sampled, rsm.flux.view, t.pointSampler, read);
    writeBufferDescriptor(ctx, set, 3, storage, volume.accumulated.buffer);
    writeBufferDescriptor(ctx, set, 4, storage, volume.geometry.buffer);
    writeBufferDescriptor(ctx, set, 5, storage, volume.reflectance.buffer);
    writeImageDescriptor(ctx, set, 6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    io.images = {{&rsm.positionArea, uses::kSampled},
                 {&rsm.normal, uses::kSampled},
                 {&rsm.flux, uses::kSampled},
                 {&t.display, uses::kStorageImageWrite}};
    io.buffers = {{&volume.accumulated, uses::kStorageRead},
                  {&volume.geometry, uses::kStorageRead},
                  {&volume.reflectance, uses::kStorageRead}};
}

void LpvDebugPass::record(const PassRecorder& rec, const gpu::LpvDebugParams& params) const {
    rec.use(io);
    dispatchCompute2D(rec.cmd(), program, set, params.width, params.height, 8, &params, sizeof(params));
}

void LpvDebugPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
