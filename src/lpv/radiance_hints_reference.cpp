#include "lpv/radiance_hints_reference.h"

#include <cmath>

#include "radiance_hints.h"

namespace lpv {

float radianceHintsTransmittance(const GeometryGrid& geometry, glm::vec3 vplPosition, glm::vec3 probe) {
    const GridPlacement& p = geometry.placement;
    glm::vec3 toProbe = probe - vplPosition;
    float distanceCells = glm::length(toProbe) / p.cellSize;
    if (distanceCells <= 0.0f) return 1.0f;
    glm::vec3 direction = toProbe / (distanceCells * p.cellSize);
    float transmittance = 1.0f;
    for (int k = 0; k < gpu::rhOcclusionSampleCount(distanceCells); ++k) {
        float t = gpu::rhOcclusionSampleCells(k);
        glm::ivec3 cell = p.geometryCellContaining(vplPosition + direction * (t * p.cellSize));
        if (!p.contains(cell)) continue;
        float blocked = glm::clamp(gpu::lpvBlockingAt(geometry.at(cell), direction), 0.0f, 1.0f);
        transmittance *= 1.0f - blocked;
    }
    return transmittance;
}

namespace {

// Gathers into grids[bin(vpl)].
void gatherInto(std::vector<ShGrid>& grids, bool binned, const std::vector<AreaVpl>& vpls, const GeometryGrid* geometry) {
    const GridPlacement& placement = grids.front().placement;
    const float cellArea = placement.cellSize * placement.cellSize;
    const int n = placement.size;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                glm::ivec3 cell(x, y, z);
                glm::vec3 probe = placement.cellCentreWorld(cell);
                for (const AreaVpl& source : vpls) {
                    if (source.area <= 0.0f) continue;
                    glm::vec4 radiance = gpu::rhVplRadiance(probe, source.vpl.position, source.vpl.normal, source.area);
                    if (radiance == glm::vec4(0.0f)) continue;
                    if (geometry) radiance *= radianceHintsTransmittance(*geometry, source.vpl.position, probe);
                    ShGrid& grid = grids[binned ? size_t(gpu::lpvNormalBin(source.vpl.normal)) : 0];
                    for (int c = 0; c < 3; ++c) grid.at(c, cell) += source.vpl.flux[c] * cellArea * radiance;
                }
            }
}

}  // namespace

ShGrid gatherRadianceHints(const GridPlacement& placement, const std::vector<AreaVpl>& vpls, const GeometryGrid* geometry) {
    std::vector<ShGrid> grid{ShGrid(placement)};
    gatherInto(grid, false, vpls, geometry);
    return grid.front();
}

std::vector<ShGrid> gatherRadianceHintsBins(const GridPlacement& placement, const std::vector<AreaVpl>& vpls,
                                            const GeometryGrid* geometry) {
    std::vector<ShGrid> bins = makeNormalBins(placement);
    gatherInto(bins, true, vpls, geometry);
    return bins;
}

}  // namespace lpv
