// Command-line parsing for `lpv render` (and the help text). Shortcut flags such as --width
// are the same as --set render.width=..., so every value is validated by the config table.
#pragma once

#include <string>
#include <vector>

#include "config/config.h"

namespace lpv {

struct RenderOptions {
    std::string scenePath;
    Config config;
    std::string outDir = "out";
    std::string statsPath;          // "" = no stats JSON
    std::vector<std::string> aovs;  // knownAovs()
    std::string cameraJsonPath;     // --camera-json FILE: the camera of a camera JSON (camera_file.h) replaces render.camera's
    std::string device;             // "" = auto
    bool validate = false;
    bool strict = false;            // --strict: refuse scene files outside the scene's folder
    double timeoutSeconds = 0.0;    // --timeout S; 0 = none
};

// `lpv view`: the options it shares with render (scene, config, size, device, validation, out
// folder for screenshots and saves) and its own.
struct ViewOptions {
    RenderOptions render;
    std::string scriptPath;      // --script FILE: drive the window from a script (view_script.h)
    uint64_t maxFrames = 0;      // --frames N: close after N frames (0 = when the window closes)
    std::string screenshotStem;  // --screenshot STEM: STEM.png and STEM.exr of the last frame
    std::string referencePath;   // --reference FILE.exr: the error panel's reference
    bool vsync = true;           // --no-vsync: present as fast as frames come
};

// The AOV names `--aov` accepts.
const std::vector<std::string>& knownAovs();

// Parses the arguments after "render". Throws InputError on anything malformed.
RenderOptions parseRenderArguments(const std::vector<std::string>& args);

// Parses the arguments after "view". Throws InputError on anything malformed.
ViewOptions parseViewArguments(const std::vector<std::string>& args);

std::string usageText();

// Checks the output folder and the stats path before anything is rendered, creating the
// folders they need: an unusable path fails here, not after the images were written. Throws
// InputError.
void prepareOutputPaths(const RenderOptions& options);

}  // namespace lpv
