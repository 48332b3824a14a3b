// G-buffer (the geometry pass of deferred lighting): depth, world normal with specular power,
// diffuse albedo, specular colour with roughness. Inputs: scene, camera draws. Outputs:
// RenderTargets::depth, normalSpecPower, albedo and specularRoughness (attachments).
#pragma once

#include "renderer/draw_geometry.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct GBufferPass {
    GeometryPipelines pipelines;

    void create(VulkanContext& ctx, const GpuScene& scene);
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
