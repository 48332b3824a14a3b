#include "passes/lpv_resolve_pass.h"

#include <cassert>
#include <algorithm>
#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void LpvResolvePass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t, const Buffer& views,
                            const std::vector<LpvVolume>& volumes, const Image& output, const Image* bentConeImage,
                            const SsdoTargets* downsampled) {
    assert(!volumes.empty() && volumes.size() <= LPV_MAX_CASCADES);
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType uniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    program = createComputeProgram(ctx, "lpv_resolve.comp",
                                   {{0, sampled, comp},
                                    {1, sampled, comp},
                                    {2, uniform, comp},
                                    {3, uniform, comp},
                                    {4, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp, LPV_MAX_CASCADES},
                                    {5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp},
                                    {6, sampled, comp}});
    set = allocateSet(ctx, pool, program.setLayout);
    params = createBuffer(ctx, sizeof(gpu::LpvResolveParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    const Image& depth = downsampled ? downsampled->depth : t.depth;
    const Image& normal = downsampled ? downsampled->normal : t.normalSpecPower;
    factor = downsampled ? downsampled->factor : 1;
    width = output.extent.width;
    height = output.extent.height;
    writeImageDescriptor(ctx, set, 0, sampled, depth.view, t.pointSampler, uses::sampled(depth).layout);
    writeImageDescriptor(ctx, set, 1, sampled, normal.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, set, 2, uniform, views.buffer, 0, sizeof(gpu::ViewUniforms));  // the camera
    writeBufferDescriptor(ctx, set, 3, uniform, params.buffer);
    // Slots of absent cascades repeat the last one; the shader never reads past cascadeCount.
    std::vector<VkBufferView> lookupGrids;
    for (const LpvVolume& v : volumes) lookupGrids.push_back(v.lookupGrid.texelView);
    writeTexelBufferArrayDescriptor(ctx, set, 4, lookupGrids, LPV_MAX_CASCADES);
    writeImageDescriptor(ctx, set, 5, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, output.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    // Without a bent cone the slot holds the normal image (valid, never read).
    bentCone = bentConeImage != nullptr;
    writeImageDescriptor(ctx, set, 6, sampled, bentCone ? bentConeImage->view : t.normalSpecPower.view, t.pointSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    io.images = {{&depth, uses::sampled(depth)}, {&normal, uses::kSampled}, {&output, uses::kStorageImageWrite}};
    if (bentCone) io.images.push_back({bentConeImage, uses::kSampled});
    for (const LpvVolume& v : volumes) io.buffers.push_back({&v.lookupGrid, uses::kTexelRead});
}

void LpvResolvePass::update(const gpu::LpvResolveParams& resolveParams) {
    gpu::LpvResolveParams withCone = resolveParams;
    withCone.bentCone = bentCone ? 1u : 0u;
    withCone.width = width;
    withCone.height = height;
    withCone.factor = factor;
    std::memcpy(params.mapped, &withCone, sizeof(withCone));
}

void LpvResolvePass::record(const PassRecorder& rec) const {
    rec.use(io);
    dispatchCompute2D(rec.cmd(), program, set, width, height);
}

void LpvResolvePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    destroyBuffer(ctx, params);
    *this = {};
}

}  // namespace lpv
