// GPU storage of one light propagation volume cascade of N^3 cells (TECHNIQUES section 4), laid
// out like the CPU reference (src/lpv/lpv_reference.h): per colour channel one RGBA 3-D image
// of 2-band SH of radiant intensity (coefficients in sh.h order in x, y, z, w), texel (x, y, z)
// = light cell (x, y, z); a geometry image of 2-band blocking SH with the reference's half-cell
// offset (texel g is centred at light-cell coordinate g + 1).
//
// Several cascades are several volumes; placing them is the caller's business (the placement is
// passed when recording). Every image lives in VK_IMAGE_LAYOUT_GENERAL from creation on, so the
// passes need only memory barriers between dispatches.
#pragma once

#include <array>
#include <cstdint>

#include "core/vk_resources.h"
#include "lpv/lpv_reference.h"

namespace lpv {

class VulkanContext;

struct LpvVolumeDesc {
    int size = 32;  // N
    // RGBA32F by default: the propagation is a long chain of sums (8 steps, then accumulated), and
    // RGBA32F keeps the GPU within float32 rounding of the reference (tested at 1e-5 relative);
    // RGBA16F halves the bytes per step at about 1e-3 relative error per stored value.
    VkFormat shFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    VkFormat geometryFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
};

struct LpvVolume {
    int size = 0;
    VkFormat shFormat = VK_FORMAT_UNDEFINED;
    VkFormat geometryFormat = VK_FORMAT_UNDEFINED;
    // propagation[i][channel]: the ping-pong pair. Injection writes propagation[0]; step k
    // (1-based) reads propagation[(k - 1) % 2] and writes propagation[k % 2].
    std::array<std::array<Image, 3>, 2> propagation;
    std::array<Image, 3> accumulated;  // injected grid + every step's output: what lighting reads
    Image geometry;                    // blocking potential, clamped to [0, 1]
    // Float-atomic injection targets, laid out as the reference's arrays: light
    // [channel][linear index] vec4, geometry [linear index] vec4.
    Buffer lightInjection;
    Buffer geometryInjection;

    uint32_t cellCount() const { return uint32_t(size) * uint32_t(size) * uint32_t(size); }
    // Bytes of the nine SH images, of the geometry image, of the two injection buffers.
    uint64_t shImageBytes() const;
    uint64_t geometryImageBytes() const;
    uint64_t injectionBufferBytes() const;
    uint64_t totalBytes() const { return shImageBytes() + geometryImageBytes() + injectionBufferBytes(); }
};

// Index of the ping-pong image set that holds the output of the last of `steps` steps.
inline int lpvLatestPropagationIndex(int steps) { return steps % 2; }

uint32_t bytesPerTexel(VkFormat format);  // RGBA16F or RGBA32F; asserts on anything else

// Creates the images (cleared to zero, layout GENERAL) and the injection buffers. Throws
// InputError for a size below 2 or a format other than RGBA16F / RGBA32F.
LpvVolume createLpvVolume(VulkanContext& ctx, const LpvVolumeDesc& desc);
void destroyLpvVolume(VulkanContext& ctx, LpvVolume& volume);

// ---- host transfers (tests, debugging, CPU-side seeding); each submits and waits

void uploadShGrid(VulkanContext& ctx, const std::array<Image, 3>& images, const ShGrid& grid);
ShGrid readbackShGrid(VulkanContext& ctx, const std::array<Image, 3>& images, const GridPlacement& placement);
void uploadGeometryGrid(VulkanContext& ctx, const Image& image, const GeometryGrid& geometry);
GeometryGrid readbackGeometryGrid(VulkanContext& ctx, const Image& image, const GridPlacement& placement);

}  // namespace lpv
