// CPU reference of radiance hints (Papaioannou 2011; docs/RADIANCE_HINTS.md): the VPLs' light gathered
// at every cell centre of a grid, stored like the LPV's accumulated grid (2-band SH of radiant
// intensity per cell and channel, src/lpv/lpv_reference.h), so that irradianceAt() and the GPU's
// LPV resolve read it unchanged. The per-VPL term and the occlusion sampling rule are the GPU's
// (shaders/shared/radiance_hints.h).
#pragma once

#include <vector>

#include "lpv/lpv_reference.h"

namespace lpv {

// A VPL and the area of the surface element it stands for (the RSM texel's surfel).
struct AreaVpl {
    Vpl vpl;
    float area = 0.0f;
};

// The radiance hints of `vpls` on the grid `placement`: per cell, s^2 times the 2-band SH of the
// radiance arriving at its centre. geometry: occlusion through the geometry volume (same
// placement), or nullptr for none. VPLs of zero area or flux are skipped (empty RSM texels).
ShGrid gatherRadianceHints(const GridPlacement& placement, const std::vector<AreaVpl>& vpls,
                           const GeometryGrid* geometry = nullptr);

// The same, one grid per VPL normal bin (LPV_NORMAL_BINS, gpu::lpvNormalBin), for self-exclusion:
// look them up with irradianceExcludingOwnBin(); sumBins() gives gatherRadianceHints().
std::vector<ShGrid> gatherRadianceHintsBins(const GridPlacement& placement, const std::vector<AreaVpl>& vpls,
                                            const GeometryGrid* geometry = nullptr);

// The fraction of a VPL's light that reaches `probe` through the geometry volume (1 without
// blockers): the product of (1 - B) at the nearest geometry cells of the samples along the segment.
float radianceHintsTransmittance(const GeometryGrid& geometry, glm::vec3 vplPosition, glm::vec3 probe);

}  // namespace lpv
