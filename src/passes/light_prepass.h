// Light pre-pass (deferred lighting, Schneider 2013, chapter 7): one full-screen triangle per light,
// scissored to the light's screen bounds, additively accumulating diffuse (E/pi) and
// normalised Blinn-Phong specular light into two RGBA16F buffers.
// Inputs: depth, normalSpecPower, shadow maps, the lights buffer. Outputs: diffuseLight and
// specularLight (colour attachments).
#pragma once

#include "core/vk_resources.h"
#include "renderer/frame_data.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct LightPrepass {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;

    void create(VulkanContext& ctx, VkDescriptorPool pool, const GpuScene& scene, const RenderTargets& targets,
                const Buffer& lights);
    void record(const PassRecorder& rec, const FrameData& frame) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
