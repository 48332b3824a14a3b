#include "passes/ssdo_debug_pass.h"

#include <glm/glm.hpp>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void SsdoDebugPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Image& gi,
                           const Image& bentCone) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    program = createComputeProgram(ctx, "ssdo_debug.comp", {{0, sampled, comp}, {1, sampled, comp}, {2, sampled, comp},
                                      {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}}, sizeof(glm::uvec4));
    set = allocateSet(ctx, pool, program.setLayout);
    writeImageDescriptor(ctx, set, 0, sampled, gi.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, bentCone.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 2, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    io.images = {{&gi, uses::kSampled},
                 {&bentCone, uses::kSampled},
                 {&t.depth, uses::kDepthReadOnly},
                 {&t.display, uses::kStorageImageWrite}};
}

void SsdoDebugPass::record(const PassRecorder& rec, const RenderTargets& t, uint32_t view) const {
    rec.use(io);
    glm::uvec4 params(view, t.width, t.height, 0u);
    dispatchCompute2D(rec.cmd(), program, set, t.width, t.height, 8, &params, sizeof(params));
}

void SsdoDebugPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
