// Calibration oracles of the LPV transport on the CPU reference (docs/LPV_CALIBRATION.md): the
// directional kernel's uniform-field gains, a lit plane alone lighting itself, two parallel squares
// against their exact VPL-to-point transport. Every test prints what it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lpv/lpv_reference.h"
#include "lpv_constants.h"
#include "sh.h"
#include "test_support.h"

namespace {

using lpv::test::placement;
constexpr double kPi = std::numbers::pi;
constexpr int kClassic = gpu::LPV_PROPAGATION_CLASSIC;
constexpr int kDirectional = gpu::LPV_PROPAGATION_DIRECTIONAL;

// Two unit vectors spanning the plane with unit normal n.
void tangents(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    t = glm::normalize(glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    b = glm::cross(n, t);
}

struct PlaneCase {
    glm::vec3 centre;  // a point of the plane, in cells (unit cells, grid origin 0)
    glm::vec3 normal;
};

// A lit diffuse plane (albedo 1, direct irradiance 1, so its exitance is 1) alone in an N^3 grid:
// VPLs and surfels 4 per cell edge over the whole grid. Returns the mean indirect irradiance the LPV
// gives back to the plane's central 4 x 4 cells, looked up half a cell along the normal and clamped
// at zero like the resolve: the fraction of its own direct light the plane receives from itself.
double planeSelfIllumination(const PlaneCase& plane, int steps, int kernel, bool bounces, int size = 16) {
    lpv::GridPlacement p = placement(size);
    lpv::ShGrid injected(p);
    lpv::GeometryGrid geometry(p);
    glm::vec3 n = glm::normalize(plane.normal), t, b;
    tangents(n, t, b);
    const float spacing = 0.25f;
    const int half = int(2.0f * size / spacing);
    for (int i = -half; i < half; ++i) {
        for (int j = -half; j < half; ++j) {
            glm::vec3 x = plane.centre + t * ((i + 0.5f) * spacing) + b * ((j + 0.5f) * spacing);
            if (glm::any(glm::lessThan(x, glm::vec3(0.0f))) || glm::any(glm::greaterThanEqual(x, glm::vec3(float(size)))))
                continue;
            float area = spacing * spacing;
            lpv::injectVpl(injected, {x, n, glm::vec3(area)});
            lpv::injectSurfel(geometry, {x, n, area});
        }
    }
    lpv::clampBlocking(geometry);
    lpv::setReflectanceFromAlbedo(geometry, std::vector<glm::vec3>(size_t(p.cellCount()), glm::vec3(1.0f)));
    lpv::ShGrid accumulated = lpv::propagate(injected, &geometry, steps, 2, bounces, kernel);
    double sum = 0.0;
    int count = 0;
    for (float u = -2.0f; u < 2.0f; u += 0.25f) {
        for (float v = -2.0f; v < 2.0f; v += 0.25f) {
            glm::vec3 x = plane.centre + t * u + b * v;
            sum += std::max(0.0f, lpv::irradianceAt(accumulated, x + 0.5f * n, n).x);
            ++count;
        }
    }
    return sum / count;
}

const PlaneCase kPlanes[] = {
    {{8.0f, 6.0f, 8.0f}, {0, 1, 0}},     // on a cell boundary
    {{8.0f, 6.25f, 8.0f}, {0, 1, 0}},    // quarter cell
    {{8.0f, 6.5f, 8.0f}, {0, 1, 0}},     // mid cell
    {{8.0f, 6.8f, 8.0f}, {0, 1, 0}},
    {{6.3f, 8.0f, 8.0f}, {1, 0, 0}},     // another axis
    {{8.0f, 8.0f, 8.0f}, {0.3f, 1.0f, 0.2f}},  // tilted
    {{8.2f, 8.6f, 8.1f}, {1.0f, 1.0f, 0.5f}},  // 45 degrees off two axes
};

std::string describe(const PlaneCase& plane) {
    char text[128];
    std::snprintf(text, sizeof text, "plane through (%.2f, %.2f, %.2f) normal (%.2f, %.2f, %.2f)", plane.centre.x,
                  plane.centre.y, plane.centre.z, plane.normal.x, plane.normal.y, plane.normal.z);
    return text;
}

}  // namespace

TEST(LpvCalibration, DirectionalKernelKeepsUniformFields) {
    // Derivation (docs/LPV_CALIBRATION.md): re-emitting face flux as Y(w_f), band 1 gains
    // Y1^2 * sum over the 30 faces of omega_f (e . w_f)^2 = (3 / 4 pi) * (4 pi / 3) = 1, the sum
    // being 2 far faces * 0.40067 + 8 side faces * 0.42343 * (0.8 + 0.2) = 4 pi / 3 exactly.
    double sum = 2.0 * gpu::LPV_FAR_FACE_SOLID_ANGLE + 8.0 * gpu::LPV_SIDE_FACE_SOLID_ANGLE;
    EXPECT_NEAR(sum, 4.0 * kPi / 3.0, 1e-6);
    for (glm::vec4 field : {glm::vec4(1.0f, 0.3f, -0.2f, 0.1f), glm::vec4(0.2f, -0.9f, 0.5f, 0.7f)}) {
        lpv::ShGrid grid(placement(6));
        for (int c = 0; c < 3; ++c)
            for (glm::vec4& cell : grid.channels[c]) cell = field * float(c + 1);
        lpv::ShGrid out = lpv::propagateStep(grid, nullptr, false, kDirectional).output;
        for (int z = 1; z < 5; ++z)
            for (int y = 1; y < 5; ++y)
                for (int x = 1; x < 5; ++x)
                    for (int c = 0; c < 3; ++c)
                        for (int i = 0; i < 4; ++i)
                            EXPECT_NEAR(out.at(c, {x, y, z})[i] / grid.at(c, {x, y, z})[i], 1.0, 1e-5);
    }
}

// A lit plane alone must not light itself: the path tracer gives 0 (a plane does not see itself).
// Measured (docs/LPV_CALIBRATION.md): classic 7-56 %, growing with the steps; directional 0 except
// a plane exactly on a cell boundary (1.3 % after 4 steps, 0.4 % after 8, 0 after 16).
TEST(LpvCalibration, LitPlaneDoesNotLightItself) {
    double worstDirectional = 0.0, leastClassic = 1.0;
    for (const PlaneCase& plane : kPlanes) {
        for (int steps : {4, 8, 16}) {
            double directional = planeSelfIllumination(plane, steps, kDirectional, false);
            double classic = planeSelfIllumination(plane, steps, kClassic, false);
            worstDirectional = std::max(worstDirectional, directional);
            if (steps == 8) leastClassic = std::min(leastClassic, classic);
            EXPECT_LT(directional, 0.015) << describe(plane) << ", " << steps << " steps: " << directional;
            if (steps >= 8) {
                EXPECT_LT(directional, 0.005) << describe(plane) << ", " << steps << " steps: " << directional;
            }
        }
    }
    std::printf("lit plane, own light returned: directional at most %.4f; classic at 8 steps at least %.4f\n",
                worstDirectional, leastClassic);
    // The oracle sees the classic kernel's self-illumination: it is not a test that cannot fail.
    EXPECT_GT(leastClassic, 0.10);
}

// With multiple bounces the plane's own light that the fuzzy (isotropic, 2-band) geometry volume
// blocks beside it is re-emitted and partly comes back. Measured: classic 60-150 % after 8-30
// steps (issue report: 77 % in a frame), directional at most 11 % (plane on a cell boundary, 8
// steps) and 0-6 % at the other offsets. The 1 % target is not met: docs/LPV_CALIBRATION.md says why.
TEST(LpvCalibration, LitPlaneWithBouncesMeasured) {
    double worst = 0.0;
    for (const PlaneCase& plane : kPlanes) {
        for (int steps : {4, 8, 16}) {
            double value = planeSelfIllumination(plane, steps, kDirectional, true);
            worst = std::max(worst, value);
            EXPECT_LT(value, 0.12) << describe(plane) << ", " << steps << " steps: " << value;
        }
    }
    std::printf("lit plane with bounces, own light returned: at most %.4f\n", worst);
}

namespace {

// Two parallel squares of side L cells, the lower one lit (exitance 1, VPLs 4 per cell edge), the
// upper one a receiver d cells above it, no occlusion. Returns the LPV's mean irradiance over the
// receiver (looked up half a cell below it, facing down) over the exact VPL-to-point transport
// sum Phi / pi cos cos / r^2 of the same VPLs at the same points.
double parallelSquaresRatio(float side, float distance, int steps, int kernel) {
    const int size = 24;
    lpv::GridPlacement p = placement(size);
    lpv::ShGrid injected(p);
    const float spacing = 0.25f, y0 = 0.5f * size - 0.5f * distance;
    const int count = int(side / spacing);
    std::vector<lpv::Vpl> vpls;
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j) {
            glm::vec3 x(0.5f * size - 0.5f * side + (i + 0.5f) * spacing, y0, 0.5f * size - 0.5f * side + (j + 0.5f) * spacing);
            vpls.push_back({x, {0, 1, 0}, glm::vec3(spacing * spacing)});
            lpv::injectVpl(injected, vpls.back());
        }
    lpv::ShGrid accumulated = lpv::propagate(injected, nullptr, steps, 2, false, kernel);
    double lpvSum = 0.0, exactSum = 0.0;
    for (int i = 0; i < count; i += 2)
        for (int j = 0; j < count; j += 2) {
            glm::vec3 r(vpls[size_t(i * count + j)].position.x, y0 + distance, vpls[size_t(i * count + j)].position.z);
            lpvSum += std::max(0.0f, lpv::irradianceAt(accumulated, r - glm::vec3(0, 0.5f, 0), {0, -1, 0}).x);
            for (const lpv::Vpl& vpl : vpls) {
                glm::dvec3 v = glm::dvec3(r - vpl.position);
                double d2 = glm::dot(v, v), cosine = v.y / std::sqrt(d2);
                exactSum += vpl.flux.x / kPi * cosine * cosine / d2;
            }
        }
    return lpvSum / exactSum;
}

}  // namespace

// Form-factor oracle: 8 x 8-cell squares at 2, 4 and 8 cells. Measured: classic 1.09, 0.42, 0.03
// (light spreads like a random walk and does not reach 8 cells in 16 steps); directional 1.15,
// 1.35, 1.85 (it reaches, but 2-band lobes cannot narrow with distance as a real beam does, so the
// far receiver gets too much). The 25 % target holds at 2 cells only; docs/LPV_CALIBRATION.md.
TEST(LpvCalibration, ParallelSquaresAgainstExactTransport) {
    const float distances[] = {2.0f, 4.0f, 8.0f};
    for (float d : distances) {
        int steps = int(d) + 8;
        double directional = parallelSquaresRatio(8.0f, d, steps, kDirectional);
        double classic = parallelSquaresRatio(8.0f, d, steps, kClassic);
        std::printf("squares 8x8 cells, %.0f cells apart, %d steps: LPV / exact directional %.3f classic %.3f\n", d, steps,
                    directional, classic);
        EXPECT_GT(directional, 0.9) << d;
        EXPECT_LT(directional, d <= 2.0f ? 1.25 : 2.0) << d;
    }
    // The classic kernel's range limit, the other side of the same oracle.
    EXPECT_LT(parallelSquaresRatio(8.0f, 8.0f, 16, kClassic), 0.1);
}
