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

// What a run's process held after its first and its last frame: resident memory (from
// /proc/self/statm) and live device-memory allocations (liveDeviceAllocations). A long run with
// an animated camera and light must keep both flat (docs/RELIABILITY.md).
struct RunFootprint {
    double residentMbFirst = 0.0, residentMbLast = 0.0;
    uint64_t allocationsFirst = 0, allocationsLast = 0;
};

// The process's resident set in MiB (0 where /proc is not available).
double residentMegabytes();

nlohmann::json buildStatsJson(const RenderOptions& options, const VulkanContext& ctx, const Scene& scene,
                              const Renderer& renderer, const std::vector<double>& cpuFrameMs, const RunFootprint& run);

nlohmann::json cameraJson(const CameraState& camera);
nlohmann::json lightsJson(const Scene& scene);

}  // namespace lpv
