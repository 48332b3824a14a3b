// Material compose of deferred lighting, a full-screen fragment pass: per pixel, linear scene
// radiance = diffuse albedo * (diffuse + indirect light) + specular colour * specular light, from
// the material the G-buffer stored (albedo, specular colour, roughness), so the geometry is not
// drawn a second time.
// Inputs: depth, normalSpecPower, albedo, specularRoughness, diffuseLight, specularLight,
// indirectLight, the camera, the environment's prefiltered chain and specular albedo table.
// Outputs: hdr and indirectRadiance (albedo * indirectLight plus the environment's specular
// reflection, the indirect AOV); background pixels keep the cleared zero.
#pragma once

#include "renderer/environment_lighting.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;
struct GpuScene;

struct ComposePass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;             // without the environment's reflection
    VkPipeline environmentPipeline = VK_NULL_HANDLE;  // with it (COMPOSE_ENVIRONMENT_SPECULAR)
    Buffer params;  // gpu::ComposeParams, host-visible (update() before the frame is recorded)
    uint32_t flags = 0;  // the last update()'s ComposeParams::flags: which pipeline record() binds

    void create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& targets,
                const EnvironmentLighting& environment);
    void update(const gpu::ComposeParams& composeParams);
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
