// LPV injection (shaders/lpv_inject.comp.glsl): VPLs from a storage buffer of gpu::LpvVpl into a
// volume's propagation[0] and accumulated buffers, surfels (gpu::LpvSurfel) into its geometry and
// reflectance, both exactly as the CPU reference injects them (src/lpv/lpv_reference.h); with
// self-exclusion bins each VPL goes to its normal's bin (injectVplBinned). Each record clears its
// target, adds with 64-bit integer atomics, then resolves.
// Needs shaderInt64 and shaderBufferInt64Atomics (64-bit fixed-point sums, bit-for-bit repeatable),
// which VulkanContext enables where the device has them.
#pragma once

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "lpv/lpv_reference.h"
#include "lpv/lpv_volume.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

// Whether the device can run the injection (64-bit integer atomics on storage buffers).
bool supportsLpvInjection(VulkanContext& ctx);

// Fixed-point steps per unit of the light sums for VPLs of at most `fluxBound` total flux.
float lpvLightFixedScale(double fluxBound);

struct LpvInjectPass {
    // One descriptor set per volume and pair of input buffers.
    struct Bindings {
        VkDescriptorSet set = VK_NULL_HANDLE;
        const Buffer* vpls = nullptr;     // the inputs bound (emptyInput where none)
        const Buffer* surfels = nullptr;
    };

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    Buffer emptyInput;  // bound in place of an input buffer the caller does not have

    // Throws InputError when the device lacks float atomics. maxBindings: how many bind() calls.
    void create(VulkanContext& ctx, uint32_t maxBindings = 8);
    // vpls / surfels may be null when that injection is not used with these bindings.
    Bindings bind(VulkanContext& ctx, const LpvVolume& volume, const Buffer* vpls, const Buffer* surfels) const;

    // Replaces propagation[0] and accumulated with the injected VPLs. fluxBound: an upper bound of
    // the VPLs' total flux in any channel (W), which sets the fixed-point scale.
    void recordVpls(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings, const GridPlacement& placement,
                    uint32_t vplCount, double fluxBound, float normalOffsetCells = 0.5f) const;
    // The scene's surfels (renderer/lpv_scene_surfels.h), bound on their own: their sums stay in
    // the volume between frames, and are made again only when `reinject` (the cascade moved).
    struct SceneSurfels {
        const Bindings* bindings = nullptr;
        uint32_t count = 0;
        bool reinject = true;
    };
    // Replaces the geometry with the surfels' clamped blocking, the reflectance with its albedo:
    // `surfelCount` surfels of `bindings` (RSM and G-buffer sources), and the scene's when given.
    // oriented: lpv.oriented_blocking (gpu::lpvSurfelBlocking).
    void recordSurfels(const PassRecorder& rec, const LpvVolume& volume, const Bindings& bindings,
                       const GridPlacement& placement, uint32_t surfelCount, bool oriented,
                       const SceneSurfels* scene = nullptr) const;
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
