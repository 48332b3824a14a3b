// GPU structs of the light propagation volume passes, shared by C++ and GLSL (same common subset
// as gpu_types.h: vec3 followed by a scalar, so std430 and C++ agree on every offset). The C++
// side checks the sizes with static_assert in src/passes/lpv_inject_pass.cpp.
//
// Grid conventions are the CPU reference's (src/lpv/lpv_reference.h): light cell (i,j,k) covers
// u in [i, i+1), u = (world - origin) / cellSize; geometry cells sit half a cell further.
#ifndef LPV_TYPES_H
#define LPV_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace gpu {
using vec3 = glm::vec3;
using uint = uint32_t;
#endif

// A virtual point light: a diffuse emitter of radiant flux `flux` (W per channel).
struct LpvVpl {
    vec3 position;  // world
    float pad0;
    vec3 normal;  // unit
    float pad1;
    vec3 flux;
    float pad2;
};

// A surface element that blocks light (and, with multiple bounces, reflects it).
struct LpvSurfel {
    vec3 position;  // world
    float area;     // world area
    vec3 normal;    // unit (the oriented blocking's axis; unused by isotropic blocking)
    uint source;    // LPV_SURFEL_FROM_RSM, _GBUFFER or _SCENE: each has its own sum
    vec3 albedo;    // diffuse albedo, for re-emitting blocked light
    float pad0;
};

// Surfels from the RSMs, from the camera's G-buffer and from the scene's triangles (sampled once,
// renderer/lpv_scene_surfels.h) see the same surfaces more than once where they overlap; summing
// them would multiply the blocking. Each source is summed on its own and the geometry volume
// keeps, per cell, the source that blocks more (docs/LPV.md). The scene's sums come last, so that
// a frame can clear the other two and keep them while the cascade stays put.
#define LPV_SURFEL_FROM_RSM 0u
#define LPV_SURFEL_FROM_GBUFFER 1u
#define LPV_SURFEL_FROM_SCENE 2u
#define LPV_SURFEL_SOURCES 3
// Per source and cell: blocking tensor (diagonal 3, off-diagonal 3; lpv_blocking.h), albedo * area
// (3), area, all over the cell area.
#define LPV_GEOMETRY_SUM_VALUES 10

// Injection modes (LpvInjectParams.mode), one dispatch each.
#define LPV_INJECT_VPLS 0u          // VPL lobes -> light sums (64-bit fixed point atomics)
#define LPV_INJECT_SURFELS 1u       // surfel blocking -> geometry sums (64-bit fixed point atomics)
#define LPV_RESOLVE_LIGHT 2u        // light sums -> propagation[0] and accumulated
#define LPV_RESOLVE_GEOMETRY 3u     // geometry sums, clamped to [0, 1] -> geometry and reflectance

// Geometry sums hold area / cell area terms (blocking, albedo-weighted and plain), at most a few
// thousand per cell: 2^32 steps per unit leaves 2^31 of headroom in an int64.
#define LPV_GEOMETRY_FIXED_SCALE 4294967296.0

struct LpvInjectParams {
    vec3 origin;      // world position of the light grid's min corner
    float cellSize;   // world edge length of one cell
    int gridSize;     // N: cells per axis
    uint itemCount;   // VPLs or surfels in the input buffer, from firstItem on
    float normalOffsetCells;  // VPLs move this many cells along their normal (0.5)
    uint mode;        // LPV_INJECT_* / LPV_RESOLVE_*
    float lightFixedScale;    // fixed-point steps per W/sr of the light sums (lpvLightFixedScale)
    uint bins;        // light volumes: 1, or LPV_NORMAL_BINS with self-exclusion (lpv_constants.h)
    uint orientedBlocking;  // surfels block by orientation (1) or isotropically (0), lpv_blocking.h
    uint firstItem;   // index of the first VPL or surfel this dispatch injects
};

struct LpvPropagateParams {
    int gridSize;
    uint applyOcclusion;  // 0 on the first step: the injected light still sits on its surface
    uint applyBounces;    // blocked light re-emitted with the geometry's albedo (needs applyOcclusion)
    uint propagation;     // LPV_PROPAGATION_CLASSIC or LPV_PROPAGATION_DIRECTIONAL (lpv_constants.h)
    uint bins;            // light volumes: 1, or LPV_NORMAL_BINS with self-exclusion
    uint pad0;
    uint pad1;
    uint pad2;
};

// One RSM layer (one light) of the RSM pass, indexed by DrawPushConstants.passIndex.
struct RsmLayerParams {
    uint lightIndex;     // into the lights buffer
    float texelMeasure;  // directional: world area of one texel; spot: tan(fov / 2) of the RSM frustum
    uint resolution;     // texels per side
    uint pad0;
};

// VPL and surfel extraction (lpv_vpls.comp): RSM texels or G-buffer pixels to records.
#define LPV_EXTRACT_RSM 0u
#define LPV_EXTRACT_GBUFFER 1u

struct LpvExtractParams {
    uint mode;          // LPV_EXTRACT_*
    uint layer;         // RSM layer (RSM mode)
    uint firstRecord;   // output index of this dispatch's first record
    uint width;         // RSM resolution, or the G-buffer's width in surfels
    uint height;
    uint stride;        // G-buffer pixels per surfel along each axis
    float texelMeasure; // G-buffer: 2 tan(yfov / 2) / height, the angle one pixel spans
    uint pad0;
};

// Brute-force VPL gather (vpl_gather.comp), push constants.
struct VplGatherParams {
    uint firstVpl;    // this dispatch gathers VPLs firstVpl .. firstVpl + vplCount - 1 of the buffers
    uint vplCount;    // (RSM texels; empty ones have zero flux)
    uint width;       // output size in pixels
    uint height;
    uint accumulate;  // 0: the first dispatch writes the output; 1: later ones add to it
    uint pad0;
    uint pad1;
    uint pad2;
};

// VPLs one vpl_gather dispatch takes: lavapipe ends all loops of an invocation silently after
// 65535 iterations in total (see RADIANCE_HINTS_LOOP_BUDGET), so the gather splits its VPLs.
#define VPL_GATHER_VPLS_PER_DISPATCH 60000

// Resolve (lpv_resolve.comp): LPV irradiance / pi into the indirect light buffer.
#define LPV_MAX_CASCADES 6

struct LpvCascadeParams {
    vec3 origin;     // world min corner of the light grid
    float cellSize;
};

struct LpvResolveParams {
    LpvCascadeParams cascades[LPV_MAX_CASCADES];
    int cascadeCount;
    int gridSize;
    float sampleOffsetCells;  // lookup point moved this many cells along the normal
    float blendBand;          // blend band width, in cells of the inner cascade of each pair
    float intensity;          // 1 = physical
    uint width;               // output size (the G-buffer it reads: full, or downsampled by factor)
    uint height;
    uint fadeOutermost;       // 0 when the outermost cascade holds the whole scene
    uint bentCone;            // 1: look up through the bent cone image (xyz axis, w cos aperture)
    uint bins;                // light volumes per cascade: 1, or LPV_NORMAL_BINS (self-exclusion)
    uint factor;              // 1, or 2 / 4 on the downsampled G-buffer (lpv.resolve_resolution)
    uint pad2;
};

// LPV debug views (lpv_debug.comp): RSM layer 0, or a z slice of one cascade.
struct LpvDebugParams {
    vec3 boundsMin;     // scene bounds, for the RSM position view
    uint view;          // DEBUG_VIEW_RSM_* / DEBUG_VIEW_LPV_SLICE / DEBUG_VIEW_GEOMETRY_SLICE
    vec3 boundsMax;
    uint width;         // output size
    uint height;
    int gridSize;
    int slice;          // z index of the slice
    uint coefficient;   // SH coefficient shown by the LPV slice (0..3, sh.h order)
};

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
