#include "core/vk_pipeline.h"

#include <cassert>

#include <algorithm>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/vk_context.h"

namespace lpv {

namespace {
std::string shaderDirectory() {
    if (const char* env = std::getenv("LPV_SHADER_DIR")) return env;
    return LPV_SHADER_DIR;
}
}  // namespace

VkShaderModule loadShaderModule(VulkanContext& ctx, const std::string& name) {
    std::string path = shaderDirectory() + "/" + name + ".spv";
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": shader not found (build the project, or set LPV_SHADER_DIR)");
    std::vector<char> code((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (code.empty() || code.size() % 4 != 0) throw InputError(path + ": not a SPIR-V file");
    VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                  .codeSize = code.size(),
                                  .pCode = reinterpret_cast<const uint32_t*>(code.data())};
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(ctx.device, &info, nullptr, &module));
    return module;
}

VkPipeline createGraphicsPipeline(VulkanContext& ctx, const GraphicsPipelineDesc& desc) {
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    VkShaderModule vert = loadShaderModule(ctx, desc.vertexShader);
    stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                      .stage = VK_SHADER_STAGE_VERTEX_BIT,
                      .module = vert,
                      .pName = "main"});
    VkShaderModule frag = VK_NULL_HANDLE;
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < desc.fragmentSpecialization.size(); ++i)
        entries.push_back({.constantID = i, .offset = uint32_t(i * sizeof(uint32_t)), .size = sizeof(uint32_t)});
    const VkSpecializationInfo specialization{.mapEntryCount = uint32_t(entries.size()),
                                              .pMapEntries = entries.data(),
                                              .dataSize = desc.fragmentSpecialization.size() * sizeof(uint32_t),
                                              .pData = desc.fragmentSpecialization.data()};
    if (!desc.fragmentShader.empty()) {
        frag = loadShaderModule(ctx, desc.fragmentShader);
        stages.push_back({.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                          .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
                          .module = frag,
                          .pName = "main",
                          .pSpecializationInfo = entries.empty() ? nullptr : &specialization});
    }
    VkPipelineVertexInputStateCreateInfo vertexInput{.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                                    .topology = desc.topology};
    VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                               .viewportCount = 1,
                                               .scissorCount = 1};
    VkPipelineRasterizationStateCreateInfo raster{.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
                                                  .depthClampEnable = desc.depthClamp,
                                                  .polygonMode = VK_POLYGON_MODE_FILL,
                                                  .cullMode = desc.cullMode,
                                                  .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE,
                                                  .depthBiasEnable = desc.depthBias,
                                                  .lineWidth = 1.0f};
    VkPipelineMultisampleStateCreateInfo multisample{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                                     .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    VkPipelineDepthStencilStateCreateInfo depth{.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
                                                .depthTestEnable = desc.depthTest,
                                                .depthWriteEnable = desc.depthWrite,
                                                .depthCompareOp = desc.depthCompare};
    std::vector<VkPipelineColorBlendAttachmentState> blends(
        desc.colorFormats.size(),
        VkPipelineColorBlendAttachmentState{.blendEnable = desc.additiveBlend,
                                            .srcColorBlendFactor = VK_BLEND_FACTOR_ONE,
                                            .dstColorBlendFactor = VK_BLEND_FACTOR_ONE,
                                            .colorBlendOp = VK_BLEND_OP_ADD,
                                            .srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                            .dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE,
                                            .alphaBlendOp = VK_BLEND_OP_ADD,
                                            .colorWriteMask = 0xF});
    VkPipelineColorBlendStateCreateInfo blend{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                              .attachmentCount = uint32_t(blends.size()),
                                              .pAttachments = blends.data()};
    std::vector<VkDynamicState> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (desc.depthBias) dynamicStates.push_back(VK_DYNAMIC_STATE_DEPTH_BIAS);
    VkPipelineDynamicStateCreateInfo dynamic{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                             .dynamicStateCount = uint32_t(dynamicStates.size()),
                                             .pDynamicStates = dynamicStates.data()};
    VkPipelineRenderingCreateInfo rendering{.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
                                            .viewMask = desc.viewMask,
                                            .colorAttachmentCount = uint32_t(desc.colorFormats.size()),
                                            .pColorAttachmentFormats = desc.colorFormats.data(),
                                            .depthAttachmentFormat = desc.depthFormat};
    VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                      .pNext = &rendering,
                                      .stageCount = uint32_t(stages.size()),
                                      .pStages = stages.data(),
                                      .pVertexInputState = &vertexInput,
                                      .pInputAssemblyState = &assembly,
                                      .pViewportState = &viewport,
                                      .pRasterizationState = &raster,
                                      .pMultisampleState = &multisample,
                                      .pDepthStencilState = &depth,
                                      .pColorBlendState = &blend,
                                      .pDynamicState = &dynamic,
                                      .layout = desc.layout};
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    vkDestroyShaderModule(ctx.device, vert, nullptr);
    if (frag) vkDestroyShaderModule(ctx.device, frag, nullptr);
    return pipeline;
}

VkPipeline createComputePipeline(VulkanContext& ctx, const std::string& shader, VkPipelineLayout layout,
                                 const std::vector<uint32_t>& specialization) {
    VkShaderModule module = loadShaderModule(ctx, shader);
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < specialization.size(); ++i)
        entries.push_back({.constantID = i, .offset = uint32_t(i * sizeof(uint32_t)), .size = sizeof(uint32_t)});
    const VkSpecializationInfo specializationInfo{.mapEntryCount = uint32_t(entries.size()),
                                                  .pMapEntries = entries.data(),
                                                  .dataSize = specialization.size() * sizeof(uint32_t),
                                                  .pData = specialization.data()};
    VkComputePipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
                                     .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                                               .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                                               .module = module,
                                               .pName = "main",
                                               .pSpecializationInfo = specialization.empty() ? nullptr : &specializationInfo},
                                     .layout = layout};
    VkPipeline pipeline;
    VK_CHECK(vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    vkDestroyShaderModule(ctx.device, module, nullptr);
    return pipeline;
}

VkDescriptorSetLayout createSetLayout(VulkanContext& ctx, const std::vector<BindingDesc>& bindings) {
    std::vector<VkDescriptorSetLayoutBinding> vkBindings;
    for (const BindingDesc& b : bindings)
        vkBindings.push_back({.binding = b.binding, .descriptorType = b.type, .descriptorCount = b.count, .stageFlags = b.stages});
    VkDescriptorSetLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                         .bindingCount = uint32_t(vkBindings.size()),
                                         .pBindings = vkBindings.data()};
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &layout));
    return layout;
}

VkPipelineLayout createPipelineLayout(VulkanContext& ctx, const std::vector<VkDescriptorSetLayout>& sets,
                                      uint32_t pushConstantBytes, VkShaderStageFlags pushStages) {
    VkPushConstantRange range{.stageFlags = pushStages, .offset = 0, .size = pushConstantBytes};
    VkPipelineLayoutCreateInfo info{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                    .setLayoutCount = uint32_t(sets.size()),
                                    .pSetLayouts = sets.data(),
                                    .pushConstantRangeCount = pushConstantBytes ? 1u : 0u,
                                    .pPushConstantRanges = &range};
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &info, nullptr, &layout));
    return layout;
}

ComputeProgram createComputeProgram(VulkanContext& ctx, const std::string& shader, const std::vector<BindingDesc>& bindings,
                                    uint32_t pushConstantBytes) {
    ComputeProgram program;
    program.setLayout = createSetLayout(ctx, bindings);
    program.layout = createPipelineLayout(ctx, {program.setLayout}, pushConstantBytes, VK_SHADER_STAGE_COMPUTE_BIT);
    program.pipeline = createComputePipeline(ctx, shader, program.layout);
    return program;
}

void dispatchCompute(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, const glm::uvec3& invocations,
                     const glm::uvec3& groupSize, const void* push, uint32_t pushBytes) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, program.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, program.layout, 0, 1, &set, 0, nullptr);
    if (pushBytes > 0) vkCmdPushConstants(cmd, program.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes, push);
    const glm::uvec3 groups = (invocations + groupSize - 1u) / groupSize;
    vkCmdDispatch(cmd, groups.x, groups.y, groups.z);
}

void dispatchCompute2D(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, uint32_t width,
                       uint32_t height, uint32_t groupSize, const void* push, uint32_t pushBytes) {
    dispatchCompute(cmd, program, set, {width, height, 1}, {groupSize, groupSize, 1}, push, pushBytes);
}

void dispatchCompute1D(VkCommandBuffer cmd, const ComputeProgram& program, VkDescriptorSet set, uint32_t count,
                       uint32_t groupSize, const void* push, uint32_t pushBytes) {
    dispatchCompute(cmd, program, set, {count, 1, 1}, {groupSize, 1, 1}, push, pushBytes);
}

void destroyComputeProgram(VulkanContext& ctx, ComputeProgram& program) {
    vkDestroyPipeline(ctx.device, program.pipeline, nullptr);
    vkDestroyPipelineLayout(ctx.device, program.layout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, program.setLayout, nullptr);
    program = {};
}

VkDescriptorPool createDescriptorPoolFor(VulkanContext& ctx, const std::vector<BindingDesc>& bindings, uint32_t sets) {
    std::vector<VkDescriptorPoolSize> sizes;
    for (const BindingDesc& b : bindings) {
        auto same = std::find_if(sizes.begin(), sizes.end(), [&](const VkDescriptorPoolSize& s) { return s.type == b.type; });
        if (same != sizes.end())
            same->descriptorCount += b.count * sets;
        else
            sizes.push_back({b.type, b.count * sets});
    }
    VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                    .maxSets = sets,
                                    .poolSizeCount = uint32_t(sizes.size()),
                                    .pPoolSizes = sizes.data()};
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &info, nullptr, &pool));
    return pool;
}

VkDescriptorPool createDescriptorPool(VulkanContext& ctx, uint32_t maxSets) {
    std::vector<VkDescriptorPoolSize> sizes = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, maxSets * 2},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, maxSets * 4},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maxSets * 8},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, maxSets * 4},
        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, maxSets * 4},
    };
    VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                    .maxSets = maxSets,
                                    .poolSizeCount = uint32_t(sizes.size()),
                                    .pPoolSizes = sizes.data()};
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &info, nullptr, &pool));
    return pool;
}

VkDescriptorSet allocateSet(VulkanContext& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                     .descriptorPool = pool,
                                     .descriptorSetCount = 1,
                                     .pSetLayouts = &layout};
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &info, &set));
    return set;
}

void writeBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                           VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
    VkDescriptorBufferInfo info{buffer, offset, range};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = binding,
                               .descriptorCount = 1,
                               .descriptorType = type,
                               .pBufferInfo = &info};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

void writeTexelBufferDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkBufferView view) {
    writeTexelBufferArrayDescriptor(ctx, set, binding, {view}, 1);
}

void writeTexelBufferArrayDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding,
                                     const std::vector<VkBufferView>& views, uint32_t count) {
    assert(!views.empty());
    std::vector<VkBufferView> filled(count);
    for (uint32_t i = 0; i < count; ++i) filled[i] = views[std::min<size_t>(i, views.size() - 1)];
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = binding,
                               .descriptorCount = count,
                               .descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                               .pTexelBufferView = filled.data()};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

void writeImageDescriptor(VulkanContext& ctx, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                          VkImageView view, VkSampler sampler, VkImageLayout layout) {
    VkDescriptorImageInfo info{sampler, view, layout};
    VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                               .dstSet = set,
                               .dstBinding = binding,
                               .descriptorCount = 1,
                               .descriptorType = type,
                               .pImageInfo = &info};
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
}

}  // namespace lpv
