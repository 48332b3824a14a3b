#include "passes/lpv_lookup_grid_pass.h"

#include "core/vk_context.h"

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of lpv_lookup_grid.comp

struct LookupGridParams {
    uint32_t cells;
    uint32_t bins;
};

const std::vector<BindingDesc>& lookupGridBindings() {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    static const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp},
                                                      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, comp}};
    return bindings;
}

}  // namespace

void LpvLookupGridPass::create(VulkanContext& ctx, uint32_t maxVolumes) {
    program = createComputeProgram(ctx, "lpv_lookup_grid.comp", lookupGridBindings(), sizeof(LookupGridParams));
    pool = createDescriptorPoolFor(ctx, lookupGridBindings(), maxVolumes);
}

LpvLookupGridPass::Bindings LpvLookupGridPass::bind(VulkanContext& ctx, const LpvVolume& volume) const {
    Bindings b{allocateSet(ctx, pool, program.setLayout)};
    writeTexelBufferDescriptor(ctx, b.set, 0, volume.accumulated.texelView);
    writeBufferDescriptor(ctx, b.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, volume.lookupGrid.buffer);
    return b;
}

void LpvLookupGridPass::record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings) const {
    rec.use({}, {{&volume.accumulated, uses::kTexelRead}, {&volume.lookupGrid, uses::kStorageWrite}});
    const LookupGridParams params{volume.cellCount(), uint32_t(volume.bins)};
    dispatchCompute1D(rec.cmd(), program, bindings.set, params.cells * params.bins, kGroupSize, &params,
                      sizeof(params));
}

void LpvLookupGridPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    if (pool) vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
