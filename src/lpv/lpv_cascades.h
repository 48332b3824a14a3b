// Where the LPV cascades sit and how many propagation steps each gets (Kaplanyan and Dachsbacher 2010,
// docs/LPV.md). Pure CPU: the renderer plans once per frame from the config, the scene bounds and
// the camera; tests check nesting, snapping and the auto rule without a GPU.
//
// Placement rule for camera-centred cascades (both modes): cascade i has extent E_i = E_0 * 2^i and
// cell s_i = E_i / N. Its centre is the camera (pushed ahead by view_offset * E_i along the view),
// snapped to whole cells of s_i, so a camera move of less than one cell changes nothing
// (lpv.grid_snap=false turns the snapping off, to measure what it buys).
//
// Auto rule ("model no more than the scene needs"):
// - D = the largest edge of the scene bounds; a cascade that holds the scene must cover D plus one
//   cell of margin on each side: cover = D * N / (N - 2).
// - E_0 = 2 * (distance from the camera to the bounds centre): what the camera looks at from
//   where it stands should sit in the finest cascade.
// - The outermost cascade has extent `cover`, fixed on the scene centre (not snapped: it does not
//   follow the camera). If E_0 >= cover it is the only one.
// - Else finer cascades halve the extent, camera-centred, pushed a quarter of their extent ahead
//   along the view, snapped: count = 1 + floor(log2(cover / E_0)), at most 6, so the finest
//   cascade's extent lies in [E_0, 2 E_0).
// - Iterations of cascade i: the largest edge of (bounds inside cascade i), in cells of cascade i,
//   rounded up: light can cross the part of the scene that cascade holds, and no more. With
//   multiple bounces kBounceIterationFactor times that (at most 128): light reflected by a wall
//   must cross the scene again (docs/LPV_CALIBRATION.md, "Scene surfels").
// - Multiple bounces (lpv.multiple_bounces = auto, in either mode): on when the scene's enclosure
//   (scene_enclosure.h) is at least kAutoBouncesEnclosure. In a closed room light keeps bouncing
//   (the path tracer's later bounces carry as much light as the first in the Cornell box); in an
//   open scene it leaves after one bounce, and the bounce term adds more error than light
//   (docs/LPV_CALIBRATION.md, "Multiple bounces by enclosure").
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "config/config.h"
#include "lpv/lpv_reference.h"
#include "scene/scene.h"

namespace lpv {

constexpr int kMaxLpvCascades = 6;
constexpr float kAutoViewOffset = 0.25f;  // auto mode: camera cascades pushed ahead, in extents
constexpr float kAutoBouncesEnclosure = 0.65f;  // lpv.multiple_bounces = auto: on from this enclosure
constexpr int kBounceIterationFactor = 2;  // auto mode: iterations with multiple bounces, per scene extent
// An enclosed scene whose mean free path (scene_enclosure.h) is under this many cells of the
// finest cascade gets a note in the stats JSON: its rooms are too narrow for the cells.
constexpr float kNarrowFreePathCells = 2.0f;

struct LpvCascade {
    GridPlacement placement;
    int iterations = 0;
};

struct LpvPlan {
    std::vector<LpvCascade> cascades;  // innermost first
    bool sceneCentred = false;         // auto: the outermost cascade is fixed on the scene and holds all of it
};

// eye, viewDirection (unit): the camera; multipleBounces: lpvMultipleBounces resolved (auto mode's
// iterations). Throws InputError for an empty scene bounds.
LpvPlan planLpvCascades(const Config& config, const Aabb& sceneBounds, const glm::vec3& eye,
                        const glm::vec3& viewDirection, bool multipleBounces = false);

// lpv.multiple_bounces resolved: "true", "false", or for "auto" enclosure >= kAutoBouncesEnclosure.
bool lpvMultipleBounces(const Config& config, float enclosure);

// A grid of `cells` cells of size `cellSize` whose centre is `centre` snapped to whole cells.
GridPlacement snappedPlacement(const glm::vec3& centre, float cellSize, int cells);

}  // namespace lpv
