// What the passes that draw the scene's geometry share (shadow, RSM, G-buffer, compose), so that
// their pipelines and draw loops cannot drift apart: the pipeline pair, the draw loop (the right
// pipeline per material, culled or double-sided, binding the scene set (0) and each material's
// set (1)), the viewport and a colour attachment.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "core/vk_pipeline.h"
#include "renderer/frame_data.h"

namespace lpv {

struct GeometryPipelines {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline singleSided = VK_NULL_HANDLE;  // back faces culled (glTF default)
    VkPipeline doubleSided = VK_NULL_HANDLE;
    // When set, the draws of unmasked materials use it: a variant without the alpha test (the
    // shadow pass's depth-only pipeline, which needs no fragment shader at all).
    VkPipeline unmasked = VK_NULL_HANDLE;
    // Point- and line-list variants (one pixel wide, no culling); a pass without them skips the
    // scene's point and line draws (scene.h, Topology).
    VkPipeline lines = VK_NULL_HANDLE;
    VkPipeline points = VK_NULL_HANDLE;
};

// The layout (scene set, material set, `extraSet` when given; DrawPushConstants for the vertex and
// fragment stages) and the pipeline of `desc` (its layout is filled in): back faces culled and
// double-sided, or one pipeline for both when `cullBackFaces` is false; with `pointsAndLines`
// also the point- and line-list pipelines (the G-buffer and compose passes).
GeometryPipelines createGeometryPipelines(VulkanContext& ctx, const GpuScene& scene, GraphicsPipelineDesc desc,
                                          VkDescriptorSetLayout extraSet = VK_NULL_HANDLE, bool cullBackFaces = true,
                                          bool pointsAndLines = false);
void destroyGeometryPipelines(VulkanContext& ctx, GeometryPipelines& pipelines);

// passIndex goes to DrawPushConstants::passIndex (the RSM layer in the RSM pass); point and
// line draws get DRAW_PASS_POINTS_AND_LINES instead (only passes with their pipelines draw them).
void drawGeometry(VkCommandBuffer cmd, const FrameData& frame, const GeometryPipelines& pipelines,
                  const std::vector<uint32_t>& draws, uint32_t viewIndex, uint32_t passIndex = 0);

void setViewportAndScissor(VkCommandBuffer cmd, uint32_t width, uint32_t height);

// A colour attachment in COLOR_ATTACHMENT_OPTIMAL, stored; cleared to zero or loaded.
VkRenderingAttachmentInfo colorAttachment(const Image& image, bool clear);

}  // namespace lpv
