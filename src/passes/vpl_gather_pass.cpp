#include "passes/vpl_gather_pass.h"

#include <algorithm>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "gpu_types.h"
#include "lpv_types.h"

namespace lpv {

static_assert(sizeof(gpu::VplGatherParams) == 32);

void VplGatherPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Buffer& views,
                           const Buffer& vpls, const Buffer& surfels, const Image& output) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType texels = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    program = createComputeProgram(ctx, "vpl_gather.comp",
                                   {{0, sampled, comp},
                                    {1, sampled, comp},
                                    {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp},
                                    {3, texels, comp},
                                    {4, texels, comp},
                                    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}},
                                   sizeof(gpu::VplGatherParams));
    set = allocateSet(ctx, pool, program.setLayout);
    writeImageDescriptor(ctx, set, 0, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, sampled, t.normalSpecPower.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, views.buffer, 0, sizeof(gpu::ViewUniforms));
    writeTexelBufferDescriptor(ctx, set, 3, vpls.texelView);
    writeTexelBufferDescriptor(ctx, set, 4, surfels.texelView);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    // Read-write: each chunk of VPLs adds to what the one before wrote.
    io.images = {{&t.depth, uses::kDepthReadOnly}, {&t.normalSpecPower, uses::kSampled}, {&output, uses::kStorageImageReadWrite}};
    io.buffers = {{&vpls, uses::kTexelRead}, {&surfels, uses::kTexelRead}};
}

void VplGatherPass::record(const PassRecorder& rec, const RenderTargets& t, uint32_t vplCount) const {
    gpu::VplGatherParams params{.width = t.width, .height = t.height};
    uint32_t first = 0;
    do {  // at least once: no VPLs still clear the image
        params.firstVpl = first;
        params.vplCount = std::min<uint32_t>(VPL_GATHER_VPLS_PER_DISPATCH, vplCount - first);
        params.accumulate = first > 0 ? 1u : 0u;
        rec.use(io);
        dispatchCompute2D(rec.cmd(), program, set, t.width, t.height, 8, &params, sizeof(params));
        first += params.vplCount;
    } while (first < vplCount);
}

void VplGatherPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
