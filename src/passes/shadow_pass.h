// Shadow maps: depth from each light's view. Spot lights: perspective over the cone;
// directional lights: orthographic fitted to the scene bounds; point lights: six cube faces.
// Alpha-masked casters are cut out here too. Inputs: scene, shadow views. Outputs:
// RenderTargets::shadowMaps and pointShadowMaps (DEPTH_READ_ONLY_OPTIMAL afterwards).
#pragma once

#include "renderer/draw_geometry.h"

namespace lpv {

class VulkanContext;

struct ShadowPass {
    GeometryPipelines pipelines;

    void create(VulkanContext& ctx, const GpuScene& scene);
    void record(VkCommandBuffer cmd, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
