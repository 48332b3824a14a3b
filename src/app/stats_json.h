// The stats JSON of a headless run: device, resolved config, per-pass GPU times (median, min,
// max over the counted frames), frame GPU/CPU medians, scene statistics, and the camera and
// lights actually used (so that an independent reference can be rendered from the same view).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "renderer/renderer.h"

namespace lpv {

class VulkanContext;

nlohmann::json buildStatsJson(const RenderOptions& options, const VulkanContext& ctx, const Scene& scene,
                              const Renderer& renderer, const std::vector<double>& cpuFrameMs);

nlohmann::json cameraJson(const CameraState& camera);
nlohmann::json lightsJson(const Scene& scene);

}  // namespace lpv
