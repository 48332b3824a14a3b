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

// A surface element that blocks light.
struct LpvSurfel {
    vec3 position;  // world
    float area;     // world area
    vec3 normal;    // unit (unused by the isotropic 2-band blocking, kept for the record)
    float pad0;
};

// Injection modes (LpvInjectParams.mode), one dispatch each.
#define LPV_INJECT_VPLS 0u          // VPL lobes -> light accumulation buffer (float atomics)
#define LPV_INJECT_SURFELS 1u       // surfel blocking -> geometry accumulation buffer
#define LPV_RESOLVE_LIGHT 2u        // light buffer -> propagation[0] and accumulated images
#define LPV_RESOLVE_GEOMETRY 3u     // geometry buffer, clamped to [0, 1] -> geometry image

struct LpvInjectParams {
    vec3 origin;      // world position of the light grid's min corner
    float cellSize;   // world edge length of one cell
    int gridSize;     // N: cells per axis
    uint itemCount;   // VPLs or surfels in the input buffer
    float normalOffsetCells;  // VPLs move this many cells along their normal (0.5)
    uint mode;        // LPV_INJECT_* / LPV_RESOLVE_*
};

struct LpvPropagateParams {
    int gridSize;
    uint applyOcclusion;  // 0 on the first step: the injected light still sits on its surface
    uint pad0;
    uint pad1;
};

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
