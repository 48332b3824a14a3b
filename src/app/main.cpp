// lpv: command-line entry point. `lpv render` renders a glTF scene headless and writes the
// tone-mapped PNG, the linear EXR, optional AOVs and a stats JSON.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "app/cli.h"
#include "app/encode_hdr.h"
#include "app/frame_outputs.h"
#include "app/run_watchdog.h"
#include "app/stats_json.h"
#include "app/view_app.h"
#include "core/vk_context.h"
#include "io/image_io.h"
#include "io/pending_outputs.h"
#include "scene/camera_file.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace {

using namespace lpv;

// render.animate_camera_deg / render.animate_light_deg: turns the camera (about the scene's
// vertical axis through the bounds centre) and every light (its direction, and its position about
// the same axis) by the given angle once per frame, for long runs and stability studies.
void animateScene(Scene& scene, const Config& config) {
    const glm::vec3 centre = scene.bounds.center();
    auto turn = [&](float degrees) {
        return glm::translate(glm::mat4(1.0f), centre) * glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0)) *
               glm::translate(glm::mat4(1.0f), -centre);
    };
    if (config.animateCameraDeg != 0.0f) {
        Camera& camera = scene.cameras.at(size_t(config.cameraIndex));
        camera.worldFromView = turn(config.animateCameraDeg) * camera.worldFromView;
    }
    if (config.animateLightDeg != 0.0f) {
        const glm::mat4 m = turn(config.animateLightDeg);
        for (Light& light : scene.lights) {
            light.position = glm::vec3(m * glm::vec4(light.position, 1.0f));
            light.direction = glm::normalize(glm::vec3(m * glm::vec4(light.direction, 0.0f)));
        }
    }
}

int runRender(const std::vector<std::string>& args) {
    RenderOptions options = parseRenderArguments(args);
    RunWatchdog watchdog(options.timeoutSeconds);
    prepareOutputPaths(options);
    Config& config = options.config;
    watchdog.setPhase("loading " + options.scenePath);
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "lpv: loading %s\r", escapeControlCharacters(options.scenePath).c_str());
    Scene scene = loadGltfScene(options.scenePath, {.strict = options.strict});
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
    addDefaultCameraAndLights(scene, config, float(config.width) / float(config.height));
    if (size_t(config.cameraIndex) >= scene.cameras.size())
        throw InputError("render.camera = " + std::to_string(config.cameraIndex) + " but " + options.scenePath + " has " +
                         std::to_string(scene.cameras.size()) + " camera(s)");
    if (!options.cameraJsonPath.empty()) scene.cameras[size_t(config.cameraIndex)] = readCameraFile(options.cameraJsonPath);

    watchdog.setPhase("creating the renderer");
    VulkanContext ctx(ContextOptions{.validation = options.validate, .device = options.device});
    Renderer renderer(ctx, scene, config, options.aovs);
    std::vector<double> cpuFrameMs;
    RunFootprint run;
    const uint32_t frames = config.warmup + config.frames;
    // Progress on stderr when it is a terminal (never in logs or pipes, where one line per
    // message is the contract): the frame count, rewritten in place.
    const bool progress = isatty(STDERR_FILENO) && frames > 1;
    for (uint32_t frame = 0; frame < frames; ++frame) {
        if (progress) std::fprintf(stderr, "\rlpv: frame %u of %u", frame + 1, frames);
        if (frame > 0) animateScene(scene, config);
        auto start = std::chrono::steady_clock::now();
        bool counted = frame >= config.warmup;
        watchdog.setPhase("rendering frame " + std::to_string(frame + 1) + " of " + std::to_string(frames));
        renderer.renderFrame(counted);
        auto end = std::chrono::steady_clock::now();
        if (counted) cpuFrameMs.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        if (frame == 0) run.residentMbFirst = residentMegabytes(), run.allocationsFirst = liveDeviceAllocations();
    }
    if (progress) std::fprintf(stderr, "\r\033[K");  // clear the progress line
    run.residentMbLast = residentMegabytes();
    run.allocationsLast = liveDeviceAllocations();
    // Each image is read back once: the HDR frame serves frame.exr and the stats, the indirect
    // light the stats and its AOV.
    const HostImage hdr = renderer.readback("hdr");
    std::optional<HostImage> indirect;
    auto indirectImage = [&]() -> const HostImage& {
        if (!indirect) indirect = renderer.readback("indirect");
        return *indirect;
    };
    if (!options.statsPath.empty() && config.giMethod != "none") run.indirectOfDirect = indirectOfDirect(hdr, indirectImage());

    // Every output goes to a temporary name first and is renamed only once all of them are
    // written and the run has succeeded (no half output: pending_outputs.h).
    watchdog.setPhase("writing the outputs");
    PendingOutputs outputs;
    outputs.write(options.outDir + "/frame.png", [&](const std::string& path) { writeDisplayPng(path, renderer.readback("display")); });
    outputs.write(options.outDir + "/frame.exr", [&](const std::string& path) { writeImageExr(path, hdr); });
    for (const std::string& aov : options.aovs)
        outputs.write(options.outDir + "/" + aov + ".exr", [&](const std::string& path) {
            writeImageExr(path, aov == "indirect" ? indirectImage() : renderer.readback(aov));
        });
    if (!options.statsPath.empty()) {
        outputs.write(options.statsPath, [&](const std::string& path) {
            std::ofstream file(path);
            if (!(file << buildStatsJson(options, ctx, scene, renderer, cpuFrameMs, run).dump(2) << "\n"))
                throw InputError(options.statsPath + ": cannot write");
        });
    }
    if (ctx.validationMessageCount() > 0) {
        std::fprintf(stderr, "error: %u Vulkan validation message(s); no output written\n", ctx.validationMessageCount());
        return 2;
    }
    outputs.commit();
    for (const std::string& path : outputs.paths()) std::printf("wrote %s\n", path.c_str());
    return 0;
}

int runDevices() {
    VulkanContext ctx(ContextOptions{});
    for (const PhysicalDeviceInfo& d : VulkanContext::listDevices(ctx.instance)) std::printf("%s\n", d.name.c_str());
    return 0;
}

// `lpv methods [--json]`: the names other tools must not copy (the sweep harness is tested against
// this output): GI methods, debug views and AOVs; with --json also every config key with its range
// and help.
int runMethods(const std::vector<std::string>& args) {
    const bool json = !args.empty() && args[0] == "--json";
    if (args.size() > (json ? 1u : 0u)) throw InputError("methods: unexpected argument '" + args.back() + "' (only --json)");
    const nlohmann::json lists = {{"gi_methods", allowedValues("gi.method")},
                                  {"debug_views", allowedValues("render.debug_view")},
                                  {"aovs", knownAovs()}};
    if (json) {
        nlohmann::json document = lists;
        document["gi_method_summaries"] = nlohmann::json::object();
        for (const GiMethodInfo& method : giMethods())
            document["gi_method_summaries"][std::string(method.name)] = std::string(method.summary);
        document["config_keys"] = nlohmann::json::array();
        for (const ConfigKeyInfo& key : configKeyInfos())
            document["config_keys"].push_back(
                {{"name", key.name}, {"range", key.range}, {"allowed", key.allowed}, {"help", key.help}});
        std::printf("%s\n", document.dump(2).c_str());
        return 0;
    }
    for (const auto& [name, values] : lists.items()) {
        std::printf("%s:", name.c_str());
        for (const auto& v : values) std::printf(" %s", v.get<std::string>().c_str());
        std::printf("\n");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            std::fputs(lpv::usageText().c_str(), args.empty() ? stderr : stdout);
            return args.empty() ? 1 : 0;
        }
        if (args[0] == "render") {
            std::vector<std::string> rest(args.begin() + 1, args.end());
            if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
                std::fputs(lpv::usageText().c_str(), stdout);
                return 0;
            }
            return runRender(rest);
        }
        if (args[0] == "view") {
            std::vector<std::string> rest(args.begin() + 1, args.end());
            if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
                std::fputs(lpv::usageText().c_str(), stdout);
                return 0;
            }
            return lpv::runView(rest);
        }
        if (args[0] == "devices") return runDevices();
        if (args[0] == "encode-hdr") return lpv::runEncodeHdr(std::vector<std::string>(args.begin() + 1, args.end()));
        if (args[0] == "methods") return runMethods(std::vector<std::string>(args.begin() + 1, args.end()));
        throw lpv::InputError("unknown command '" + args[0] + "' (see lpv --help)");
    } catch (const lpv::InputError& e) {
        std::fprintf(stderr, "error: %s\n", lpv::escapeControlCharacters(e.what()).c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", lpv::escapeControlCharacters(e.what()).c_str());
        return 1;
    }
}
