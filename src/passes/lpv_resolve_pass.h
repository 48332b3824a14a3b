// LPV resolve (shaders/lpv_resolve.comp.glsl): the cascades' accumulated SH, looked up per pixel
// (trilinear, offset along the normal, blended across cascade borders), as irradiance / pi into an
// RGBA16F storage image (RenderTargets::indirectLight when the LPV is the only GI,
// else RenderTargets::lpvLight for the GI combine pass). Inputs: G-buffer depth and normal, the
// views buffer, the volumes' accumulated buffers and, optionally, the SSDO bent cone image
// (the irradiance is then looked up through the cone). The volumes must outlive the pass.
#pragma once

#include <vector>

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "lpv/lpv_volume.h"
#include "lpv_types.h"
#include "renderer/render_targets.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

class VulkanContext;
class PassRecorder;

struct LpvResolvePass {
    ComputeProgram program;
    VkDescriptorSet set = VK_NULL_HANDLE;
    Buffer params;  // host-visible LpvResolveParams
    bool bentCone = false;
    uint32_t width = 0, height = 0, factor = 1;
    PassIo io;

    // volumes: the cascades, innermost first (at most LPV_MAX_CASCADES).
    // output: the image written (the size it runs at); bentCone: null for the plain normal
    // lookup; downsampled: null to read the full-resolution G-buffer, else the downsampled one
    // (ssdo_downsample_pass) whose size the output has.
    void create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& targets, const Buffer& views,
                const std::vector<LpvVolume>& volumes, const Image& output, const Image* bentCone = nullptr,
                const SsdoTargets* downsampled = nullptr);
    // resolveParams.width, height and factor are the pass's own (its output's size).
    void update(const gpu::LpvResolveParams& resolveParams);
    void record(const PassRecorder& rec) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
