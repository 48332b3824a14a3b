#include "scene/scene_enclosure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "scene/world_triangles.h"

namespace lpv {

namespace {

struct Triangle {
    glm::vec3 v0, edge1, edge2;
};

// Möller-Trumbore, both sides: the distance to a hit strictly ahead of the origin, or -1.
float hitDistance(const Triangle& t, glm::vec3 origin, glm::vec3 direction) {
    glm::vec3 p = glm::cross(direction, t.edge2);
    float det = glm::dot(t.edge1, p);
    if (std::abs(det) < 1e-12f) return -1.0f;
    float inv = 1.0f / det;
    glm::vec3 s = origin - t.v0;
    float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    glm::vec3 q = glm::cross(s, t.edge1);
    float v = glm::dot(direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    float distance = glm::dot(t.edge2, q) * inv;
    return distance > 1e-6f ? distance : -1.0f;
}

}  // namespace

SceneRays sceneRays(const Scene& scene) {
    std::vector<Triangle> triangles;
    forEachWorldTriangle(scene, [&](const WorldTriangle& t) {
        triangles.push_back({t.position[0], t.position[1] - t.position[0], t.position[2] - t.position[0]});
    });
    if (triangles.empty() || !scene.bounds.valid()) return {};

    const double budget = kEnclosureMaxTests / (double(triangles.size()) * kEnclosurePoints);
    const int rays = std::clamp(int(budget), 16, kEnclosureRaysPerPoint);
    const glm::vec3 centre = scene.bounds.center(), quarter = 0.25f * scene.bounds.extent();
    const std::array<glm::vec3, kEnclosurePoints> points = {
        centre,
        centre + glm::vec3(quarter.x, 0, 0), centre - glm::vec3(quarter.x, 0, 0),
        centre + glm::vec3(0, quarter.y, 0), centre - glm::vec3(0, quarter.y, 0),
        centre + glm::vec3(0, 0, quarter.z), centre - glm::vec3(0, 0, quarter.z)};
    int hitCount = 0;
    double distanceSum = 0.0;
    for (glm::vec3 origin : points) {
        for (int r = 0; r < rays; ++r) {
            // Fibonacci sphere: z uniform in (-1, 1), golden-angle longitude.
            float z = 1.0f - 2.0f * (float(r) + 0.5f) / float(rays);
            float radius = std::sqrt(std::max(0.0f, 1.0f - z * z));
            float phi = float(std::numbers::pi) * (3.0f - std::sqrt(5.0f)) * float(r);
            glm::vec3 direction(radius * std::cos(phi), radius * std::sin(phi), z);
            float nearest = -1.0f;
            for (const Triangle& t : triangles) {
                float d = hitDistance(t, origin, direction);
                if (d > 0.0f && (nearest < 0.0f || d < nearest)) nearest = d;
            }
            if (nearest > 0.0f) {
                ++hitCount;
                distanceSum += nearest;
            }
        }
    }
    SceneRays result;
    result.enclosure = float(hitCount) / float(rays * kEnclosurePoints);
    result.meanFreePath = hitCount > 0 ? float(distanceSum / hitCount) : 0.0f;
    return result;
}

float sceneEnclosure(const Scene& scene) { return sceneRays(scene).enclosure; }

}  // namespace lpv
