// `lpv view`: the interactive front end. A window onto the same Renderer that `lpv render`
// drives (docs/VIEWER.md): camera, settings from the key table, lights, debug views, per-pass
// GPU timings, screenshots, saved settings, and the frame's error against a path-traced reference.
#pragma once

#include <string>
#include <vector>

namespace lpv {

// Runs the window until it closes, the script ends or --frames is reached. Returns the exit
// status; throws InputError for bad input before the window opens.
int runView(const std::vector<std::string>& args);

}  // namespace lpv
