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

// Local size of lpv_propagate.comp (include/lpv_propagate.glsl).
constexpr uint32_t kGroupX = 4, kGroupY = 4, kGroupZ = 4;

enum Binding : uint32_t {
    kSource = 0,
    kDestination = 1,
    kAccumulated = 2,
    kGeometry = 3,
};

void writeImages(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkSampler sampler,
                 const std::array<Image, 3>& images) {
    VkDescriptorImageInfo infos[3];
    for (int c = 0; c < 3; ++c) infos[c] = {sampler, images[c].view, VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = binding,
                               .descriptorCount = 3,
                               .descriptorType = type,
                               .pImageInfo = infos};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

}  // namespace

void LpvPropagatePass::create(VulkanContext& ctx, uint32_t maxVolumes) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const uint32_t sets = 2 * maxVolumes;
    std::vector<VkDescriptorPoolSize> sizes = {{sampled, sets}, {storage, 9 * sets}};
    VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .maxSets = sets,
                                        .poolSizeCount = uint32_t(sizes.size()),
                                        .pPoolSizes = sizes.data()};
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &pool));
    // SH images are storage images (the shader names their format: one pipeline per format); the
    // geometry is read through a sampler, in either format.
    setLayout = createSetLayout(ctx, {{kSource, storage, comp, 3},
                                      {kDestination, storage, comp, 3},
                                      {kAccumulated, storage, comp, 3},
                                      {kGeometry, sampled, comp}});
    layout = createPipelineLayout(ctx, {setLayout}, sizeof(gpu::LpvPropagateParams), comp);
    pipelineRgba32f = createComputePipeline(ctx, "lpv_propagate.comp", layout);
    pipelineRgba16f = createComputePipeline(ctx, "lpv_propagate_rgba16f.comp", layout);
    pointSampler = createClampSampler(ctx, false);
}

LpvPropagatePass::Bindings LpvPropagatePass::bind(VulkanContext& ctx, const LpvVolume& volume) const {
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    Bindings bindings;
    for (int i = 0; i < 2; ++i) {
        VkDescriptorSet set = allocateSet(ctx, pool, setLayout);
        writeImages(ctx, set, kSource, storage, VK_NULL_HANDLE, volume.propagation[i]);
        writeImages(ctx, set, kDestination, storage, VK_NULL_HANDLE, volume.propagation[1 - i]);
        writeImages(ctx, set, kAccumulated, storage, VK_NULL_HANDLE, volume.accumulated);
        writeImageDescriptor(ctx, set, kGeometry, sampled, volume.geometry.view, pointSampler, VK_IMAGE_LAYOUT_GENERAL);
        bindings.sets[i] = set;
    }
    return bindings;
}

void LpvPropagatePass::record(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings, int steps,
                              int occlusionFromStep, GpuTimer* timer, bool timeEachStep) const {
    assert(steps >= 0);
    const uint32_t n = uint32_t(volume.size);
    // Each step reads what the previous one (or the injection) wrote, and overwrites what the
    // step before that read.
    auto stepBarrier = [&] {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                          VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    };
    if (timer && !timeEachStep) timer->begin(cmd, "lpv_propagate");
    const bool half = volume.shFormat == VK_FORMAT_R16G16B16A16_SFLOAT;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, half ? pipelineRgba16f : pipelineRgba32f);
    for (int step = 1; step <= steps; ++step) {
        stepBarrier();
        if (timer && timeEachStep) timer->begin(cmd, "lpv_propagate");
        const VkDescriptorSet set = bindings.sets[(step - 1) % 2];
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        gpu::LpvPropagateParams params{};
        params.gridSize = volume.size;
        params.applyOcclusion = step >= occlusionFromStep ? 1u : 0u;
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, (n + kGroupX - 1) / kGroupX, (n + kGroupY - 1) / kGroupY, (n + kGroupZ - 1) / kGroupZ);
        if (timer && timeEachStep) timer->end(cmd);
    }
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
    if (timer && !timeEachStep) timer->end(cmd);
}

void LpvPropagatePass::destroy(VulkanContext& ctx) {
    vkDestroySampler(ctx.device, pointSampler, nullptr);
    vkDestroyPipeline(ctx.device, pipelineRgba32f, nullptr);
    vkDestroyPipeline(ctx.device, pipelineRgba16f, nullptr);
    vkDestroyPipelineLayout(ctx.device, layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, setLayout, nullptr);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
