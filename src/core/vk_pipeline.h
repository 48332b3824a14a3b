// Shader modules, pipelines and descriptor sets with as little ceremony as Vulkan allows.
// Graphics pipelines use dynamic rendering (no render passes) and dynamic viewport/scissor.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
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
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    bool additiveBlend = false;  // ONE + ONE on every colour attachment
    bool depthBias = false;      // dynamic depth bias (shadow maps)
    bool depthClamp = false;
    uint32_t viewMask = 0;
    // Values of the fragment shader's uint specialization constants 0, 1, ... (none: its defaults).
    std::vector<uint32_t> fragmentSpecialization;
};

VkPipeline createGraphicsPipeline(VulkanContext& ctx, const GraphicsPipelineDesc& desc);
// `specialization`: values of the shader's uint specialization constants 0, 1, ... (none: the
// shader's defaults).
VkPipeline createComputePipeline(VulkanContext& ctx, const std::string& shader, VkPipelineLayout layout,
                                 const std::vector<uint32_t>& specialization = {});

struct BindingDesc {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
    uint32_t count = 1;
};

VkDescriptorSetLayout createSetLayout(VulkanContext& ctx, const std::vector<BindingDesc>& bindings);
VkPipelineLayout createPipelineLayout(VulkanContext& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                      uint32_t pushConstantBytes, VkShaderStageFlags pushStages);

// A compute shader with one descriptor set layout and optional push constants: what every
// full-screen compute pass holds (the descriptor set itself is the pass's own).
struct ComputeProgram {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

ComputeProgram createComputeProgram(VulkanContext& ctx, const std::string& shader, const std::vector<BindingDesc>& bindings,
                                    uint32_t pushConstantBytes = 0);
// The one dispatch helper: binds the program and `set`, pushes `pushBytes` of `push` (if any) and
// dispatches enough groups of `groupSize` (the shader's local size) to cover `invocations`.
void dispatchCompute(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, const glm::uvec3& invocations,
                     const glm::uvec3& groupSize, const void* push = nullptr, uint32_t pushBytes = 0);
// Its 2-D (groupSize x groupSize groups over width x height) and 1-D forms.
void dispatchCompute2D(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, uint32_t width,
                       uint32_t height, uint32_t groupSize = 8, const void* push = nullptr, uint32_t pushBytes = 0);
void dispatchCompute1D(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, uint32_t count,
                       uint32_t groupSize, const void* push = nullptr, uint32_t pushBytes = 0);
void destroyComputeProgram(VulkanContext& ctx, ComputeProgram& program);

// One pool big enough for the whole renderer; sets are freed with the pool.
VkDescriptorPool createDescriptorPool(VulkanContext& ctx, uint32_t maxSets);
// A pool that holds exactly `sets` sets of the layout `bindings` describes (a pass that owns its
// sets sizes its pool from its binding list).
VkDescriptorPool createDescriptorPoolFor(VulkanContext& ctx, const std::vector<BindingDesc>& bindings, uint32_t sets);
VkDescriptorSet allocateSet(VulkanContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);

void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
// A uniform texel buffer binding through the buffer's texel view (createTexelView), and an array
// binding of `count` of them from `views`; slots past its end repeat the last view, so that every
// descriptor is valid when a shader reads fewer.
void writeTexelBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkBufferView view);
void writeTexelBufferArrayDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding,
                                     const std::vector<VkBufferView>& views, uint32_t count);
void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                          VkImageView view, VkSampler sampler, VkImageLayout layout);

}  // namespace lpv
