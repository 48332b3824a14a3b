// Turns the scene's punctual lights into GPU light records, shadow-map views and per-light
// screen scissors (CPU work before each frame is recorded).
#pragma once

#include <vector>

#include "config/config.h"
#include "renderer/frame_data.h"
#include "scene/scene.h"
#include "lpv_types.h"

namespace lpv {

struct LightSetup {
    std::vector<gpu::LightParams> lights;        // one per Scene::lights
    std::vector<gpu::ViewUniforms> shadowViews;  // appended after the camera view
    std::vector<ShadowView> views;               // which layer each shadow view renders (draws filled later)
    uint32_t shadowLayers = 0;                   // 2-D layers used by spot/directional lights
    uint32_t pointLights = 0;                    // cubes used by point lights
};

// The reflective shadow maps of the spot and directional lights (point lights have none: their
// light stays direct-only). Views are appended after the shadow views.
struct RsmSetup {
    std::vector<gpu::ViewUniforms> views;
    std::vector<RsmView> rsmViews;               // draws filled later
    std::vector<gpu::RsmLayerParams> layers;     // per RSM layer, for rsm.frag
};

// How many RSM layers the scene's lights need (spot + directional).
uint32_t countRsmLayers(const Scene& scene);

// snap = false (lpv.rsm_snap) places the RSMs exactly (directional: no texel snapping; spot: the
// exact light position), to measure what the snapping buys.
RsmSetup buildRsmSetup(const Scene& scene, uint32_t resolution, uint32_t firstViewIndex, bool snap = true);

// A spot light's RSM eye snaps to a grid aligned with the light's view axes, of this step: one RSM
// texel's footprint at half the scene's diagonal. Moves within one grid cell leave the RSM (and so
// the VPL set) unchanged.
float spotRsmSnapStep(const Light& light, const Aabb& sceneBounds, uint32_t resolution);

// Counts the shadow layers and cubes the scene's lights need (to size the render targets).
void countShadowMaps(const Scene& scene, uint32_t& shadowLayers, uint32_t& pointLights);

// firstViewIndex: index of the first shadow view in the views buffer (the camera is 0).
LightSetup buildLightSetup(const Scene& scene, const Config& config, uint32_t firstViewIndex);

// Screen rectangle that bounds what the light can reach: its range sphere (or the whole scene
// when unbounded) intersected with the scene bounds, projected by the camera. Conservative:
// the full screen when the box crosses the camera plane.
VkRect2D lightScissor(const Light& light, const Aabb& sceneBounds, const glm::mat4& clipFromWorld, uint32_t width,
                      uint32_t height);

gpu::ViewUniforms makeViewUniforms(const glm::mat4& viewFromWorld, const glm::mat4& clipFromView, const glm::vec3& eye,
                                   uint32_t width, uint32_t height);

}  // namespace lpv
