#include "renderer/memory_plan.h"

#include <algorithm>

#include "config/config.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "core/vk_resources.h"
#include "passes/bloom_pass.h"
#include "passes/fxaa_pass.h"
#include "renderer/gpu_scene.h"
#include "renderer/light_setup.h"
#include "renderer/render_targets.h"
#include "scene/scene.h"

namespace lpv {

namespace {

// The heap device-local images and buffers come from: the largest device-local one.
uint64_t deviceLocalHeapBytes(const VulkanContext& ctx) {
    uint64_t largest = 0;
    const VkPhysicalDeviceMemoryProperties& memory = ctx.memoryProperties;
    for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
        if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            largest = std::max<uint64_t>(largest, memory.memoryHeaps[i].size);
    return largest;
}

}  // namespace

void MemoryPlan::add(std::string what, uint64_t bytes, uint64_t largestAllocation) {
    items.push_back({std::move(what), bytes, largestAllocation});
}

void MemoryPlan::addImage(const ImageDesc& desc) { addImages(desc.name, {desc}); }

void MemoryPlan::addImages(std::string what, const std::vector<ImageDesc>& descs) {
    uint64_t bytes = 0, largest = 0;
    for (const ImageDesc& desc : descs) {
        bytes += imageDescBytes(desc);
        largest = std::max(largest, imageDescBytes(desc));
        images.push_back(desc);
    }
    add(std::move(what), bytes, largest);
}

void MemoryPlan::addBuffer(std::string what, uint64_t bytes) { add(std::move(what), bytes, bytes); }

uint64_t MemoryPlan::total() const {
    uint64_t sum = 0;
    for (const MemoryItem& item : items) sum += item.bytes;
    return sum;
}

MemoryPlan planRendererMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs) {
    MemoryPlan plan;
    planSceneMemory(scene, plan);
    uint32_t shadowLayers = 0, pointLights = 0;
    countShadowMaps(scene, shadowLayers, pointLights);
    planRenderTargetMemory(config.width, config.height, shadowLayers, config.shadowResolution, pointLights,
                           config.pointShadowResolution, plan);
    plan.addImages("the bloom levels (bloom.levels)",
                   bloomLevelDescs(config.width, config.height, config.bloom ? uint32_t(config.bloomLevels) : 0u));
    plan.addImage(fxaaSourceDesc(config.width, config.height));
    if (GiMemoryPlanner planGi = findGiMethod(config.giMethod).planMemory) planGi(scene, config, aovs, plan);
    return plan;
}

void checkMemoryPlan(const VulkanContext& ctx, const MemoryPlan& plan) {
    for (const ImageDesc& image : plan.images) checkImageLimits(ctx, image);
    for (const MemoryItem& item : plan.items)
        if (ctx.maxMemoryAllocationSize > 0 && item.largestAllocation > ctx.maxMemoryAllocationSize)
            throw InputError(item.what + ": " + mebibytesText(item.largestAllocation) +
                             " in one allocation, over the device's limit of " + mebibytesText(ctx.maxMemoryAllocationSize));
    const uint64_t heap = deviceLocalHeapBytes(ctx);
    if (heap == 0 || plan.total() <= heap) return;
    std::vector<MemoryItem> largest = plan.items;
    std::sort(largest.begin(), largest.end(), [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
    std::string what;
    for (size_t i = 0; i < std::min<size_t>(3, largest.size()); ++i)
        what += (i ? "; " : "") + largest[i].what + ": " + mebibytesText(largest[i].bytes);
    throw InputError("the frame's resources need " + mebibytesText(plan.total()) + " of device memory, more than the device's " +
                     mebibytesText(heap) + " heap; the largest: " + what);
}

}  // namespace lpv
