// The scene uploaded to the GPU: vertex/index/transform/material buffers, textures with mip
// chains, samplers, and the descriptor sets every geometry pass binds (set 0: scene buffers,
// set 1: one material's textures).
#pragma once

#include <map>
#include <tuple>
#include <vector>

#include "core/vk_resources.h"
#include "scene/scene.h"

namespace lpv {

struct MemoryPlan;

class VulkanContext;

struct GpuScene {
    Buffer vertices;
    Buffer indices;
    Buffer transforms;  // gpu::ObjectTransform per Scene::worldFromObject
    Buffer materials;   // gpu::MaterialParams per Scene::materials
    Buffer views;       // gpu::ViewUniforms, host-visible: [0] camera, then shadow views
    uint32_t maxViews = 0;
    std::vector<Image> textures;
    Image whiteTexture;
    Image flatNormalTexture;
    std::map<std::tuple<WrapMode, WrapMode, bool>, VkSampler> samplers;

    VkDescriptorSetLayout sceneSetLayout = VK_NULL_HANDLE;     // set 0
    VkDescriptorSetLayout materialSetLayout = VK_NULL_HANDLE;  // set 1
    VkDescriptorSet sceneSet = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> materialSets;
    std::vector<bool> materialMasked;      // alphaMode MASK
    std::vector<bool> materialDoubleSided;
    uint64_t textureBytes = 0;
};

// Adds the vertex and index buffers and the textures uploadScene will allocate to `plan`.
void planSceneMemory(const Scene& scene, MemoryPlan& plan);
GpuScene uploadScene(VulkanContext& ctx, const Scene& scene, VkDescriptorPool pool, uint32_t maxViews, float anisotropy);
void destroyGpuScene(VulkanContext& ctx, GpuScene& gpuScene);

}  // namespace lpv
