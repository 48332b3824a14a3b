// Temporal accumulation of full-resolution SSDO results with reprojection and a disocclusion test
// (shaders/ssdo_temporal.comp.glsl); off by default (ssdo.temporal). The pass owns its history: two
// sets of RGBA16F images and R32F depths that swap every frame.
// Inputs at entry: depth D32 in DEPTH_READ_ONLY_OPTIMAL, normal and the sources (RGBA16F, e.g.
// SsdoTargets::result(kSsdoGi)) in SHADER_READ_ONLY_OPTIMAL, all at full resolution; unchanged at
// exit. result(i) is in SHADER_READ_ONLY_OPTIMAL after record().
#pragma once

#include <array>
#include <vector>

#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class GpuTimer;
class VulkanContext;

struct SsdoTemporalPass {
    static constexpr uint32_t kMaxImages = 4;

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;
    std::array<std::vector<Image>, 2> accumulated;  // [parity][image]
    std::array<Image, 2> depth;                     // [parity] R32F
    std::array<VkDescriptorSet, 2> sets{};          // writes parity p, reads 1 - p
    std::array<Buffer, 2> uniforms;
    uint32_t imageCount = 0;
    uint32_t current = 0;       // parity written by the next record()
    bool historyValid = false;  // false until the first record(), and after reset()

    void create(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t images);
    // May be called again to change the inputs, when no submitted work uses the pass.
    void bind(VulkanContext& ctx, VkImageView depthView, VkImageView normalView, const std::vector<const Image*>& sources);
    // previousView: the camera of the last recorded frame. blend: weight of this frame (0 < blend
    // <= 1); planeTolerance: relative to the view distance (0.02 = 2 cm at 1 m). Timer scope
    // "ssdo_temporal". Writes the uniforms into host memory: one record per submission.
    void record(VkCommandBuffer cmd, const gpu::ViewUniforms& view, const gpu::ViewUniforms& previousView, float blend,
                float planeTolerance = 0.02f, GpuTimer* timer = nullptr);
    const Image& result(uint32_t image) const { return accumulated[1 - current][image]; }
    void reset() { historyValid = false; }
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
