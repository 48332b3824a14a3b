// Records the draws of one view with the right pipeline per material (culled or double-sided),
// binding the scene set (0) and each material's set (1). Shared by the shadow, G-buffer and
// compose passes so that their draw loops cannot drift apart.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "renderer/frame_data.h"

namespace lpv {

struct GeometryPipelines {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline singleSided = VK_NULL_HANDLE;  // back faces culled (glTF default)
    VkPipeline doubleSided = VK_NULL_HANDLE;
};

// passIndex goes to DrawPushConstants::passIndex (the RSM layer in the RSM pass).
void drawGeometry(VkCommandBuffer cmd, const FrameData& frame, const GeometryPipelines& pipelines,
                  const std::vector<uint32_t>& draws, uint32_t viewIndex, uint32_t passIndex = 0);

void setViewportAndScissor(VkCommandBuffer cmd, uint32_t width, uint32_t height);

}  // namespace lpv
