#include "lpv/lpv_cascades.h"

#include <algorithm>
#include <cmath>

namespace lpv {

namespace {

// Largest edge of the part of `bounds` inside the grid, in cells (0 when they do not overlap).
float sceneExtentInCells(const Aabb& bounds, const GridPlacement& p) {
    glm::vec3 lo = glm::max(bounds.min, p.origin);
    glm::vec3 hi = glm::min(bounds.max, p.origin + glm::vec3(p.cellSize * float(p.size)));
    glm::vec3 edge = glm::max(hi - lo, glm::vec3(0.0f));
    return std::max({edge.x, edge.y, edge.z}) / p.cellSize;
}

}  // namespace

namespace {

// The camera-centred placement: snapped to whole cells unless snapping is off (stability studies).
GridPlacement cameraPlacement(const Config& config, const glm::vec3& centre, float cellSize, int cells) {
    if (config.lpvGridSnap) return snappedPlacement(centre, cellSize, cells);
    return GridPlacement{.origin = centre - glm::vec3(cellSize * float(cells) * 0.5f), .cellSize = cellSize, .size = cells};
}

}  // namespace

bool lpvMultipleBounces(const Config& config, float enclosure) {
    if (config.lpvMultipleBounces == "auto") return enclosure >= kAutoBouncesEnclosure;
    return config.lpvMultipleBounces == "true";
}

GridPlacement snappedPlacement(const glm::vec3& centre, float cellSize, int cells) {
    // The grid's min corner sits on a multiple of the cell size: for even N the centre snaps to
    // a cell corner, so any point within the same cell yields the same grid.
    glm::vec3 snappedCentre = glm::floor(centre / cellSize) * cellSize;
    return GridPlacement{.origin = snappedCentre - glm::vec3(cellSize * float(cells / 2)), .cellSize = cellSize, .size = cells};
}

LpvPlan planLpvCascades(const Config& config, const Aabb& bounds, const glm::vec3& eye, const glm::vec3& viewDirection,
                        bool multipleBounces) {
    if (!bounds.valid()) throw InputError("the scene has no geometry to place the LPV around");
    const int cells = int(config.lpvCells);
    LpvPlan plan;

    if (config.lpvMode == "manual") {
        for (uint32_t i = 0; i < config.lpvCascades; ++i) {
            float extent = config.lpvExtent * std::exp2(float(i));
            glm::vec3 centre = eye + viewDirection * (config.lpvViewOffset * extent);
            plan.cascades.push_back({cameraPlacement(config, centre, extent / float(cells), cells), int(config.lpvIterations)});
        }
        return plan;
    }

    glm::vec3 size = glm::max(bounds.extent(), glm::vec3(1e-4f));
    float largestEdge = std::max({size.x, size.y, size.z});
    float cover = largestEdge * float(cells) / float(cells - 2);
    float innermost = 2.0f * glm::length(eye - bounds.center());
    // The outermost cascade holds the whole scene, fixed on it (no snapping: it does not move
    // with the camera). Finer, camera-centred cascades halve its extent down to no less than
    // innermost, so what the camera looks at from where it stands gets the finest cells.
    plan.sceneCentred = true;
    int count = 1;
    if (innermost < cover) count = std::min(kMaxLpvCascades, 1 + int(std::floor(std::log2(cover / innermost))));
    for (int i = 0; i < count - 1; ++i) {
        float extent = cover / std::exp2(float(count - 1 - i));
        glm::vec3 centre = eye + viewDirection * (kAutoViewOffset * extent);
        plan.cascades.push_back({cameraPlacement(config, centre, extent / float(cells), cells), 0});
    }
    plan.cascades.push_back(
        {GridPlacement{.origin = bounds.center() - 0.5f * cover, .cellSize = cover / float(cells), .size = cells}, 0});
    const int factor = multipleBounces ? kBounceIterationFactor : 1;
    for (LpvCascade& c : plan.cascades)
        c.iterations = std::clamp(factor * int(std::ceil(sceneExtentInCells(bounds, c.placement) - 1e-3f)), 1, 128);
    return plan;
}

}  // namespace lpv
