#include "scene/camera_file.h"

#include <cmath>

#include "core/input_error.h"
#include "core/json_file.h"

namespace lpv {

nlohmann::json cameraObjectJson(const glm::mat4& worldFromView, float yfov, float aspect, float znear, float zfar) {
    nlohmann::json m = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m.push_back(worldFromView[c][r]);
    return {{"worldFromView", m}, {"yfov", yfov}, {"aspect", aspect}, {"znear", znear}, {"zfar", zfar}};
}

nlohmann::json cameraToJson(const Camera& camera, float aspect) {
    return {{"camera", cameraObjectJson(camera.worldFromView, camera.yfov, aspect, camera.znear, camera.zfar)}};
}

Camera readCameraFile(const std::string& path) {
    const nlohmann::json doc = readSmallJsonFile(path, "a camera JSON");
    if (!doc.is_object() || !doc.contains("camera") || !doc["camera"].is_object())
        throw InputError(path + ": no \"camera\" object (the camera JSON of the stats file or the app's camera save)");
    const nlohmann::json& c = doc["camera"];
    auto number = [&](const char* key, float fallback, bool required) {
        if (!c.contains(key)) {
            if (required) throw InputError(path + ": camera." + key + " is missing");
            return fallback;
        }
        if (!c[key].is_number() || !std::isfinite(c[key].get<double>()) || !std::isfinite(c[key].get<float>()))
            throw InputError(path + ": camera." + key + " must be a finite number");
        return c[key].get<float>();
    };
    Camera camera;
    camera.name = "camera file";
    const nlohmann::json& m = c.value("worldFromView", nlohmann::json());
    if (!m.is_array() || m.size() != 16) throw InputError(path + ": camera.worldFromView must be 16 numbers (column-major)");
    for (int i = 0; i < 16; ++i) {
        if (!m[size_t(i)].is_number() || !std::isfinite(m[size_t(i)].get<float>()))
            throw InputError(path + ": camera.worldFromView must be 16 finite numbers");
        camera.worldFromView[i / 4][i % 4] = m[size_t(i)].get<float>();
    }
    camera.yfov = number("yfov", 0.8f, true);
    camera.znear = number("znear", 0.05f, false);
    camera.zfar = number("zfar", 0.0f, false);
    if (!(camera.yfov > 1e-4f && camera.yfov < 3.1f)) throw InputError(path + ": camera.yfov must be in (0, pi) radians");
    if (!(camera.znear > 0.0f)) throw InputError(path + ": camera.znear must be positive");
    const glm::vec3 forward = glm::vec3(camera.worldFromView[2]);
    if (!(glm::length(forward) > 1e-6f)) throw InputError(path + ": camera.worldFromView has no view direction");
    return camera;
}

}  // namespace lpv
