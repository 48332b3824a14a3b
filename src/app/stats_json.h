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
    // Mean luminance of the last frame's indirect light (the GI's part) over its direct light;
    // negative when not measured.
    double indirectOfDirect = -1.0;
};

// Below this share of the direct light the GI adds nothing a viewer or a metric can see, and
// the stats JSON says that gi.method=none gives the same image (docs/LPV_CALIBRATION.md).
inline constexpr double kNegligibleIndirectOfDirect = 0.005;

// The scene's lights as the toolkit's camera JSON lists them (scripts/lpvlab/camera_json.py).
nlohmann::json lightsJson(const Scene& scene);

// Mean luminance of the indirect image over that of hdr minus indirect (both linear RGB).
double indirectOfDirect(const HostImage& hdr, const HostImage& indirect);

// The process's resident set in MiB (0 where /proc is not available).
double residentMegabytes();

// The machine the run measured (lavapipe speed is CPU speed: machines of one kind differ several
// times): the CPU model, the cores this process may use and the SIMD extensions the CPU has.
nlohmann::json hostJson();

nlohmann::json buildStatsJson(const RenderOptions& options, const VulkanContext& ctx, const Scene& scene,
                              const Renderer& renderer, const std::vector<double>& cpuFrameMs, const RunFootprint& run);

nlohmann::json cameraJson(const CameraState& camera);
nlohmann::json lightsJson(const Scene& scene);

}  // namespace lpv
