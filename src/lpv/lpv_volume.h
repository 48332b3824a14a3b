// GPU storage of one light propagation volume cascade of N^3 cells (Kaplanyan and Dachsbacher 2010; docs/LPV.md), laid
// out like the CPU reference (src/lpv/lpv_reference.h), in storage buffers of float32 vec4s:
// - SH grids (propagation ping-pong pair, accumulation): [cell][channel] -> vec4 of 2-band SH of
//   radiant intensity in sh.h order; cell = the reference's linear index x + N (y + N z).
// - geometry: [cell] -> gpu::LpvBlocking (two vec4: the blocking tensor's diagonal and
//   off-diagonal, lpv_blocking.h), with the reference's half-cell offset
//   (geometry cell g is centred at light-cell coordinate g + 1); reflectance: [cell] -> rgb
//   albedo * mean blocking, for multiple bounces.
//
// Why buffers and float32 (docs/LPV.md, docs/BENCHMARKS.md): on lavapipe a propagation step over
// three RGBA 3-D storage images spent its time in the image path (about 2.2 ms per 32^3 step,
// 20x the bandwidth floor). The SH grids and the geometry are storage buffers that the passes
// which gather from them (propagation, the lookups, radiance hints) read through RGBA32F texel
// views (Buffer::texelView): lavapipe fetches a texel for all SIMD lanes at once, where it loads a
// storage buffer lane by lane (4.3x faster propagation, bit-identical). The 12 floats of one cell
// sit together, so a gather reads three texels per neighbour. Float32 keeps the GPU within
// float rounding of the reference (tested at 1e-5 relative); float16 would halve the bytes but
// needs 16-bit storage access and costs about 1e-3 relative per stored value.
//
// Several cascades are several volumes; placing them is the caller's business (the placement is
// passed when recording).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vk_resources.h"
#include "lpv/lpv_reference.h"
#include "lpv_constants.h"

namespace lpv {

class VulkanContext;

struct LpvVolume {
    int size = 0;
    // Light volumes: 1, or LPV_NORMAL_BINS with self-exclusion (lpv_constants.h), one per VPL
    // normal bin, stored one after the other: [bin][cell][channel].
    int bins = 1;
    // propagation[i]: the ping-pong pair. Injection writes propagation[0]; step k (1-based) reads
    // propagation[(k - 1) % 2] and writes propagation[k % 2].
    std::array<Buffer, 2> propagation;
    // Injected grid + every step's output: what lighting reads. Slot 0 is the sum of all bins;
    // with bins, slot 1 + b holds bin b alone ([slot][cell][channel]).
    Buffer accumulated;
    // What the lookups read (lpv_lookup.glsl), written by LpvLookupGridPass after every frame's
    // propagation or gather: [slot][cell] two RGBA32UI texels of half-precision SH (channel 0
    // then 1 in the first, channel 2 in the second's xy). Slot 0 is the accumulated light, or with
    // bins, slot b the sum minus bin b (what a receiver of normal bin b reads). Half precision
    // because the lookup's result is stored as RGBA16F anyway, and two fetches per corner
    // instead of three cost a third less on lavapipe (docs/BENCHMARKS.md).
    Buffer lookupGrid;
    Buffer geometry;     // [cell] gpu::LpvBlocking (lpv_blocking.h), mean clamped to at most 1
    Buffer reflectance;  // albedo * mean blocking
    // Injection sums in 64-bit fixed point (lpv_inject.comp): light [cell][channel] 4 values;
    // geometry [source][cell] 8 values (blocking SH, albedo * area, area, over the cell area), one
    // sum per surfel source (lpv_types.h).
    Buffer lightInjection;
    Buffer geometryInjection;

    uint32_t cellCount() const { return uint32_t(size) * uint32_t(size) * uint32_t(size); }
    int accumulatedSlots() const { return bins > 1 ? 1 + bins : 1; }
    // Bytes of the three SH grids, of geometry + reflectance, of the injection sums.
    uint64_t shBytes() const;
    uint64_t geometryBytes() const;
    uint64_t injectionBufferBytes() const;
    uint64_t totalBytes() const { return shBytes() + geometryBytes() + injectionBufferBytes(); }
};

// Index of the ping-pong buffer that holds the output of the last of `steps` steps.
inline int lpvLatestPropagationIndex(int steps) { return steps % 2; }

// Bytes of each buffer of a volume of size^3 cells and `bins` light volumes (the ping-pong pair
// is two of `propagation`): what createLpvVolume allocates and the memory plan counts.
struct LpvVolumeSizes {
    uint64_t propagation, accumulated, lookupGrid, geometry, reflectance, lightInjection, geometryInjection;
    uint64_t total() const {
        return 2 * propagation + accumulated + lookupGrid + geometry + reflectance + lightInjection + geometryInjection;
    }
    uint64_t largest() const {
        return std::max({propagation, accumulated, lookupGrid, geometry, reflectance, lightInjection, geometryInjection});
    }
};
LpvVolumeSizes lpvVolumeSizes(int size, int bins);
// The name error lines give a light volume of this size.
std::string lpvVolumeName(int size, int bins);

// Creates the buffers, cleared to zero. Throws InputError for a size below 2 or a bin count other
// than 1 and LPV_NORMAL_BINS.
LpvVolume createLpvVolume(VulkanContext& ctx, int size, int bins = 1);
void destroyLpvVolume(VulkanContext& ctx, LpvVolume& volume);

// ---- host transfers (tests, debugging, CPU-side seeding); each submits and waits

// A buffer of one grid, or of several one after the other (bins, accumulation slots).
void uploadShGrid(VulkanContext& ctx, const Buffer& buffer, const ShGrid& grid);
void uploadShGrids(VulkanContext& ctx, const Buffer& buffer, const std::vector<ShGrid>& slots);
// Grid `slot` of the buffer (0: the first, or the only one).
ShGrid readbackShGrid(VulkanContext& ctx, const Buffer& buffer, const GridPlacement& placement, int slot = 0);
// Slot `slot` of the lookup grid, unpacked to float.
ShGrid readbackLookupGrid(VulkanContext& ctx, const LpvVolume& volume, const GridPlacement& placement, int slot);
void uploadGeometryGrid(VulkanContext& ctx, const LpvVolume& volume, const GeometryGrid& geometry);
GeometryGrid readbackGeometryGrid(VulkanContext& ctx, const LpvVolume& volume, const GridPlacement& placement);

}  // namespace lpv
