#include "passes/lpv_inject_pass.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <vector>

#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

// The std430 layouts lpv_inject.comp.glsl assumes.
static_assert(sizeof(gpu::LpvVpl) == 48);
static_assert(sizeof(gpu::LpvSurfel) == 48);
static_assert(sizeof(gpu::LpvExtractParams) == 32);
static_assert(sizeof(gpu::RsmLayerParams) == 16);
static_assert(sizeof(gpu::LpvResolveParams) == 6 * 16 + 48);
static_assert(sizeof(gpu::LpvInjectParams) == 48);
static_assert(sizeof(gpu::LpvPropagateParams) == 32);

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of lpv_inject.comp

enum Binding : uint32_t {
    kVpls = 0,
    kSurfels = 1,
    kLightSum = 2,
    kGeometrySum = 3,
    kGeometry = 4,
    kReflectance = 5,
    kInjected = 6,
    kAccumulated = 7,
};

gpu::LpvInjectParams paramsFor(const GridPlacement& placement, const LpvVolume& volume, uint32_t mode) {
    gpu::LpvInjectParams params{};
    params.origin = placement.origin;
    params.cellSize = placement.cellSize;
    params.gridSize = placement.size;
    params.mode = mode;
    params.bins = uint32_t(volume.bins);
    return params;
}

}  // namespace

bool supportsLpvInjection(VulkanContext& ctx) {
    VkPhysicalDeviceVulkan12Features features12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &features12};
    vkGetPhysicalDeviceFeatures2(ctx.physicalDevice, &features);
    return features.features.shaderInt64 && features12.shaderBufferInt64Atomics;
}

void LpvInjectPass::create(VulkanContext& ctx, uint32_t maxBindings) {
    if (!supportsLpvInjection(ctx))
        throw InputError("Vulkan device '" + ctx.deviceName +
                         "' lacks shaderInt64 / shaderBufferInt64Atomics, needed for LPV injection");
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    const std::vector<BindingDesc> bindings = {{kVpls, storageBuffer, comp},
                                               {kSurfels, storageBuffer, comp},
                                               {kLightSum, storageBuffer, comp},
                                               {kGeometrySum, storageBuffer, comp},
                                               {kGeometry, storageBuffer, comp},
                                               {kReflectance, storageBuffer, comp},
                                               {kInjected, storageBuffer, comp},
                                               {kAccumulated, storageBuffer, comp}};
    program = createComputeProgram(ctx, "lpv_inject.comp", bindings, sizeof(gpu::LpvInjectParams));
    pool = createDescriptorPoolFor(ctx, bindings, maxBindings);
    emptyInput = createBuffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
}

LpvInjectPass::Bindings LpvInjectPass::bind(VulkanContext& ctx, const LpvVolume& volume, const Buffer* vpls,
                                            const Buffer* surfels) const {
    Bindings bindings;
    bindings.vpls = vpls ? vpls : &emptyInput;
    bindings.surfels = surfels ? surfels : &emptyInput;
    bindings.set = allocateSet(ctx, pool, program.setLayout);
    const VkDescriptorType storageBuffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writeBufferDescriptor(ctx, bindings.set, kVpls, storageBuffer, bindings.vpls->buffer);
    writeBufferDescriptor(ctx, bindings.set, kSurfels, storageBuffer, bindings.surfels->buffer);
    writeBufferDescriptor(ctx, bindings.set, kLightSum, storageBuffer, volume.lightInjection.buffer);
    writeBufferDescriptor(ctx, bindings.set, kInjected, storageBuffer, volume.propagation[0].buffer);
    writeBufferDescriptor(ctx, bindings.set, kAccumulated, storageBuffer, volume.accumulated.buffer);
    writeBufferDescriptor(ctx, bindings.set, kGeometrySum, storageBuffer, volume.geometryInjection.buffer);
    writeBufferDescriptor(ctx, bindings.set, kGeometry, storageBuffer, volume.geometry.buffer);
    writeBufferDescriptor(ctx, bindings.set, kReflectance, storageBuffer, volume.reflectance.buffer);
    return bindings;
}

namespace {

void clear(const PassRecorder& rec, const Buffer& sum, VkDeviceSize size = VK_WHOLE_SIZE) {
    rec.use({}, {{&sum, uses::kFill}});
    vkCmdFillBuffer(rec.cmd(), sum.buffer, 0, size, 0);
}

// Every mode's dispatch declares every binding: the shader may touch any of them (the mode picks
// which), and each dispatch reads what the one before it wrote.
void dispatch(const PassRecorder& rec, const LpvInjectPass& pass, const LpvInjectPass::Bindings& bindings,
              const LpvVolume& volume, gpu::LpvInjectParams params, uint32_t mode, uint32_t invocations) {
    rec.use({}, {{bindings.vpls, uses::kStorageRead},
                 {bindings.surfels, uses::kStorageRead},
                 {&volume.lightInjection, uses::kStorageReadWrite},
                 {&volume.geometryInjection, uses::kStorageReadWrite},
                 {&volume.geometry, uses::kStorageReadWrite},
                 {&volume.reflectance, uses::kStorageReadWrite},
                 {&volume.propagation[0], uses::kStorageReadWrite},
                 {&volume.accumulated, uses::kStorageReadWrite}});
    params.mode = mode;
    dispatchCompute1D(rec.cmd(), pass.program, bindings.set, invocations, kGroupSize, &params, sizeof(params));
}

}  // namespace

float lpvLightFixedScale(double fluxBound) {
    // A cell's sum of lobe coefficients is at most about half the total flux: 2^52 steps over the
    // bound leave 2^11 of headroom below int64's 2^63.
    return float(4503599627370496.0 / std::max(fluxBound, 1e-20));
}

void LpvInjectPass::recordVpls(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings,
                               const GridPlacement& placement, uint32_t vplCount, double fluxBound,
                               float normalOffsetCells) const {
    assert(placement.size == volume.size);
    gpu::LpvInjectParams params = paramsFor(placement, volume, LPV_INJECT_VPLS);
    params.itemCount = vplCount;
    params.normalOffsetCells = normalOffsetCells;
    params.lightFixedScale = lpvLightFixedScale(fluxBound);
    clear(rec, volume.lightInjection);
    if (vplCount > 0) dispatch(rec, *this, bindings, volume, params, LPV_INJECT_VPLS, vplCount);
    dispatch(rec, *this, bindings, volume, params, LPV_RESOLVE_LIGHT, volume.cellCount());
}

void LpvInjectPass::recordSurfels(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings,
                                  const GridPlacement& placement, uint32_t surfelCount, bool oriented,
                                  const SceneSurfels* scene) const {
    assert(placement.size == volume.size);
    gpu::LpvInjectParams params = paramsFor(placement, volume, LPV_INJECT_SURFELS);
    params.itemCount = surfelCount;
    params.orientedBlocking = oriented ? 1u : 0u;
    const bool keepScene = scene && !scene->reinject;
    // The scene's sums are the last of the sources (lpv_types.h): keeping them clears the rest.
    const VkDeviceSize sceneSums = VkDeviceSize(volume.cellCount()) * LPV_GEOMETRY_SUM_VALUES * sizeof(int64_t);
    clear(rec, volume.geometryInjection, keepScene ? volume.geometryInjection.size - sceneSums : VK_WHOLE_SIZE);
    if (surfelCount > 0) dispatch(rec, *this, bindings, volume, params, LPV_INJECT_SURFELS, surfelCount);
    if (scene && scene->reinject && scene->count > 0) {
        params.itemCount = scene->count;
        dispatch(rec, *this, *scene->bindings, volume, params, LPV_INJECT_SURFELS, scene->count);
    }
    dispatch(rec, *this, bindings, volume, params, LPV_RESOLVE_GEOMETRY, volume.cellCount());
}

void LpvInjectPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    destroyBuffer(ctx, emptyInput);
    *this = {};
}

}  // namespace lpv
