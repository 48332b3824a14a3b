#include "passes/lpv_propagate_pass.h"

#include <cassert>
#include <vector>

#include "core/vk_check.h"
#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

namespace lpv {

namespace {

// Local size of lpv_propagate.comp.
constexpr uint32_t kGroupX = 8, kGroupY = 4, kGroupZ = 2;

enum Binding : uint32_t {
    kSource = 0,
    kDestination = 1,
    kAccumulated = 2,
    kGeometry = 3,
    kReflectance = 4,
    kAccumulatedIn = 5,
};

}  // namespace

void LpvPropagatePass::create(VulkanContext& ctx, uint32_t maxVolumes) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const uint32_t sets = 2 * maxVolumes;
    const VkDescriptorType texels = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    const std::vector<BindingDesc> bindings = {{kSource, texels, comp},
                                               {kDestination, storage, comp},
                                               {kAccumulated, storage, comp},
                                               {kGeometry, texels, comp},
                                               {kReflectance, texels, comp},
                                               {kAccumulatedIn, texels, comp}};
    program = createComputeProgram(ctx, "lpv_propagate.comp", bindings, sizeof(gpu::LpvPropagateParams));
    pool = createDescriptorPoolFor(ctx, bindings, sets);
}

LpvPropagatePass::Bindings LpvPropagatePass::bind(VulkanContext& ctx, const LpvVolume& volume) const {
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    Bindings bindings;
    for (int i = 0; i < 2; ++i) {
        VkDescriptorSet set = allocateSet(ctx, pool, program.setLayout);
        writeTexelBufferDescriptor(ctx, set, kSource, volume.propagation[i].texelView);
        writeBufferDescriptor(ctx, set, kDestination, storage, volume.propagation[1 - i].buffer);
        writeBufferDescriptor(ctx, set, kAccumulated, storage, volume.accumulated.buffer);
        writeTexelBufferDescriptor(ctx, set, kGeometry, volume.geometry.texelView);
        writeTexelBufferDescriptor(ctx, set, kReflectance, volume.reflectance.texelView);
        writeTexelBufferDescriptor(ctx, set, kAccumulatedIn, volume.accumulated.texelView);
        bindings.sets[i] = set;
    }
    return bindings;
}

void LpvPropagatePass::record(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings, int steps,
                              int occlusionFromStep, bool bounces, int propagation) const {
    assert(steps >= 0);
    const uint32_t n = uint32_t(volume.size);
    for (int step = 1; step <= steps; ++step) {
        // Step k reads what the step before it (or the injection) wrote and overwrites what the
        // step before that read.
        const int source = (step - 1) % 2;
        rec.use({}, {{&volume.propagation[source], uses::kTexelRead},
                     {&volume.propagation[1 - source], uses::kStorageWrite},
                     {&volume.accumulated, uses::kTexelReadStorageWrite},
                     {&volume.geometry, uses::kTexelRead},
                     {&volume.reflectance, uses::kTexelRead}});
        gpu::LpvPropagateParams params{};
        params.gridSize = volume.size;
        params.applyOcclusion = step >= occlusionFromStep ? 1u : 0u;
        params.applyBounces = bounces ? 1u : 0u;
        params.propagation = uint32_t(propagation);
        params.bins = uint32_t(volume.bins);
        dispatchCompute(rec.cmd(), program, bindings.sets[source], {n, n, n}, {kGroupX, kGroupY, kGroupZ}, &params,
                        sizeof(params));
    }
}

void LpvPropagatePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
