#include "passes/lpv_inject_pass.h"

#include <cassert>
#include <cstring>
#include <vector>

#include "core/gpu_timer.h"
#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

// The std430 layouts lpv_inject.comp.glsl assumes.
static_assert(sizeof(gpu::LpvVpl) == 48);
static_assert(sizeof(gpu::LpvSurfel) == 32);
static_assert(sizeof(gpu::LpvInjectParams) == 32);
static_assert(sizeof(gpu::LpvPropagateParams) == 16);

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of lpv_inject.comp

enum Binding : uint32_t {
    kVpls = 0,
    kSurfels = 1,
    kLightSum = 2,
    kGeometrySum = 3,
    kInjected = 4,
    kAccumulated = 5,
    kGeometry = 6,
};

void writeStorageImages(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, const std::array<Image, 3>& images) {
    VkDescriptorImageInfo infos[3];
    for (int c = 0; c < 3; ++c) infos[c] = {VK_NULL_HANDLE, images[c].view, VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = binding,
                               .descriptorCount = 3,
                               .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                               .pImageInfo = infos};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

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
    return atomicFloat.shaderBufferFloat32AtomicAdd && features.features.shaderStorageImageWriteWithoutFormat;
}

void LpvInjectPass::create(VulkanContext& ctx, uint32_t maxBindings) {
    if (!supportsLpvInjection(ctx))
        throw InputError("Vulkan device '" + ctx.deviceName +
                         "' lacks shaderBufferFloat32AtomicAdd (VK_EXT_shader_atomic_float), needed for LPV injection");
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const VkDescriptorType storageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    std::vector<VkDescriptorPoolSize> sizes = {{storageBuffer, 4 * maxBindings}, {storageImage, 7 * maxBindings}};
    VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                        .maxSets = maxBindings,
                                        .poolSizeCount = uint32_t(sizes.size()),
                                        .pPoolSizes = sizes.data()};
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &pool));
    setLayout = createSetLayout(ctx, {{kVpls, storageBuffer, comp},
                                      {kSurfels, storageBuffer, comp},
                                      {kLightSum, storageBuffer, comp},
                                      {kGeometrySum, storageBuffer, comp},
                                      {kInjected, storageImage, comp, 3},
                                      {kAccumulated, storageImage, comp, 3},
                                      {kGeometry, storageImage, comp}});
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
    writeBufferDescriptor(ctx, bindings.set, kLightSum, storageBuffer, volume.lightInjection.buffer);
    writeBufferDescriptor(ctx, bindings.set, kGeometrySum, storageBuffer, volume.geometryInjection.buffer);
    writeStorageImages(ctx, bindings.set, kInjected, volume.propagation[0]);
    writeStorageImages(ctx, bindings.set, kAccumulated, volume.accumulated);
    writeImageDescriptor(ctx, bindings.set, kGeometry, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, volume.geometry.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    return bindings;
}

namespace {

// Clear, add, resolve: the sequence both injections share. Barriers on both ends: earlier work on
// the volume is finished first, and later passes see the images.
void recordInjection(VkCommandBuffer cmd, const LpvInjectPass& pass, const LpvInjectPass::Bindings& bindings,
                     const Buffer& sum, gpu::LpvInjectParams params, uint32_t addMode, uint32_t resolveMode,
                     uint32_t cellCount) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdFillBuffer(cmd, sum.buffer, 0, VK_WHOLE_SIZE, 0);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass.layout, 0, 1, &bindings.set, 0, nullptr);
    if (params.itemCount > 0) {
        params.mode = addMode;
        vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
        vkCmdDispatch(cmd, groupsFor(params.itemCount), 1, 1);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    }
    params.mode = resolveMode;
    vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, groupsFor(cellCount), 1, 1);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

}  // namespace

void LpvInjectPass::recordVpls(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings,
                               const GridPlacement& placement, uint32_t vplCount, float normalOffsetCells,
                               GpuTimer* timer) const {
    assert(placement.size == volume.size);
    if (timer) timer->begin(cmd, "lpv_inject");
    gpu::LpvInjectParams params = paramsFor(placement, LPV_INJECT_VPLS);
    params.itemCount = vplCount;
    params.normalOffsetCells = normalOffsetCells;
    recordInjection(cmd, *this, bindings, volume.lightInjection, params, LPV_INJECT_VPLS, LPV_RESOLVE_LIGHT,
                    volume.cellCount());
    if (timer) timer->end(cmd);
}

void LpvInjectPass::recordSurfels(VkCommandBuffer cmd, const LpvVolume& volume, const Bindings& bindings,
                                  const GridPlacement& placement, uint32_t surfelCount, GpuTimer* timer) const {
    assert(placement.size == volume.size);
    if (timer) timer->begin(cmd, "lpv_geometry");
    gpu::LpvInjectParams params = paramsFor(placement, LPV_INJECT_SURFELS);
    params.itemCount = surfelCount;
    recordInjection(cmd, *this, bindings, volume.geometryInjection, params, LPV_INJECT_SURFELS, LPV_RESOLVE_GEOMETRY,
                    volume.cellCount());
    if (timer) timer->end(cmd);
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
