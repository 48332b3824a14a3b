#include "app/cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <sstream>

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
    s << "lpv: research renderer for light propagation volumes and screen-space GI (Vulkan, headless)\n"
         "\n"
         "usage:\n"
         "  lpv render --scene FILE [options]   render a glTF 2.0 scene (.gltf or .glb)\n"
         "  lpv devices                         list the Vulkan devices\n"
         "  lpv methods [--json]                list the GI methods, debug views and AOVs\n"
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
         "GI methods (--set gi.method=NAME):\n";
    for (const GiMethodInfo& method : giMethods()) {
        s << "  " << method.name;
        for (size_t pad = method.name.size(); pad < 20; ++pad) s << ' ';
        s << method.summary << "\n";
    }
    s << "\n"
         "config keys (see configs/default.json, docs/CONVENTIONS.md, docs/LPV.md, docs/SSDO.md):\n";
    for (const std::string& key : configKeys()) s << "  " << key << "\n";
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

RenderOptions parseRenderArguments(const std::vector<std::string>& args) {
    RenderOptions options;
    std::vector<std::string> overrides;
    std::string configPath;
    auto value = [&](size_t& i) -> const std::string& {
        // A following option is not a value: "--camera --out d" is a missing value, not camera "--out".
        if (i + 1 >= args.size() || args[i + 1].rfind("--", 0) == 0) throw InputError(args[i] + " needs a value");
        return args[++i];
    };
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--scene") options.scenePath = value(i);
        else if (a == "--config") configPath = value(i);
        else if (a == "--set") overrides.push_back(value(i));
        else if (a == "--width") overrides.push_back("render.width=" + value(i));
        else if (a == "--height") overrides.push_back("render.height=" + value(i));
        else if (a == "--frames") overrides.push_back("render.frames=" + value(i));
        else if (a == "--warmup") overrides.push_back("render.warmup=" + value(i));
        else if (a == "--camera") overrides.push_back("render.camera=" + value(i));
        else if (a == "--out") options.outDir = value(i);
        else if (a == "--stats") options.statsPath = value(i);
        else if (a == "--device") options.device = value(i);
        else if (a == "--validate") options.validate = true;
        else if (a == "--strict") options.strict = true;
        else if (a == "--timeout") {
            const std::string& text = value(i);
            char* end = nullptr;
            const double seconds = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(seconds) || seconds <= 0.0 || seconds > 1e6)
                throw InputError("--timeout expects seconds, a number in (0, 1e6], got '" + text + "'");
            options.timeoutSeconds = seconds;
        }
        else if (a == "--aov") {
            std::stringstream list(value(i));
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
    if (options.scenePath.empty()) throw InputError("render needs --scene FILE (see lpv --help)");
    if (!configPath.empty()) applyConfigFile(options.config, configPath);
    for (const std::string& o : overrides) applyOverride(options.config, o);
    validateConfig(options.config);
    for (const std::string& aov : options.aovs) {
        try {
            checkAovAvailable(aov, options.config.giMethod);
        } catch (const InputError& e) {
            throw InputError("--aov " + aov + ": " + e.text);
        }
    }
    return options;
}

}  // namespace lpv
