// Shadow maps: depth from each light's view. Spot lights: perspective over the cone;
// directional lights: orthographic fitted to the scene bounds; point lights: six cube faces.
// Alpha-masked casters are cut out here too. Inputs: scene, shadow views. Outputs:
// RenderTargets::shadowMaps and pointShadowMaps (as depth attachments).
#pragma once

#include "renderer/draw_geometry.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct ShadowPass {
    GeometryPipelines pipelines;

    void create(VulkanContext& ctx, const GpuScene& scene);
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
