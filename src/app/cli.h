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
    std::string device;             // "" = auto
    bool validate = false;
    bool strict = false;            // --strict: refuse scene files outside the scene's folder
    double timeoutSeconds = 0.0;    // --timeout S; 0 = none
};

// The AOV names `--aov` accepts.
const std::vector<std::string>& knownAovs();

// Parses the arguments after "render". Throws InputError on anything malformed.
RenderOptions parseRenderArguments(const std::vector<std::string>& args);

std::string usageText();

// Checks the output folder and the stats path before anything is rendered, creating the
// folders they need: an unusable path fails here, not after the images were written. Throws
// InputError.
void prepareOutputPaths(const RenderOptions& options);

}  // namespace lpv
