// Material compose (the second geometry pass of deferred lighting): redraws the visible
// geometry with depth EQUAL against the G-buffer depth and writes linear scene radiance
// = diffuse albedo * diffuse light + specular colour * specular light.
// Inputs: depth, diffuseLight, specularLight, indirectLight, materials. Outputs: hdr and
// indirectRadiance (albedo * indirectLight, the indirect AOV).
#pragma once

#include "renderer/draw_geometry.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct ComposePass {
    GeometryPipelines pipelines;
    VkDescriptorSetLayout lightSetLayout = VK_NULL_HANDLE;
    VkDescriptorSet lightSet = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& targets);
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
