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
    static const std::vector<BindingDesc> bindings = {{0, storage, comp}, {1, storage, comp}, {2, storage, comp}, {3, storage, comp}};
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
    writeBufferDescriptor(ctx, b.set, 0, storage, vpls.buffer);
    writeBufferDescriptor(ctx, b.set, 1, storage, surfels.buffer);
    writeBufferDescriptor(ctx, b.set, 2, storage, volume.geometry.buffer);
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
        rec.use({}, {{bindings.vpls, uses::kStorageRead},
                     {bindings.surfels, uses::kStorageRead},
                     {&volume.geometry, uses::kStorageRead},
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
