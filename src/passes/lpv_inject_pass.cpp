#include "passes/lpv_inject_pass.h"

#include <cassert>
#include <cstring>
#include <vector>

#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

// The std430 layouts lpv_inject.comp.glsl assumes.
static_assert(sizeof(gpu::LpvVpl) == 48);
static_assert(sizeof(gpu::LpvSurfel) == 48);
static_assert(sizeof(gpu::LpvExtractParams) == 32);
static_assert(sizeof(gpu::RsmLayerParams) == 16);
static_assert(sizeof(gpu::LpvResolveParams) == 6 * 16 + 32);
static_assert(sizeof(gpu::LpvInjectParams) == 32);
static_assert(sizeof(gpu::LpvPropagateParams) == 16);

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of lpv_inject.comp

enum Binding : uint32_t {
    kVpls = 0,
    kSurfels = 1,
    kInjected = 2,
    kGeometrySum = 3,
    kGeometry = 4,
    kReflectance = 5,
};

uint32_t groupsFor(uint32_t items) { return (items + kGroupSize - 1) / kGroupSize; }

gpu::LpvInjectParams paramsFor(const GridPlacement& placement, uint32_t mode) {
    gpu::LpvInjectParams params{};
    params.origin = placement.origin;
    params.cellSize = placement.cellSize;
    params.gridSize = placement.size;
    params.mode = mode;
    return params;
}

}  // namespace

bool supportsLpvInjection(VulkanContext& ctx) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(ctx.physicalDevice, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(ctx.physicalDevice, nullptr, &count, extensions.data());
    bool hasExtension = false;
    for (const VkExtensionProperties& e : extensions)
        hasExtension = hasExtension || std::strcmp(e.extensionName, VK_EXT_SHADER_ATOMIC_FLOAT_EXTENSION_NAME) == 0;
    if (!hasExtension) return false;
    VkPhysicalDeviceShaderAtomicFloatFeaturesEXT atomicFloat{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_ATOMIC_FLOAT_FEATURES_EXT};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &atomicFloat};
    vkGetPhysicalDeviceFeatures2(ctx.physicalDevice, &features);
    return atomicFloat.shaderBufferFloat32AtomicAdd;
}

void LpvInjectPass::create(VulkanContext& ctx, uint32_t maxBindings) {
    if (!supportsLpvInjection(ctx))
        throw InputError("Vulkan device '" + ctx.deviceName +
                         "' lacks shaderBufferFloat32AtomicAdd (VK_EXT_shader_atomic_float), needed for LPV injection");
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    std::vector<VkDescriptorPoolSize> sizes = {{storageBuffer, 6 * maxBindings}};
    VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .maxSets = maxBindings,
                                        .poolSizeCount = uint32_t(sizes.size()),
                                        .pPoolSizes = sizes.data()};
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &pool));
    setLayout = createSetLayout(ctx, {{kVpls, storageBuffer, comp},
                                      {kSurfels, storageBuffer, comp},
                                      {kInjected, storageBuffer, comp},
                                      {kGeometrySum, storageBuffer, comp},
                                      {kGeometry, storageBuffer, comp},
                                      {kReflectance, storageBuffer, comp}});
    layout = createPipelineLayout(ctx, {setLayout}, sizeof(gpu::LpvInjectParams), comp);
    pipeline = createComputePipeline(ctx, "lpv_inject.comp", layout);
    emptyInput = createBuffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
}

LpvInjectPass::Bindings LpvInjectPass::bind(VulkanContext& ctx, const LpvVolume& volume, VkBuffer vpls,
                                            VkBuffer surfels) const {
    Bindings bindings;
    bindings.set = allocateSet(ctx, pool, setLayout);
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writeBufferDescriptor(ctx, bindings.set, kVpls, storageBuffer, vpls ? vpls : emptyInput.buffer);
    writeBufferDescriptor(ctx, bindings.set, kSurfels, storageBuffer, surfels ? surfels : emptyInput.buffer);
    writeBufferDescriptor(ctx, bindings.set, kInjected, storageBuffer, volume.propagation[0].buffer);
    writeBufferDescriptor(ctx, bindings.set, kGeometrySum, storageBuffer, volume.geometryInjection.buffer);
    writeBufferDescriptor(ctx, bindings.set, kGeometry, storageBuffer, volume.geometry.buffer);
    writeBufferDescriptor(ctx, bindings.set, kReflectance, storageBuffer, volume.reflectance.buffer);
    return bindings;
}

namespace {

// Earlier work on the volume is finished before the clear; the clear is visible to the atomics.
void clearBeforeAdding(VkCommandBuffer cmd, const Buffer& sum) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdFillBuffer(cmd, sum.buffer, 0, VK_WHOLE_SIZE, 0);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void dispatch(VkCommandBuffer cmd, const LpvInjectPass& pass, const LpvInjectPass::Bindings& bindings,
              gpu::LpvInjectParams params, uint32_t mode, uint32_t invocations) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass.layout, 0, 1, &bindings.set, 0, nullptr);
    params.mode = mode;
    vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, groupsFor(invocations), 1, 1);
}

}  // namespace

void LpvInjectPass::recordVpls(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings,
                               const GridPlacement& placement, uint32_t vplCount, float normalOffsetCells) const {
    assert(placement.size == volume.size);
    gpu::LpvInjectParams params = paramsFor(placement, LPV_INJECT_VPLS);
    params.itemCount = vplCount;
    params.normalOffsetCells = normalOffsetCells;
    clearBeforeAdding(cmd, volume.propagation[0]);
    if (vplCount > 0) dispatch(cmd, *this, bindings, params, LPV_INJECT_VPLS, vplCount);
    // Step 0 of the accumulation is the injected grid itself.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferCopy region{0, 0, volume.accumulated.size};
    vkCmdCopyBuffer(cmd, volume.propagation[0].buffer, volume.accumulated.buffer, 1, &region);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

void LpvInjectPass::recordSurfels(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings,
                                  const GridPlacement& placement, uint32_t surfelCount) const {
    assert(placement.size == volume.size);
    gpu::LpvInjectParams params = paramsFor(placement, LPV_INJECT_SURFELS);
    params.itemCount = surfelCount;
    clearBeforeAdding(cmd, volume.geometryInjection);
    if (surfelCount > 0) {
        dispatch(cmd, *this, bindings, params, LPV_INJECT_SURFELS, surfelCount);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    }
    dispatch(cmd, *this, bindings, params, LPV_RESOLVE_GEOMETRY, volume.cellCount());
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

void LpvInjectPass::destroy(VulkanContext& ctx) {
    vkDestroyPipeline(ctx.device, pipeline, nullptr);
    vkDestroyPipelineLayout(ctx.device, layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, setLayout, nullptr);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    destroyBuffer(ctx, emptyInput);
    *this = {};
}

}  // namespace lpv
