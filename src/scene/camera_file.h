// Camera files: the camera JSON that the stats file writes, the interactive app saves and loads,
// `lpv render --camera-json` renders from and the toolkit's reference renderer reads.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace lpv {

// The camera JSON the toolkit reads (scripts/lpvlab/camera_json.py: "camera" with worldFromView,
// column-major, yfov, aspect, znear, zfar) and the renderer's stats JSON writes.
nlohmann::json cameraToJson(const Camera& camera, float aspect);
// The inner "camera" object alone (the stats file writes it beside its other blocks).
nlohmann::json cameraObjectJson(const glm::mat4& worldFromView, float yfov, float aspect, float znear, float zfar);
// Reads the "camera" object of such a file; throws InputError naming the file for anything else.
Camera readCameraFile(const std::string& path);

}  // namespace lpv
