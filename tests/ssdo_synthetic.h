// Synthetic G-buffers for the SSDO tests: analytic scenes made of half-planes, ray cast through
// the pinhole camera of src/ssdo/ssdo_reference.h at each pixel centre (the same reconstruction
// the SSDO estimate uses, so positions read back from these buffers lie on the planes).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "ssdo/ssdo_reference.h"

namespace lpv::test {

// The half of the plane dot(normal, x) = offset where dot(limitNormal, x) >= limitOffset.
struct HalfPlane {
    glm::vec3 normal;
    float offset = 0.0f;
    glm::vec3 limitNormal{0.0f};  // zero: the whole plane
    float limitOffset = 0.0f;
    glm::vec3 light{0.0f};   // E / pi of the direct light on it
    glm::vec3 albedo{0.5f};
};

struct SyntheticScene {
    PinholeCamera camera;
    std::vector<HalfPlane> planes;
};

inline PinholeCamera lookAtCamera(glm::vec3 eye, glm::vec3 target, uint32_t width, uint32_t height, float yfov = 0.8f) {
    PinholeCamera camera;
    camera.yfov = yfov;
    camera.aspect = float(width) / float(height);
    camera.znear = 0.1f;
    camera.zfar = 50.0f;
    camera.viewFromWorld = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    return camera;
}

inline SsdoBuffers rayCast(const SyntheticScene& scene, uint32_t width, uint32_t height) {
    gpu::ViewUniforms view = viewUniformsFor(scene.camera, width, height);
    glm::vec3 eye(view.cameraPosition);
    SsdoBuffers buffers;
    buffers.width = width;
    buffers.height = height;
    size_t count = size_t(width) * height;
    buffers.depth.assign(count, 1.0f);
    buffers.normal.assign(count, glm::vec3(0, 0, 1));
    buffers.light.assign(count, glm::vec3(0.0f));
    buffers.albedo.assign(count, glm::vec3(0.0f));
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            glm::vec3 far = reconstructWorldPosition(view, width, height, int(x), int(y), 0.5f);
            glm::vec3 dir = glm::normalize(far - eye);
            float best = std::numeric_limits<float>::infinity();
            const HalfPlane* hit = nullptr;
            for (const HalfPlane& plane : scene.planes) {
                float denom = glm::dot(plane.normal, dir);
                if (std::abs(denom) < 1e-8f) continue;
                float t = (plane.offset - glm::dot(plane.normal, eye)) / denom;
                if (t <= 0.0f || t >= best) continue;
                glm::vec3 p = eye + t * dir;
                if (glm::dot(plane.limitNormal, p) < plane.limitOffset) continue;
                best = t;
                hit = &plane;
            }
            if (!hit) continue;
            glm::vec4 clip = view.clipFromWorld * glm::vec4(eye + best * dir, 1.0f);
            float depth = clip.z / clip.w;
            if (depth <= 0.0f || depth >= 1.0f) continue;
            size_t i = buffers.index(int(x), int(y));
            buffers.depth[i] = depth;
            buffers.normal[i] = hit->normal;
            buffers.light[i] = hit->light;
            buffers.albedo[i] = hit->albedo;
        }
    }
    return buffers;
}

// An infinite floor y = 0 seen from above at an angle.
inline SyntheticScene flatPlaneScene(uint32_t width, uint32_t height) {
    SyntheticScene scene;
    scene.camera = lookAtCamera({0.3f, 2.0f, 3.0f}, {0, 0, 0}, width, height);
    scene.planes.push_back({{0, 1, 0}, 0.0f, {0, 0, 0}, 0.0f, {0.3f, 0.3f, 0.3f}, {0.5f, 0.5f, 0.5f}});
    return scene;
}

// A 90-degree inside corner along the z axis: floor y = 0 for x >= 0 (grey, lit) and wall x = 0
// for y >= 0 (red, lit), seen along the diagonal so both fill half the image.
inline SyntheticScene cornerScene(uint32_t width, uint32_t height) {
    SyntheticScene scene;
    scene.camera = lookAtCamera({2.5f, 2.5f, 0.4f}, {0, 0, 0}, width, height);
    scene.planes.push_back({{0, 1, 0}, 0.0f, {1, 0, 0}, 0.0f, {0.2f, 0.2f, 0.2f}, {0.5f, 0.5f, 0.5f}});
    scene.planes.push_back({{1, 0, 0}, 0.0f, {0, 1, 0}, 0.0f, {1.0f, 1.0f, 1.0f}, {0.8f, 0.1f, 0.1f}});
    return scene;
}

}  // namespace lpv::test
