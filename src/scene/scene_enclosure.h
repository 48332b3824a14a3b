// How enclosed a scene is: the fraction of rays from a few points inside its bounds that hit its
// geometry (1 for a closed room, about 0.5 for a courtyard open to the sky, 0 for a lone plane).
// The LPV's auto rule turns multiple bounces on for enclosed scenes (lpv_cascades.h,
// docs/LPV_CALIBRATION.md): light keeps bouncing there, and leaves an open scene after one bounce.
#pragma once

#include "scene/scene.h"

namespace lpv {

// Rays per probe point and the probe points: the bounds centre and the six points a quarter of the
// bounds' extent from it along each axis. Directions are a Fibonacci sphere (deterministic).
inline constexpr int kEnclosureRaysPerPoint = 128;
inline constexpr int kEnclosurePoints = 7;
// Work bound: ray-triangle tests (a plain loop, no acceleration structure); large scenes use fewer
// rays per point, down to 16.
inline constexpr double kEnclosureMaxTests = 6e7;

struct SceneRays {
    float enclosure = 0.0f;     // fraction in [0, 1] of the rays that hit a triangle (either side)
    float meanFreePath = 0.0f;  // mean distance to the nearest hit, over the rays that hit (0: none)
};

// The probe rays' enclosure and mean free path (the scene's feature scale: about 0.6 of the side
// of a cube from inside, the width of a long hall). Zeros for a scene without triangles.
SceneRays sceneRays(const Scene& scene);
float sceneEnclosure(const Scene& scene);  // sceneRays(scene).enclosure

}  // namespace lpv
