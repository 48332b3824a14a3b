// Scenes of the CPU calibration oracles shared by the LPV and the radiance hints
// (test_lpv_calibration.cpp, test_radiance_hints.cpp): lit planes at several orientations and
// sub-cell offsets, and a closed box with its exact first-bounce transport. Units are cells (a
// unit-cell grid with its origin at 0, test_support.h's placement()).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lpv::test {

// Two unit vectors spanning the plane with unit normal n.
inline void tangents(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    t = glm::normalize(glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    b = glm::cross(n, t);
}

struct PlaneCase {
    glm::vec3 centre;  // a point of the plane, in cells (unit cells, grid origin 0)
    glm::vec3 normal;
};

struct LitSurfel {
    glm::vec3 position, normal;
    float area;
    glm::vec3 exitance;  // W/m^2 per channel (0: it only blocks)
};

inline const PlaneCase kPlanes[] = {
    {{8.0f, 6.0f, 8.0f}, {0, 1, 0}},     // on a cell boundary
    {{8.0f, 6.25f, 8.0f}, {0, 1, 0}},    // quarter cell
    {{8.0f, 6.5f, 8.0f}, {0, 1, 0}},     // mid cell
    {{8.0f, 6.8f, 8.0f}, {0, 1, 0}},
    {{6.3f, 8.0f, 8.0f}, {1, 0, 0}},     // another axis
    {{8.0f, 8.0f, 8.0f}, {0.3f, 1.0f, 0.2f}},  // tilted
    {{8.2f, 8.6f, 8.1f}, {1.0f, 1.0f, 0.5f}},  // 45 degrees off two axes
};

inline std::string describe(const PlaneCase& plane) {
    char text[128];
    std::snprintf(text, sizeof text, "plane through (%.2f, %.2f, %.2f) normal (%.2f, %.2f, %.2f)", plane.centre.x,
                  plane.centre.y, plane.centre.z, plane.normal.x, plane.normal.y, plane.normal.z);
    return text;
}

// The closed box of the closed-box oracles: 14 cells wide in a 16^3 grid, walls of surfels 4 per
// cell edge facing inwards, lit in a disk on the floor (white, exitance 1) and a disk on the -x
// wall (red only). spacing: the surfels' edge.
inline std::vector<LitSurfel> closedBoxSurfels(float spacing) {
    std::vector<LitSurfel> surfels;
    const float lo = 1.0f, hi = 15.0f;
    auto wall = [&](int axis, float at, float sign) {
        for (float u = lo + 0.5f * spacing; u < hi; u += spacing)
            for (float v = lo + 0.5f * spacing; v < hi; v += spacing) {
                glm::vec3 x(0.0f), n(0.0f);
                x[axis] = at;
                x[(axis + 1) % 3] = u;
                x[(axis + 2) % 3] = v;
                n[axis] = sign;
                glm::vec3 exitance(0.0f);
                if (axis == 1 && sign > 0 && glm::length(glm::vec2(x.x - 8.0f, x.z - 8.0f)) < 4.0f) exitance = glm::vec3(1.0f);
                if (axis == 0 && sign > 0 && glm::length(glm::vec2(x.y - 8.0f, x.z - 8.0f)) < 3.0f) exitance = {1.0f, 0.0f, 0.0f};
                surfels.push_back({x, n, spacing * spacing, exitance});
            }
    };
    for (int axis = 0; axis < 3; ++axis) {
        wall(axis, lo, 1.0f);
        wall(axis, hi, -1.0f);
    }
    return surfels;
}

struct BoxReceiver {
    const char* name;
    glm::vec3 position, normal;
};

inline const BoxReceiver kBoxReceivers[] = {{"floor centre", {8, 1, 8}, {0, 1, 0}},   {"floor near red", {2, 1, 8}, {0, 1, 0}},
                                     {"red wall centre", {1, 8, 8}, {1, 0, 0}}, {"red wall low", {1, 3, 8}, {1, 0, 0}},
                                     {"green wall", {15, 8, 8}, {-1, 0, 0}},    {"ceiling", {8, 15, 8}, {0, -1, 0}},
                                     {"back wall", {8, 8, 1}, {0, 0, 1}},       {"back wall low", {8, 3, 1}, {0, 0, 1}}};

// Irradiance at a receiver from diffuse surfels of radiosity `radiosity` each (point to surfel,
// the box is convex: no visibility).
inline glm::dvec3 irradianceFromSurfels(glm::vec3 position, glm::vec3 normal, const std::vector<LitSurfel>& surfels,
                                 const std::vector<glm::dvec3>& radiosity) {
    glm::dvec3 e(0.0);
    for (size_t j = 0; j < surfels.size(); ++j) {
        glm::dvec3 d = glm::dvec3(position - surfels[j].position);
        double d2 = glm::dot(d, d);
        if (radiosity[j] == glm::dvec3(0.0) || d2 < 1e-9) continue;
        double cosines = std::max(glm::dot(glm::dvec3(surfels[j].normal), d), 0.0) *
                         std::max(-glm::dot(glm::dvec3(normal), d), 0.0);
        e += radiosity[j] * double(surfels[j].area) * cosines / (std::numbers::pi * d2 * d2);
    }
    return e;
}

inline glm::dvec3 exactFirstBounce(const BoxReceiver& r, const std::vector<LitSurfel>& surfels) {
    std::vector<glm::dvec3> exitance;
    for (const LitSurfel& s : surfels) exitance.push_back(glm::dvec3(s.exitance));
    return irradianceFromSurfels(r.position, r.normal, surfels, exitance);
}

}  // namespace lpv::test
