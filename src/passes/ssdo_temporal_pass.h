// Temporal accumulation of full-resolution SSDO results with reprojection and a disocclusion test
// (shaders/ssdo_temporal.comp.glsl); off by default (ssdo.temporal). The pass owns its history: two
// sets of RGBA16F images and R32F depths that swap every frame.
// Inputs: depth D32, normal and the sources (RGBA16F, e.g. SsdoTargets::result(kSsdoGi)), all at
// full resolution. result(i) holds the accumulation after record().
#pragma once

#include <array>
#include <vector>

#include "core/resource_sync.h"
#include "core/vk_pipeline.h"
#include "core/vk_resources.h"
#include "gpu_types.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoTemporalPass {
    static constexpr uint32_t kMaxImages = 4;

    VkDescriptorPool pool = VK_NULL_HANDLE;
    ComputeProgram program;
    VkSampler sampler = VK_NULL_HANDLE;
    std::array<std::vector<Image>, 2> accumulated;  // [parity][image]
    std::array<Image, 2> depth;                     // [parity] R32F
    std::array<VkDescriptorSet, 2> sets{};          // writes parity p, reads 1 - p
    std::array<PassIo, 2> io;                       // [parity]
    std::array<Buffer, 2> uniforms;
    uint32_t imageCount = 0;
    uint32_t current = 0;       // parity written by the next record()
    bool historyValid = false;  // false until the first record(), and after reset()

    void create(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t images);
    // May be called again to change the inputs, when no submitted work uses the pass.
    void bind(VulkanContext& ctx, const Image& depthImage, const Image& normal, const std::vector<const Image*>& sources);
    // previousView: the camera of the last recorded frame. blend: weight of this frame (0 < blend
    // <= 1); planeTolerance: relative to the view distance (0.02 = 2 cm at 1 m). Writes the uniforms
    // into host memory: one record per submission.
    void record(const PassRecorder& rec, const gpu::ViewUniforms& view, const gpu::ViewUniforms& previousView, float blend,
                float planeTolerance = 0.02f);
    const Image& result(uint32_t image) const { return accumulated[1 - current][image]; }
    // Bytes of device memory its history images hold.
    uint64_t memoryBytes() const;
    void reset() { historyValid = false; }
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
