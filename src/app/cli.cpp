#include "app/cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <sstream>

#include "core/number_text.h"

namespace lpv {

const std::vector<std::string>& knownAovs() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> list;
        for (const AovInfo& aov : aovs()) list.emplace_back(aov.name);
        return list;
    }();
    return names;
}

namespace {

// The AOV names that need `need` from gi.method, comma-separated (from the one AOV table).
std::string aovNamesNeeding(GiNeed need) {
    std::string names;
    for (const AovInfo& aov : aovs()) {
        if (aov.needs != need) continue;
        if (!names.empty()) names += ", ";
        names += aov.name;
    }
    return names;
}

}  // namespace

std::string usageText() {
    std::ostringstream s;
    s << "lpv: research renderer for light propagation volumes and screen-space GI (Vulkan; headless or in a window)\n"
         "\n"
         "usage:\n"
         "  lpv render --scene FILE [options]   render a glTF 2.0 scene (.gltf or .glb)\n"
         "  lpv view --scene FILE [options]     open the scene in a window: camera, live settings, timings,\n"
         "                                      error against a reference (docs/VIEWER.md)\n"
         "  lpv devices                         list the Vulkan devices\n"
         "  lpv methods [--json]                list the GI methods, debug views and AOVs\n"
         "  lpv encode-hdr IN.exr OUT.png --encoding rgbm|rgbd|rgbe|logluv [--range R]\n"
         "                                      store an HDR image (environment map) as an encoded\n"
         "                                      8-bit PNG (ambient.environment_encoding)\n"
         "  lpv --help                          this text\n"
         "\n"
         "render options:\n"
         "  --scene FILE          glTF 2.0 scene (required)\n"
         "  --config FILE.json    flat JSON config applied over the defaults (configs/default.json)\n"
         "  --set key=value       override one config key (repeatable, applied in order)\n"
         "  --width W --height H  output size (render.width, render.height)\n"
         "  --frames N            counted frames (render.frames)\n"
         "  --warmup K            frames rendered before counting (render.warmup)\n"
         "  --camera I            glTF camera index (render.camera)\n"
         "  --camera-json FILE    render from the camera in FILE (a stats JSON, or a camera saved by lpv view)\n"
         "  --out DIR             output folder (default out/): frame.png, frame.exr, <aov>.exr\n"
         "  --stats FILE.json     write device, config, per-pass GPU times and scene stats\n"
         "  --aov LIST            comma-separated extra EXR outputs: " << aovNamesNeeding(GiNeed::Nothing) << ";\n"
         "                        with ssao or ssdo in gi.method: " << aovNamesNeeding(GiNeed::Occlusion) << "\n"
         "  --device NAME|INDEX   pick a Vulkan device (default: a discrete GPU, else the first one)\n"
         "  --validate            enable the Vulkan validation layer; any message fails the run (exit 2)\n"
         "  --timeout S           stop a run that takes longer than S seconds (one error line, exit 1, no output)\n"
         "  --strict              refuse a scene whose buffers or images lie outside its folder ('../', absolute\n"
         "                        paths; glTF allows them, so without --strict they load with a warning)\n"
         "\n"
         "view options (besides --scene, --config, --set, --width, --height, --camera, --camera-json, --out,\n"
         "--device, --validate, --strict, --timeout):\n"
         "  --script FILE         drive the window from a script of steps (docs/VIEWER.md), then exit\n"
         "  --frames N            close after N frames\n"
         "  --screenshot STEM     on exit write STEM.png and STEM.exr of the last frame (in --out)\n"
         "  --reference FILE.exr  a path-traced reference of this view: the error panel scores each frame\n"
         "  --no-vsync            present frames as fast as they come\n"
         "  keys: WASD/QE fly, right mouse look, wheel speed, Tab orbit/fly, R reset camera, F1 panels,\n"
         "        F12 screenshot, Esc quit\n"
         "\n"
         "GI methods (--set gi.method=NAME):\n";
    for (const GiMethodInfo& method : giMethods()) {
        s << "  " << method.name;
        for (size_t pad = method.name.size(); pad < 20; ++pad) s << ' ';
        s << method.summary << "\n";
    }
    s << "\n"
         "config keys (see configs/default.json, docs/CONVENTIONS.md, docs/LPV.md, docs/SSDO.md):\n";
    for (const ConfigKeyInfo& key : configKeyInfos()) {
        std::string head = "  " + key.name + "  " + key.range;
        s << head;
        for (size_t pad = head.size(); pad < 52; ++pad) s << ' ';
        s << " " << key.help << (key.scope == KeyScope::Run ? " (lpv render only)" : "") << "\n";
    }
    s << "\nexit status: 0 success, 1 bad input (one 'error:' line), 2 validation-layer messages\n";
    return s.str();
}

void prepareOutputPaths(const RenderOptions& options) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path out(options.outDir);
    if (fs::exists(out, error) && !fs::is_directory(out, error))
        throw InputError("--out " + options.outDir + ": exists and is not a folder");
    fs::create_directories(out, error);
    if (error) throw InputError("--out " + options.outDir + ": cannot create the folder (" + error.message() + ")");
    if (options.statsPath.empty()) return;
    const fs::path stats(options.statsPath);
    if (fs::is_directory(stats, error)) throw InputError("--stats " + options.statsPath + ": is a folder, not a file");
    if (stats.has_parent_path()) {
        fs::create_directories(stats.parent_path(), error);
        if (error)
            throw InputError("--stats " + options.statsPath + ": cannot create its folder (" + error.message() + ")");
    }
}

namespace {

// What both `render` and `view` take, collected before the config is built.
struct ArgumentState {
    std::vector<std::string> overrides;
    std::string configPath;
};

// A flag's value; a following option is not a value: "--camera --out d" is a missing value,
// not camera "--out".
const std::string& flagValue(const std::vector<std::string>& args, size_t& i) {
    if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) throw InputError(args[i] + " needs a value");
    return args[++i];
}

// The options both commands share; false for any other.
bool parseSharedOption(const std::vector<std::string>& args, size_t& i, RenderOptions& options, ArgumentState& state) {
    const std::string& a = args[i];
    if (a == "--scene") options.scenePath = flagValue(args, i);
    else if (a == "--config") state.configPath = flagValue(args, i);
    else if (a == "--set") state.overrides.push_back(flagValue(args, i));
    else if (a == "--width") state.overrides.push_back("render.width=" + flagValue(args, i));
    else if (a == "--height") state.overrides.push_back("render.height=" + flagValue(args, i));
    else if (a == "--camera") state.overrides.push_back("render.camera=" + flagValue(args, i));
    else if (a == "--out") options.outDir = flagValue(args, i);
    else if (a == "--camera-json") options.cameraJsonPath = flagValue(args, i);
    else if (a == "--device") options.device = flagValue(args, i);
    else if (a == "--validate") options.validate = true;
    else if (a == "--strict") options.strict = true;
    else if (a == "--timeout") {
        const std::string& text = flagValue(args, i);
        const std::optional<double> seconds = parseFiniteNumber(text);
        if (!seconds || *seconds <= 0.0 || *seconds > 1e6)
            throw InputError("--timeout expects seconds, a number in (0, 1e6], got '" + text + "'");
        options.timeoutSeconds = *seconds;
    } else {
        return false;
    }
    return true;
}

// The config from the defaults, the config file and the overrides, in that order.
void finishSharedOptions(RenderOptions& options, const ArgumentState& state, const char* command) {
    if (options.scenePath.empty()) throw InputError(std::string(command) + " needs --scene FILE (see lpv --help)");
    if (!state.configPath.empty()) applyConfigFile(options.config, state.configPath);
    for (const std::string& o : state.overrides) applyOverride(options.config, o);
    validateConfig(options.config);
}

}  // namespace

RenderOptions parseRenderArguments(const std::vector<std::string>& args) {
    RenderOptions options;
    ArgumentState state;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (parseSharedOption(args, i, options, state)) continue;
        if (a == "--frames") state.overrides.push_back("render.frames=" + flagValue(args, i));
        else if (a == "--warmup") state.overrides.push_back("render.warmup=" + flagValue(args, i));
        else if (a == "--stats") options.statsPath = flagValue(args, i);
        else if (a == "--aov") {
            std::stringstream list(flagValue(args, i));
            std::string name;
            while (std::getline(list, name, ',')) {
                if (name.empty()) continue;
                const auto& known = knownAovs();
                if (std::find(known.begin(), known.end(), name) == known.end()) {
                    std::string list;
                    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
                    throw InputError("--aov: unknown AOV '" + name + "' (known: " + list + ")");
                }
                if (std::find(options.aovs.begin(), options.aovs.end(), name) == options.aovs.end())
                    options.aovs.push_back(name);
            }
        } else {
            throw InputError("unknown option '" + a + "' (see lpv --help)");
        }
    }
    finishSharedOptions(options, state, "render");
    for (const std::string& aov : options.aovs) {
        try {
            checkAovAvailable(aov, options.config.giMethod);
        } catch (const InputError& e) {
            throw InputError("--aov " + aov + ": " + e.text);
        }
    }
    return options;
}

ViewOptions parseViewArguments(const std::vector<std::string>& args) {
    ViewOptions options;
    ArgumentState state;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (parseSharedOption(args, i, options.render, state)) continue;
        if (a == "--script") options.scriptPath = flagValue(args, i);
        else if (a == "--frames") {
            const std::string& text = flagValue(args, i);
            char* end = nullptr;
            const long frames = std::strtol(text.c_str(), &end, 10);
            if (end == text.c_str() || *end != '\0' || frames < 1 || frames > 100000000)
                throw InputError("--frames expects a frame count in [1, 100000000], got '" + text + "'");
            options.maxFrames = uint64_t(frames);
        } else if (a == "--screenshot") options.screenshotStem = flagValue(args, i);
        else if (a == "--reference") options.referencePath = flagValue(args, i);
        else if (a == "--no-vsync") options.vsync = false;
        else throw InputError("unknown option '" + a + "' (see lpv --help)");
    }
    finishSharedOptions(options.render, state, "view");
    return options;
}

}  // namespace lpv
