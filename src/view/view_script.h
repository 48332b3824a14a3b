// Scripts for `lpv view --script FILE`: the actions a person would take in the window, one
// step per frame, so that CI can drive the interactive app under Xvfb and check what it shows.
//
// A script is a JSON object {"steps": [step, ...]}; each step is an object with exactly one of:
//   {"frames": N}                     render N frames (1 to 10000) with no input
//   {"set": {"key": value, ...}}      change config keys, as the settings panel does
//   {"camera": {"move": [x, y, z], "look": [dx, dy], "scroll": s, "seconds": t}}
//                                     one frame of camera input (camera_controller.h)
//   {"mode": "fly" | "orbit"}         camera mode
//   {"reset_camera": true}            back to the scene's camera
//   {"load_camera": PATH}             a camera JSON (the stats file's or a saved one)
//   {"save_camera": PATH}             the camera as it stands, as camera JSON
//   {"save_config": PATH}             the settings as a flat config JSON for lpv render
//   {"screenshot": STEM}              the frame: STEM.png (display) and STEM.exr (linear HDR)
//   {"window_screenshot": PATH.png}   the window as presented, panels included
//   {"reference": PATH.exr}           load a reference for the error panel
//   {"error_json": PATH}              the error panel's numbers as JSON
//   {"compare": "split" | "difference" | "heatmap" | "off"}  the comparison view
//   {"divider": F}                    where the split view's divider stands, a fraction of the width
//   {"panels": true | false}          show or hide the panels (F1)
//   {"vsync": true | false}           present with or without vsync (the swapchain is recreated)
//   {"tab": NAME}                     show a tab of the panel: Settings, Frame, Camera, Lights, Reference
//   {"record_path": PATH}             start recording the camera path (the stability tool's format)
//   {"stop_recording": true}          stop and write it
//   {"path_trace": SPP}               path-trace this view with the toolkit (as the Reference tab's
//                                     button does), wait for it and load it as the reference
// The app exits 0 after the last step (or with the error of the step that failed).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "view/camera_controller.h"

namespace lpv {

struct ViewStep {
    enum class Kind {
        Frames, Set, Camera, Mode, ResetCamera, LoadCamera, SaveCamera, SaveConfig, Screenshot,
        WindowScreenshot, Reference, ErrorJson, Compare, Divider, Panels, RecordPath, StopRecording, PathTrace, Tab, Vsync
    };
    Kind kind = Kind::Frames;
    uint32_t frames = 1;    // Frames: the count; PathTrace: samples per pixel
    float number = 0.0f;    // Divider
    bool flag = false;      // Panels, Vsync
    nlohmann::json values;  // Set: the key -> value object
    CameraInput camera;
    std::string text;       // paths, mode and compare names
};

// Throws InputError naming the file and the step for anything malformed.
std::vector<ViewStep> readViewScript(const std::string& path);
std::vector<ViewStep> parseViewScript(const nlohmann::json& document, const std::string& where);

}  // namespace lpv
