// The LPV's scene surfels: the scene's triangles sampled once, on the CPU, into surfels for the
// geometry volume (gpu::LpvSurfel, source LPV_SURFEL_FROM_SCENE). Without them the geometry
// volume holds only what the lights' RSMs (and, with lpv.gbuffer_occlusion, the camera) see: in a
// room the unlit ceiling and the walls behind the light neither block nor reflect, so light leaves
// through them and the bounces that build up in a closed room are missing (docs/LPV_CALIBRATION.md,
// "Scene surfels"). The scene's geometry is static, so the surfels are made once and re-injected
// only when a cascade moves.
//
// Sampling: each triangle gets area / spacing^2 surfels, rounded by jittered systematic sampling
// along the triangle order (so a triangle smaller than a surfel gets one in turn with its
// neighbours in the mesh), each of area spacing^2 and at a stratified point of the triangle (a low-discrepancy
// sequence mapped uniformly by area). The total area is the scene's to within one surfel. A surfel's albedo is the
// material's diffuse albedo (shared/material_mapping.h) with the base colour texture sampled at
// the point (nearest texel); alpha-masked texels below the cutoff give no surfel. Points and lines
// give none.
#pragma once

#include <cstdint>
#include <vector>

#include "lpv_types.h"
#include "scene/scene.h"

namespace lpv {

struct SceneSurfels {
    std::vector<gpu::LpvSurfel> surfels;
    float spacing = 0.0f;       // world edge of one surfel's square (after the budget)
    double sceneArea = 0.0;     // world area of the scene's triangles
    double sampledArea = 0.0;   // sum of the surfels' areas (masked-out texels removed)
    uint64_t unmaskedCount = 0; // surfels before masked-out texels were dropped (sceneSurfelCountBound)
};

// spacing: the wanted world spacing; maxSurfels: the budget, which widens the spacing when the
// scene's area needs more. Deterministic: the same scene gives the same surfels.
SceneSurfels sampleSceneSurfels(const Scene& scene, float spacing, uint32_t maxSurfels);

// The surfels sampleSceneSurfels would make, without making them (for the memory plan).
uint64_t sceneSurfelCountBound(const Scene& scene, float spacing, uint32_t maxSurfels);

}  // namespace lpv
