// The device memory a renderer's resources will take, added up before the first of them is made,
// so that a scene or a config too large for the device is refused with one error line before any
// work (and not part-way through, or by a driver abort). Each module that allocates adds its own
// items beside the code that allocates them (planRenderTargetMemory, planSceneMemory, the GI
// methods' planMemory in their registry entries); tests/test_memory_plan.cpp keeps the plan
// within a few percent of what is really allocated.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/vk_resources.h"

namespace lpv {

class VulkanContext;
struct Config;
struct Scene;

struct MemoryItem {
    std::string what;                // names the resource and the keys that size it
    uint64_t bytes = 0;              // all of its allocations together
    uint64_t largestAllocation = 0;  // its largest single allocation
};

struct MemoryPlan {
    std::vector<MemoryItem> items;
    std::vector<ImageDesc> images;  // every image in the items, checked against the image limits

    void add(std::string what, uint64_t bytes, uint64_t largestAllocation);
    void addImage(const ImageDesc& desc);  // one image: desc.name, imageDescBytes(desc)
    // Several images as one item (`what`), each also checked against the image limits.
    void addImages(std::string what, const std::vector<ImageDesc>& descs);
    void addBuffer(std::string what, uint64_t bytes);  // one device-local buffer
    uint64_t total() const;
};

// Everything a Renderer for `scene` and `config` allocates in device-local memory: the scene's
// buffers and textures, the render targets and shadow maps, the post-processing images and the GI
// method's resources. Not counted: host-visible uniform and staging buffers, the environment map
// (its size is known only once the file is read; at most a few tens of MiB) and buffers under
// 1 MiB whose size does not follow any key.
MemoryPlan planRendererMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs);

// Throws InputError when an image exceeds the device's image limits (checkImageLimits), an item's
// largest allocation exceeds its maxMemoryAllocationSize, or the plan's total exceeds its largest
// device-local heap; the line names the need, the limit and the resources with the keys that
// size them.
void checkMemoryPlan(const VulkanContext& ctx, const MemoryPlan& plan);

}  // namespace lpv
