#include "passes/lpv_propagate_pass.h"

#include <cassert>
#include <vector>

#include "core/gpu_timer.h"
#include "core/vk_check.h"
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
};

}  // namespace

void LpvPropagatePass::create(VulkanContext& ctx, uint32_t maxVolumes) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const uint32_t sets = 2 * maxVolumes;
    const std::vector<BindingDesc> bindings = {{kSource, storage, comp},
                                               {kDestination, storage, comp},
                                               {kAccumulated, storage, comp},
                                               {kGeometry, storage, comp},
                                               {kReflectance, storage, comp}};
    program = createComputeProgram(ctx, "lpv_propagate.comp", bindings, sizeof(gpu::LpvPropagateParams));
    pool = createDescriptorPoolFor(ctx, bindings, sets);
}

LpvPropagatePass::Bindings LpvPropagatePass::bind(VulkanContext& ctx, const LpvVolume& volume) const {
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    Bindings bindings;
    for (int i = 0; i < 2; ++i) {
        VkDescriptorSet set = allocateSet(ctx, pool, program.setLayout);
        writeBufferDescriptor(ctx, set, kSource, storage, volume.propagation[i].buffer);
        writeBufferDescriptor(ctx, set, kDestination, storage, volume.propagation[1 - i].buffer);
        writeBufferDescriptor(ctx, set, kAccumulated, storage, volume.accumulated.buffer);
        writeBufferDescriptor(ctx, set, kGeometry, storage, volume.geometry.buffer);
        writeBufferDescriptor(ctx, set, kReflectance, storage, volume.reflectance.buffer);
        bindings.sets[i] = set;
    }
    return bindings;
}

void LpvPropagatePass::record(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings, int steps,
                              int occlusionFromStep, GpuTimer* timer, bool timeEachStep, bool bounces,
                              int propagation) const {
    assert(steps >= 0);
    const uint32_t n = uint32_t(volume.size);
    // Each step reads what the previous one (or the injection) wrote, and overwrites what the
    // step before that read.
    auto stepBarrier = [&] {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    };
    if (timer && !timeEachStep) timer->begin(cmd, "lpv_propagate");
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, program.pipeline);
    for (int step = 1; step <= steps; ++step) {
        stepBarrier();
        if (timer && timeEachStep) timer->begin(cmd, "lpv_propagate");
        const VkDescriptorSet set = bindings.sets[(step - 1) % 2];
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, program.layout, 0, 1, &set, 0, nullptr);
        gpu::LpvPropagateParams params{};
        params.gridSize = volume.size;
        params.applyOcclusion = step >= occlusionFromStep ? 1u : 0u;
        params.applyBounces = bounces ? 1u : 0u;
        params.propagation = uint32_t(propagation);
        params.bins = uint32_t(volume.bins);
        vkCmdPushConstants(cmd, program.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, (n + kGroupX - 1) / kGroupX, (n + kGroupY - 1) / kGroupY, (n + kGroupZ - 1) / kGroupZ);
        if (timer && timeEachStep) timer->end(cmd);
    }
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    if (timer && !timeEachStep) timer->end(cmd);
}

void LpvPropagatePass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
