#include "passes/lpv_exclusion_pass.h"

#include <cassert>

#include "core/vk_context.h"

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of lpv_exclusion.comp

struct ExclusionParams {
    uint32_t valuesPerGrid;
    uint32_t bins;
};

const std::vector<BindingDesc>& exclusionBindings() {
    static const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                                                      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    return bindings;
}

}  // namespace

void LpvExclusionPass::create(VulkanContext& ctx, uint32_t maxVolumes) {
    program = createComputeProgram(ctx, "lpv_exclusion.comp", exclusionBindings(), sizeof(ExclusionParams));
    pool = createDescriptorPoolFor(ctx, exclusionBindings(), maxVolumes);
}

LpvExclusionPass::Bindings LpvExclusionPass::bind(VulkanContext& ctx, const LpvVolume& volume) const {
    assert(volume.bins > 1);
    Bindings b{allocateSet(ctx, pool, program.setLayout)};
    writeTexelBufferDescriptor(ctx, b.set, 0, volume.accumulated.texelView);
    writeBufferDescriptor(ctx, b.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, volume.exclusive.buffer);
    return b;
}

void LpvExclusionPass::record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings) const {
    rec.use({}, {{&volume.accumulated, uses::kTexelRead}, {&volume.exclusive, uses::kStorageWrite}});
    const ExclusionParams params{volume.cellCount() * 3, uint32_t(volume.bins)};
    dispatchCompute1D(rec.cmd(), program, bindings.set, params.valuesPerGrid * params.bins, kGroupSize, &params,
                      sizeof(params));
}

void LpvExclusionPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    if (pool) vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
