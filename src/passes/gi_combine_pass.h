// GI combine pass (shaders/gi_combine.comp.glsl): writes RenderTargets::indirectLight from the
// parts the gi.method uses: the SH ambient irradiance, the LPV resolve's light image and the
// SSAO/SSDO gi image (docs/SSDO.md, "Composition order"). Inputs: depth, normal, those images.
#pragma once

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"
#include "renderer/render_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct GiCombinePass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    Buffer params;  // host-visible GiCombineParams
    PassIo io;

    // lpvLight, screenSpaceGi: null when the method has no such part (the slot then holds the
    // normal image, which the shader does not read).
    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, const Image* lpvLight,
                const Image* screenSpaceGi);
    void update(const gpu::GiCombineParams& combineParams);
    void record(const PassRecorder& rec, const RenderTargets& targets) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
