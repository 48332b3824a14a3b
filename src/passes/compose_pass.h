// Material compose (the second geometry pass of deferred lighting): redraws the visible
// geometry with depth EQUAL against the G-buffer depth and writes linear scene radiance
// = diffuse albedo * diffuse light + specular colour * specular light.
// Inputs: depth, diffuseLight, specularLight, indirectLight, materials, the environment's
// prefiltered chain and specular albedo table. Outputs: hdr and indirectRadiance (albedo *
// indirectLight plus the environment's specular reflection, the indirect AOV).
#pragma once

#include "renderer/draw_geometry.h"
#include "renderer/environment_lighting.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct ComposePass {
    GeometryPipelines pipelines;
    VkDescriptorSetLayout lightSetLayout = VK_NULL_HANDLE;
    VkDescriptorSet lightSet = VK_NULL_HANDLE;
    Buffer params;  // gpu::ComposeParams, host-visible (update() before the frame is recorded)

    void create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& targets,
                const EnvironmentLighting& environment);
    void update(const gpu::ComposeParams& composeParams) const;
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
