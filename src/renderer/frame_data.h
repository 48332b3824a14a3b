// What one frame's passes share: the scene, its GPU copy, the targets, and the per-view draw
// lists and light bounds computed on the CPU before recording.
#pragma once

#include <vector>

#include "renderer/gpu_scene.h"
#include "renderer/render_targets.h"
#include "scene/scene.h"

namespace lpv {

struct ShadowView {
    uint32_t viewIndex = 0;     // into GpuScene::views
    uint32_t lightIndex = 0;    // into Scene::lights
    bool cubeFace = false;      // point-light cube face (else a 2-D shadow map layer)
    uint32_t layer = 0;         // layer of RenderTargets::shadowMaps or pointShadowMaps
    std::vector<uint32_t> draws;  // draws inside this view's frustum
};

// One reflective shadow map: a spot or directional light seen from its RSM view.
struct RsmView {
    uint32_t viewIndex = 0;   // into GpuScene::views
    uint32_t lightIndex = 0;  // into Scene::lights
    uint32_t layer = 0;       // layer of the RSM targets
    std::vector<uint32_t> draws;
};

struct FrameData {
    const Scene* scene = nullptr;
    const GpuScene* gpuScene = nullptr;
    RenderTargets* targets = nullptr;
    std::vector<uint32_t> cameraDraws;  // draws inside the camera frustum
    std::vector<ShadowView> shadowViews;
    std::vector<RsmView> rsmViews;      // empty unless the LPV runs
    std::vector<VkRect2D> lightScissors;  // per light: its screen bounds
    float shadowDepthBiasSlope = 0.0f;
    float cameraYfov = 0.0f;  // vertical field of view of the camera (radians)
};

}  // namespace lpv
