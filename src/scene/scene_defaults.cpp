#include "scene/scene_defaults.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <glm/gtc/matrix_transform.hpp>

#include "core/input_error.h"

namespace lpv {

namespace {

void warn(Scene& scene, const std::string& text) {
    const std::string line = scene.sourcePath + ": " + text;
    std::cerr << "warning: " << escapeControlCharacters(line) << "\n";
    scene.warnings.push_back(line);
}

}  // namespace

void addDefaultCameraAndLights(Scene& scene, const Config& config, float imageAspect) {
    const bool haveBounds = scene.bounds.valid();
    const glm::vec3 center = haveBounds ? scene.bounds.center() : glm::vec3(0.0f);
    const float radius = haveBounds ? std::max(0.5f * glm::length(scene.bounds.extent()), 1e-3f) : 1.0f;

    if (scene.cameras.empty()) {
        const float aspect = imageAspect > 0.0f && std::isfinite(imageAspect) ? imageAspect : 1.0f;
        const float yfov = glm::radians(config.fitFovDeg);
        const float halfY = 0.5f * yfov;
        const float halfX = std::atan(std::tan(halfY) * aspect);
        const float halfNarrow = std::min(halfY, halfX);
        const float distance = 1.05f * radius / std::sin(halfNarrow);
        const float elevation = glm::radians(20.0f);
        const glm::vec3 toEye(0.0f, std::sin(elevation), std::cos(elevation));
        const glm::vec3 eye = center + toEye * distance;

        Camera camera;
        camera.name = "fitted";
        // lookAt builds viewFromWorld with the view looking down -Z (glTF convention).
        camera.worldFromView = glm::inverse(glm::lookAt(eye, center, glm::vec3(0.0f, 1.0f, 0.0f)));
        camera.yfov = yfov;
        camera.aspectRatio = aspect;
        camera.znear = std::max(0.5f * (distance - radius), radius * 1e-3f);
        camera.zfar = 2.0f * (distance + radius);
        scene.cameras.push_back(camera);
        warn(scene, "no camera in the scene; added one fitted to the scene bounds");
    }

    if (scene.lights.empty()) {
        const Light sun = defaultSun(scene, config);
        scene.lights.push_back(sun);
        warn(scene, "no lights in the scene; added a directional sun from the configuration");
    }
}

Light defaultSun(const Scene& scene, const Config& config) {
    const bool haveBounds = scene.bounds.valid();
    const glm::vec3 center = haveBounds ? scene.bounds.center() : glm::vec3(0.0f);
    const float radius = haveBounds ? std::max(0.5f * glm::length(scene.bounds.extent()), 1e-3f) : 1.0f;
    const float elevation = glm::radians(config.sunElevationDeg);
    const float azimuth = glm::radians(config.sunAzimuthDeg);
    const glm::vec3 towardsSun(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                               std::cos(elevation) * std::cos(azimuth));
    Light sun;
    sun.name = "default sun";
    sun.type = LightType::Directional;
    sun.color = config.sunColor;
    sun.intensity = config.sunIlluminance;
    sun.direction = -towardsSun;
    sun.position = center + towardsSun * (2.0f * radius);  // only a hint for shadow fitting
    return sun;
}

}  // namespace lpv
