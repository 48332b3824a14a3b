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

// Half the edge of the smallest camera-centred cube holding every corner of the bounds.
float farthestCornerChebyshev(const Aabb& b, const glm::vec3& centre) {
    glm::vec3 d = glm::max(glm::abs(b.min - centre), glm::abs(b.max - centre));
    return std::max({d.x, d.y, d.z});
}

}  // namespace

namespace {

// The camera-centred placement: snapped to whole cells unless snapping is off (stability studies).
GridPlacement cameraPlacement(const Config& config, const glm::vec3& centre, float cellSize, int cells) {
    if (config.lpvGridSnap) return snappedPlacement(centre, cellSize, cells);
    return GridPlacement{.origin = centre - glm::vec3(cellSize * float(cells) * 0.5f), .cellSize = cellSize, .size = cells};
}

}  // namespace

GridPlacement snappedPlacement(const glm::vec3& centre, float cellSize, int cells) {
    // The grid's min corner sits on a multiple of the cell size: for even N the centre snaps to
    // a cell corner, so any point within the same cell yields the same grid.
    glm::vec3 snappedCentre = glm::floor(centre / cellSize) * cellSize;
    return GridPlacement{.origin = snappedCentre - glm::vec3(cellSize * float(cells / 2)), .cellSize = cellSize, .size = cells};
}

LpvPlan planLpvCascades(const Config& config, const Aabb& bounds, const glm::vec3& eye, const glm::vec3& viewDirection) {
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
    if (innermost >= cover) {
        // Fixed to the scene, so no snapping: the camera does not move it.
        plan.sceneCentred = true;
        float cell = cover / float(cells);
        plan.cascades.push_back({GridPlacement{.origin = bounds.center() - 0.5f * cover, .cellSize = cell, .size = cells}, 0});
    } else {
        // The outermost cascade is camera-centred and needs half an edge of at least the farthest
        // corner, plus a cell of margin.
        float needed = 2.0f * farthestCornerChebyshev(bounds, eye) * float(cells) / float(cells - 2);
        innermost = std::max(innermost, needed / std::exp2(float(kMaxLpvCascades - 1)));
        int count = 1;
        while (count < kMaxLpvCascades && innermost * std::exp2(float(count - 1)) < needed) ++count;
        for (int i = 0; i < count; ++i) {
            float extent = innermost * std::exp2(float(i));
            plan.cascades.push_back({cameraPlacement(config, eye, extent / float(cells), cells), 0});
        }
    }
    for (LpvCascade& c : plan.cascades)
        c.iterations = std::clamp(int(std::ceil(sceneExtentInCells(bounds, c.placement) - 1e-3f)), 1, 128);
    return plan;
}

}  // namespace lpv
