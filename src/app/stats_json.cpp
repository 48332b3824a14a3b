#include "app/stats_json.h"

#include "scene/camera_file.h"

#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "core/vk_context.h"

namespace lpv {

namespace {
nlohmann::json vec3Json(const glm::vec3& v) { return {v.x, v.y, v.z}; }

const char* lightTypeName(LightType t) {
    switch (t) {
        case LightType::Directional: return "directional";
        case LightType::Spot: return "spot";
        default: return "point";
    }
}
}  // namespace

nlohmann::json cameraJson(const CameraState& camera) {
    return cameraObjectJson(camera.worldFromView, camera.yfov, camera.aspect, camera.znear, camera.zfar);
}

nlohmann::json lightsJson(const Scene& scene) {
    nlohmann::json lights = nlohmann::json::array();
    for (const Light& l : scene.lights)
        lights.push_back({{"type", lightTypeName(l.type)},
                          {"color", vec3Json(l.color)},
                          {"intensity", l.intensity},
                          {"position", vec3Json(l.position)},
                          {"direction", vec3Json(l.direction)},
                          {"innerConeAngle", l.innerConeAngle},
                          {"outerConeAngle", l.outerConeAngle},
                          {"range", l.range}});
    return lights;
}

double indirectOfDirect(const HostImage& hdr, const HostImage& indirect) {
    double direct = 0.0, added = 0.0;
    const size_t pixels = size_t(hdr.width) * hdr.height;
    auto luminance = [](const HostImage& image, size_t i) {
        const float* p = &image.pixels[i * image.channels];
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    for (size_t i = 0; i < pixels; ++i) {
        const double a = luminance(indirect, i);
        added += a;
        direct += luminance(hdr, i) - a;
    }
    return direct > 0.0 ? added / direct : 0.0;
}

nlohmann::json hostJson() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model;
    std::set<std::string> flags;
    while (std::getline(cpuinfo, line) && (model.empty() || flags.empty())) {
        const size_t colon = line.find(':');
        if (colon == std::string::npos) continue;
        std::istringstream value(line.substr(colon + 1));
        if (model.empty() && line.rfind("model name", 0) == 0) std::getline(value >> std::ws, model);
        // x86 lists "flags", ARM "Features".
        if (flags.empty() && (line.rfind("flags", 0) == 0 || line.rfind("Features", 0) == 0))
            for (std::string flag; value >> flag;) flags.insert(flag);
    }
    nlohmann::json simd = nlohmann::json::array();
    for (const char* f : {"sse4_2", "avx", "avx2", "fma", "avx512f", "avx512bw", "avx512vl", "asimd", "sve"})
        if (flags.count(f)) simd.push_back(f);
    return {{"cpu_model", model.empty() ? nlohmann::json(nullptr) : nlohmann::json(model)},
            {"cores", std::thread::hardware_concurrency()},
            {"simd", simd}};
}

double residentMegabytes() {
    std::ifstream statm("/proc/self/statm");
    unsigned long long sizePages = 0, residentPages = 0;
    if (!(statm >> sizePages >> residentPages)) return 0.0;
    return double(residentPages) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

nlohmann::json buildStatsJson(const RenderOptions& options, const VulkanContext& ctx, const Scene& scene,
                              const Renderer& renderer, const std::vector<double>& cpuFrameMs, const RunFootprint& run) {
    nlohmann::json passes = nlohmann::json::array();
    double frameGpuMs = 0.0;
    for (const TimingSummary& t : renderer.timer().summaries()) {
        if (t.name == "frame") {
            frameGpuMs = t.medianMs;
            continue;
        }
        passes.push_back({{"name", t.name}, {"median_ms", t.medianMs}, {"min_ms", t.minMs}, {"max_ms", t.maxMs},
                          {"samples", t.samples}});
    }
    const Config& c = options.config;
    gpu::LuminanceStats lum = renderer.luminanceStats();
    nlohmann::json stats = {
        {"device", ctx.deviceName},
        {"driver", ctx.driverName},
        {"host", hostJson()},
        {"resolution", {c.width, c.height}},
        {"frames", c.frames},
        {"warmup", c.warmup},
        {"config", configToJson(c)},
        {"passes", passes},
        {"frame_gpu_ms_median", frameGpuMs},
        {"frame_cpu_ms_median", median(cpuFrameMs)},
        {"scene",
         {{"path", scene.sourcePath},
          {"load_seconds", scene.stats.loadSeconds},
          {"triangles", scene.stats.triangleCount},
          {"draws", scene.stats.drawCount},
          {"textures", scene.stats.textureCount},
          {"materials", scene.stats.materialCount},
          {"nodes", scene.stats.nodeCount},
          {"lights", scene.lights.size()},
          {"cameras", scene.cameras.size()},
          {"bounds_min", vec3Json(scene.bounds.min)},
          {"bounds_max", vec3Json(scene.bounds.max)},
          {"warnings", scene.warnings}}},
        {"visible_draws", renderer.frameData().cameraDraws.size()},
        {"camera", cameraJson(renderer.camera())},
        {"lights", lightsJson(scene)},
        {"exposure",
         {{"log_average_luminance", lum.logAverage},
          {"min_luminance", lum.minLum},
          {"max_luminance", lum.maxLum},
          {"trimmed_min_luminance", lum.trimmedMinLum},
          {"trimmed_max_luminance", lum.trimmedMaxLum},
          {"key", lum.key},
          {"adapted_luminance", lum.adaptedLuminance},
          {"scale", lum.exposureScale}}},
        {"gi_method", c.giMethod},
        {"lpv", nullptr},
        {"gi",
         {{"indirect_of_direct", run.indirectOfDirect >= 0.0 ? nlohmann::json(run.indirectOfDirect) : nlohmann::json(nullptr)},
          {"note", run.indirectOfDirect >= 0.0 && run.indirectOfDirect < kNegligibleIndirectOfDirect && c.giMethod != "none"
                       ? nlohmann::json("the GI adds under 0.5 % of the direct light here: gi.method=none gives the same "
                                        "image at a fraction of the cost")
                       : nlohmann::json(nullptr)}}},
        {"vpl_gather", nullptr},
        {"gpu_memory_bytes", renderer.gpuMemoryBytes()},
        {"gpu_memory_planned_bytes", renderer.plannedMemoryBytes()},
        {"validation_messages", ctx.validationMessageCount()},
        {"run",
         {{"resident_mb_after_first_frame", run.residentMbFirst},
          {"resident_mb_after_last_frame", run.residentMbLast},
          {"device_allocations_after_first_frame", run.allocationsFirst},
          {"device_allocations_after_last_frame", run.allocationsLast}}},
    };
    // The method's own blocks ("lpv", "vpl_gather") replace their nulls.
    if (renderer.gi()) renderer.gi()->addStats(stats);
    return stats;
}

}  // namespace lpv
