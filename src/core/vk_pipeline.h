// Shader modules, pipelines and descriptor sets with as little ceremony as Vulkan allows.
// Graphics pipelines use dynamic rendering (no render passes) and dynamic viewport/scissor.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace lpv {

class VulkanContext;

// Loads build/shaders/<name>.spv (name like "gbuffer.vert"). The folder is LPV_SHADER_DIR from
// the environment when set, else the build tree's. Throws InputError when the file is missing.
VkShaderModule loadShaderModule(VulkanContext& ctx, const std::string& name);

struct GraphicsPipelineDesc {
    std::string vertexShader;    // e.g. "gbuffer.vert"
    std::string fragmentShader;  // "" for depth-only pipelines
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkFormat> colorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    bool additiveBlend = false;  // ONE + ONE on every colour attachment
    bool depthBias = false;      // dynamic depth bias (shadow maps)
    bool depthClamp = false;
    uint32_t viewMask = 0;
};

VkPipeline createGraphicsPipeline(VulkanContext& ctx, const GraphicsPipelineDesc& desc);
VkPipeline createComputePipeline(VulkanContext& ctx, const std::string& shader, VkPipelineLayout layout);

struct BindingDesc {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
    uint32_t count = 1;
};

VkDescriptorSetLayout createSetLayout(VulkanContext& ctx, const std::vector<BindingDesc>& bindings);
VkPipelineLayout createPipelineLayout(VulkanContext& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                      uint32_t pushConstantBytes, VkShaderStageFlags pushStages);

// One pool big enough for the whole renderer; sets are freed with the pool.
VkDescriptorPool createDescriptorPool(VulkanContext& ctx, uint32_t maxSets);
VkDescriptorSet allocateSet(VulkanContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);

void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                          VkImageView view, VkSampler sampler, VkImageLayout layout);

}  // namespace lpv
