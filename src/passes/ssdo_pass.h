// SSAO / SSDO compute pass (shaders/ssdo.comp.glsl): visibility, bent normal and cone, the ambient
// (direct) term and the one-bounce term from a G-buffer, at whatever resolution its inputs have
// (full, or the downsampled G-buffer of ssdo_downsample_pass). The CPU reference
// src/ssdo/ssdo_reference.h computes the same per-pixel estimate.
//
// Inputs (sampled with texelFetch, all the same size):
//   depth   D32_SFLOAT (the G-buffer) or R32_SFLOAT (the downsampled depth): z/w in [0, 1],
//           1 = background
//   normal  RGBA16F world normal xyz (normalSpecPower)
//   light   RGBA16F direct diffuse light E / pi (light pre-pass)
//   albedo  diffuse albedo (RGBA8 sRGB or RGBA16F linear)
// The blocker's radiance for the bounce is light * albedo; to pass a ready radiance image, bind
// it as `light` and a white image as `albedo`.
// Outputs: the four RGBA16F images of SsdoOutput (ssdo/ssdo_targets.h).
#pragma once

#include <array>
#include <vector>

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"
#include "sh.h"
#include "ssdo/ssdo_reference.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoSources {
    const Image* depth = nullptr;
    const Image* normal = nullptr;
    const Image* light = nullptr;
    const Image* albedo = nullptr;
};

// The uniforms for a camera, an SH9 ambient radiance and the settings (the same struct the CPU
// reference takes, so a test can run both on one description).
// factor: 1 when the pass reads the full-resolution G-buffer, 2 or 4 on the downsampled one
// (view.viewport must then hold the full size).
gpu::SsdoUniforms ssdoUniformsFor(const gpu::ViewUniforms& view, const SsdoSettings& settings, uint32_t factor = 1);

struct SsdoPass {
    // One descriptor set and one uniform buffer per input/output combination.
    struct Bindings {
        VkDescriptorSet set = VK_NULL_HANDLE;
        Buffer uniforms;  // host-visible SsdoUniforms
        std::array<const Image*, kSsdoOutputCount> outputs{};
        PassIo io;  // the sources, the outputs and (bindLpv) the LPV's lookup grids
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;  // nearest, clamp (texelFetch ignores it)
    Buffer placeholder;                  // bound in place of absent LPV buffers

    void create(VulkanContext& ctx, uint32_t maxBindings = 4);
    // The LPV's buffers start as placeholders; bindLpv sets them.
    Bindings bind(VulkanContext& ctx, const SsdoSources& sources, const std::array<Image, kSsdoOutputCount>& outputs) const;
    // The LPV for SSDO_FLAG_LPV_GATHER: the resolve's LpvResolveParams buffer and the cascades'
    // lookup grids (LpvVolume::lookupGrid), innermost first (empty: placeholders). Call before
    // recording.
    void bindLpv(VulkanContext& ctx, Bindings& bindings, const Buffer* resolveParams,
                 const std::vector<const Buffer*>& lookupGrids) const;
    // Writes `uniforms` into the bindings' buffer (host memory, read at submit: record one use per
    // Bindings per submission) and records the dispatch.
    void record(const PassRecorder& rec, const Bindings& bindings, const gpu::SsdoUniforms& uniforms) const;
    void destroyBindings(VulkanContext& ctx, Bindings& bindings) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
