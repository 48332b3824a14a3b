// Radiance hints (Papaioannou 2011, "Real-time diffuse global illumination using radiance hints"):
// the light of the VPLs gathered at the cell centres of the LPV's grid, with no propagation, shared
// verbatim by the GPU pass (shaders/radiance_hints.comp.glsl) and the CPU reference
// (src/lpv/radiance_hints_reference.cpp). Derivation in docs/RADIANCE_HINTS.md.
//
// A VPL j (position y, unit normal n_j, flux Phi_j, surfel area A_j) is a diffuse emitter of
// intensity Phi_j / pi max(0, n_j . d). A probe at p, r = |p - y|, d = (p - y) / r, receives
// radiance travelling along d with the solid-angle weight (irradiance normal to d)
//   W_j = Phi_j max(0, n_j . d) / (pi r^2 + A_j),
// the on-axis form factor of a disk of area A_j instead of the point's Phi cos / (pi r^2): a probe
// next to a VPL gets a bounded value (the same regularisation as the brute-force VPL gather,
// shaders/vpl_gather.comp.glsl). Its 2-band SH projection is W_j Y(d). The grid stores, like the LPV,
// radiant intensity: the radiance SH times the cell area s^2, so the LPV resolve reads it unchanged.
//
// Self-exclusion (lpv.self_exclusion, as for the LPV; lpv_constants.h): the probes also keep the
// light of each VPL normal bin apart, and a receiver leaves out its own normal's bin. Without it a
// lit region looks itself up negative: the 2-band lookup of the radiance a finite lit disk sends up
// is L pi (cos^2 a - cos a) / 2 < 0 facing the disk (a its angular radius), which cancels the light
// arriving from elsewhere.
//
// Optional occlusion: the radiance is attenuated by the geometry volume along the segment, one
// nearest-cell sample per cell length from the VPL, T = prod (1 - clamp(B_k(d), 0, 1)). The
// samples start one cell from the VPL (its own surfel would block its light) and stop half a
// cell before the probe.
#ifndef LPV_RADIANCE_HINTS_H
#define LPV_RADIANCE_HINTS_H

#include "gpu_types.h"
#include "lpv_constants.h"
#include "sh.h"

#ifdef __cplusplus
namespace gpu {
#endif

// Push constants of radiance_hints.comp (std430, 48 bytes).
struct RadianceHintsParams {
    vec3 origin;      // world min corner of the grid
    float cellSize;   // world edge of one cell
    int gridSize;     // N: cells per axis
    uint firstVpl;    // this dispatch gathers VPLs firstVpl .. firstVpl + vplCount - 1
    uint vplCount;
    uint occlusion;   // 1: attenuate by the geometry volume
    uint bins;        // 1, or LPV_NORMAL_BINS: also gather each VPL normal bin apart (self-exclusion)
    uint accumulate;  // 0: the first dispatch writes the grid; 1: later ones add to it
    uint pad0;
    uint pad1;
};

// Workgroup size of radiance_hints.comp: probes per group (and VPLs per shared-memory tile).
#define RADIANCE_HINTS_GROUP 64

// Loop iterations one invocation may run. Lavapipe (llvmpipe) ends every loop of an invocation
// silently once all its loops together have run 65535 iterations (gallivm's loop limiter, there
// against infinite loops), so a probe that gathered 16384 VPLs with their occlusion samples lost
// most of them. The pass therefore splits the VPLs over dispatches that stay under this budget.
#define RADIANCE_HINTS_LOOP_BUDGET 60000

// The 2-band SH of the radiance a VPL of unit flux sends to a probe (times the flux per channel
// gives the contribution): W_j / Phi_j * Y(d). Zero behind the VPL or at the VPL itself.
LPV_INLINE vec4 rhVplRadiance(vec3 probe, vec3 vplPosition, vec3 vplNormal, float vplArea) {
    vec3 toProbe = probe - vplPosition;
    float distanceSquared = dot(toProbe, toProbe);
    float emit = dot(vplNormal, toProbe);  // r cos
    if (emit <= 0.0f || distanceSquared <= 0.0f) return vec4(0.0f);
    float distance = sqrt(distanceSquared);
    float weight = emit / (distance * (3.14159265358979f * distanceSquared + vplArea));
    return shBasis2(toProbe / distance) * weight;
}

// The k-th occlusion sample between a VPL and a probe lies this far from the VPL, in cells.
LPV_INLINE float rhOcclusionSampleCells(int k) {
    return 1.0f + float(k);
}

// How many samples lie within (distance in cells - 0.5) of the VPL: k = 0 .. count - 1.
LPV_INLINE int rhOcclusionSampleCount(float distanceCells) {
    return max(int(floor(distanceCells - 1.5f)) + 1, 0);
}

// VPLs per dispatch for a grid of gridSize^3 cells: the VPL loop, its tile loop and (with
// occlusion) up to the grid diagonal's samples per VPL within RADIANCE_HINTS_LOOP_BUDGET, a
// multiple of the workgroup size.
LPV_INLINE uint rhVplsPerDispatch(int gridSize, bool occlusion) {
    int samples = occlusion ? rhOcclusionSampleCount(1.7320508f * float(gridSize)) : 0;
    int perVpl = 2 + samples;  // the VPL loop, the sample loop's exit test, the samples
    int vpls = (RADIANCE_HINTS_LOOP_BUDGET / perVpl) / RADIANCE_HINTS_GROUP * RADIANCE_HINTS_GROUP;
    return uint(max(vpls, RADIANCE_HINTS_GROUP));
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
