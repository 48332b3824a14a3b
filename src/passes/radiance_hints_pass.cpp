#include "passes/radiance_hints_pass.h"

#include <algorithm>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "radiance_hints.h"

namespace lpv {

static_assert(sizeof(gpu::RadianceHintsParams) == 48);

namespace {

const std::vector<BindingDesc>& radianceHintsBindings() {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const VkDescriptorType texels = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    static const std::vector<BindingDesc> bindings = {{0, texels, comp}, {1, texels, comp}, {2, texels, comp}, {3, storage, comp}};
    return bindings;
}

}  // namespace

void RadianceHintsPass::create(VulkanContext& ctx, uint32_t maxBindings) {
    program = createComputeProgram(ctx, "radiance_hints.comp", radianceHintsBindings(), sizeof(gpu::RadianceHintsParams));
    pool = createDescriptorPoolFor(ctx, radianceHintsBindings(), maxBindings);
}

RadianceHintsPass::Bindings RadianceHintsPass::bind(VulkanContext& ctx, const LpvVolume& volume, const Buffer& vpls,
                                                    const Buffer& surfels) const {
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    Bindings b{allocateSet(ctx, pool, program.setLayout), &vpls, &surfels};
    writeTexelBufferDescriptor(ctx, b.set, 0, vpls.texelView);
    writeTexelBufferDescriptor(ctx, b.set, 1, surfels.texelView);
    writeTexelBufferDescriptor(ctx, b.set, 2, volume.geometry.texelView);
    writeBufferDescriptor(ctx, b.set, 3, storage, volume.accumulated.buffer);
    return b;
}

void RadianceHintsPass::record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings,
                               const GridPlacement& placement, uint32_t vplCount, bool occlusion) const {
    gpu::RadianceHintsParams params{.origin = placement.origin,
                                    .cellSize = placement.cellSize,
                                    .gridSize = placement.size,
                                    .occlusion = occlusion ? 1u : 0u,
                                    .bins = uint32_t(volume.bins)};
    // Chunks of VPLs within lavapipe's loop budget (radiance_hints.h); at least one dispatch, so
    // that no VPLs still clear the grid.
    const uint32_t perDispatch = gpu::rhVplsPerDispatch(placement.size, occlusion);
    uint32_t first = 0;
    do {
        params.firstVpl = first;
        params.vplCount = std::min(perDispatch, vplCount - first);
        params.accumulate = first > 0 ? 1u : 0u;
        // Each chunk adds to what the one before wrote.
        rec.use({}, {{bindings.vpls, uses::kTexelRead},
                     {bindings.surfels, uses::kTexelRead},
                     {&volume.geometry, uses::kTexelRead},
                     {&volume.accumulated, uses::kStorageReadWrite}});
        dispatchCompute1D(rec.cmd(), program, bindings.set, volume.cellCount(), RADIANCE_HINTS_GROUP, &params, sizeof(params));
        first += params.vplCount;
    } while (first < vplCount);
}

void RadianceHintsPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    if (pool) vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
