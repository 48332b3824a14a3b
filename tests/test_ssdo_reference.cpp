// The SSDO CPU reference (src/ssdo/ssdo_reference.h) and the shared sample sequence
// (shaders/shared/ssdo.h) on synthetic buffers (tests/ssdo_synthetic.h), against analytic values:
// - flat plane: V = 1, bent normal = normal, no bounce, SSDO ambient = pi L within the
//   stratification error of cos(theta);
// - 90-degree inside corner: visibility and bent direction of a floor point at distance a from
//   the wall against the continuous integral of the sample distribution (derivation below);
// - cone-limited SH irradiance (sh.h shConeIrradiance*) against numerical integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>
#include <numbers>
#include <random>

#include "sh.h"
#include "ssdo.h"
#include "ssdo/ssdo_reference.h"
#include "ssdo_synthetic.h"
#include "test_support.h"

namespace {

constexpr double kPi = std::numbers::pi;
using lpv::test::integrateSphere;

gpu::SH9Color constantAmbient(glm::vec3 radiance) {
    gpu::SH9Color sh{};
    sh.c[0] = radiance * float(std::sqrt(4.0 * kPi));  // L * integral of Y00
    return sh;
}

// Analytic corner oracle. Floor y = 0 (normal +Y), wall x = 0, floor point at x = a. A sample
// w (uniform over the upper hemisphere) at distance s r (s uniform in [s0, 1]) is blocked exactly
// when it lies inside the wall, a + s r w.x < 0. For w uniform over a hemisphere, w.x is uniform on
// [-1, 1] (Archimedes), so P(blocked | s) = max(0, 1 - a / (s r)) / 2 and
//     V(a) = 1 - (1 / (1 - s0)) integral_{s0}^{1} max(0, 1 - a / (s r)) / 2 ds;
// V(0) = 1/2. The bent normal is the direction of E[w; unblocked]: it lies in the xy plane by
// symmetry, at 45 degrees between floor normal and wall normal for a = 0 (the mean direction of a
// quarter sphere), tilting towards +Y as a grows. Both integrals are evaluated numerically here
// (midpoint rule over s and the hemisphere), independent of the sample sequence.
struct CornerOracle {
    double visibility;
    glm::dvec2 bentXY;  // unit, in the xy plane
};
CornerOracle cornerOracle(double a, double r) {
    const double s0 = gpu::SSDO_MIN_DISTANCE;
    const int sSteps = 100, tSteps = 100, phiSteps = 200;
    double unblocked = 0.0, total = 0.0;
    glm::dvec2 sum(0.0);
    for (int i = 0; i < sSteps; ++i) {
        double s = s0 + (1.0 - s0) * (i + 0.5) / sSteps;
        for (int j = 0; j < tSteps; ++j) {
            double wy = (j + 0.5) / tSteps;  // cos theta about +Y, uniform: uniform solid angle
            double sinT = std::sqrt(1.0 - wy * wy);
            for (int k = 0; k < phiSteps; ++k) {
                double phi = 2.0 * kPi * (k + 0.5) / phiSteps;
                double wx = sinT * std::cos(phi);
                total += 1.0;
                if (a + s * r * wx >= 0.0) {
                    unblocked += 1.0;
                    sum += glm::dvec2(wx, wy);
                }
            }
        }
    }
    return {unblocked / total, glm::normalize(sum)};
}

double closedFormCornerVisibility(double a, double r) {
    // The same V(a) in closed form: integral of (1 - a/(r s)) over s in [max(s0, a/r), 1].
    const double s0 = gpu::SSDO_MIN_DISTANCE;
    double lo = std::max(s0, a / r);
    if (lo >= 1.0) return 1.0;
    double blocked = 0.5 * ((1.0 - lo) + (a / r) * std::log(lo)) / (1.0 - s0);
    return 1.0 - blocked;
}

// The floor pixels of the image's middle column no farther than 0.7 m from the wall (the corner
// tests' sample: the oracles reach past the 0.5 m radius), in row order, with their distance a.
struct CornerFloorPixel {
    int x, y;
    double a;
};
std::vector<CornerFloorPixel> cornerFloorColumn(const lpv::SsdoBuffers& buffers, const gpu::ViewUniforms& view) {
    std::vector<CornerFloorPixel> pixels;
    const int x = int(buffers.width / 2);
    for (int y = 0; y < int(buffers.height); ++y) {
        const size_t i = buffers.index(x, y);
        if (buffers.depth[i] >= 1.0f || buffers.normal[i].y < 0.5f) continue;  // floor pixels only
        const double a = lpv::reconstructWorldPosition(view, buffers.width, buffers.height, x, y, buffers.depth[i]).x;
        if (a <= 0.7) pixels.push_back({x, y, a});
    }
    return pixels;
}

}  // namespace

// ---- the sample sequence

TEST(SsdoSamples, DirectionsAreUnitHemisphereWithDistancesInRange) {
    for (uint32_t count : {8u, 16u, 31u, 64u}) {
        for (uint32_t p = 0; p < SSDO_PATTERN_COUNT; ++p) {
            for (uint32_t k = 0; k < count; ++k) {
                glm::vec4 s = gpu::ssdoSample(p, k, count);
                EXPECT_NEAR(glm::length(glm::vec3(s)), 1.0f, 1e-6f);
                EXPECT_GE(s.z, 0.0f);
                EXPECT_GE(s.w, gpu::SSDO_MIN_DISTANCE - 1e-6f);
                EXPECT_LE(s.w, 1.0f + 1e-6f);
            }
        }
    }
}

TEST(SsdoSamples, PairsCancelTangentiallyAndPatternsAreUniformInSolidAngle) {
    const uint32_t count = 16, pairs = count / 2;
    double meanZ = 0.0, meanZ2 = 0.0;
    for (uint32_t p = 0; p < SSDO_PATTERN_COUNT; ++p) {
        glm::dvec3 sum(0.0);
        for (uint32_t k = 0; k < count; ++k) {
            glm::vec4 s = gpu::ssdoSample(p, k, count);
            sum += glm::dvec3(s);
            meanZ += s.z;
            meanZ2 += s.z * s.z;
            if (k < pairs) {
                EXPECT_EQ(gpu::ssdoSample(p, k + pairs, count).z, s.z);  // partner
            }
        }
        // One value of cos(theta) per stratum of width 1 / M: the pattern's mean is 1/2 within 1/(2M).
        EXPECT_NEAR(sum.z / count, 0.5, 0.5 / pairs + 1e-6) << "pattern " << p;
        EXPECT_NEAR(sum.x, 0.0, 1e-5) << "pattern " << p;
        EXPECT_NEAR(sum.y, 0.0, 1e-5) << "pattern " << p;
        // Different patterns are different sets.
        if (p > 0) {
            EXPECT_NE(gpu::ssdoSample(p, 0, count).z, gpu::ssdoSample(0, 0, count).z);
        }
    }
    meanZ /= count * SSDO_PATTERN_COUNT;
    meanZ2 /= count * SSDO_PATTERN_COUNT;
    // Uniform solid angle over the hemisphere: E[cos] = 1/2, E[cos^2] = 1/3. The 16 shifted patterns
    // together are 128 values of cos(theta): measured 0.0047 off for both, asserted within 0.01
    // (a sample set skewed towards the normal or the horizon would be off by more than 0.05).
    EXPECT_NEAR(meanZ, 0.5, 0.01);
    EXPECT_NEAR(meanZ2, 1.0 / 3.0, 0.01);
}

TEST(SsdoSamples, TangentFrameIsOrthonormalAndKeepsTheNormal) {
    std::mt19937 rng(41);
    std::normal_distribution<float> g;
    for (int i = 0; i < 200; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
        if (i == 0) n = glm::vec3(0, 0, -1);
        if (i == 1) n = glm::vec3(0, 1, 0);
        glm::vec3 t = gpu::ssdoTangentToWorld({1, 0, 0}, n);
        glm::vec3 b = gpu::ssdoTangentToWorld({0, 1, 0}, n);
        EXPECT_NEAR(glm::length(gpu::ssdoTangentToWorld({0, 0, 1}, n) - n), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(t, b), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, n), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f);
    }
}

// ---- flat plane

TEST(SsdoReference, FlatPlaneIsUnoccludedWithBentNormalEqualToNormal) {
    const uint32_t w = 96, h = 54;
    lpv::test::SyntheticScene scene = lpv::test::flatPlaneScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    const glm::vec3 ambient(0.4f, 0.6f, 1.0f);
    for (uint32_t count : {8u, 16u, 32u}) {
        lpv::SsdoSettings settings;
        settings.sampleCount = count;
        settings.radius = 0.5f;
        settings.ambient = constantAmbient(ambient);
        std::vector<lpv::SsdoPixel> ssdo = lpv::ssdoReference(buffers, view, settings);
        settings.mode = SSDO_MODE_AO;
        std::vector<lpv::SsdoPixel> ao = lpv::ssdoReference(buffers, view, settings);
        // Per pixel the N/2 stratified cos(theta) values average to 1/2 within 1/(2 M), M = N/2,
        // so the SSDO ambient estimate (2/N) sum L cos = L (2/M) sum_j cos_j is L within 2/M * 1/2.
        const float stratification = 1.0f / float(count / 2);
        int foreground = 0;
        for (size_t i = 0; i < ssdo.size(); ++i) {
            if (buffers.depth[i] >= 1.0f) continue;
            ++foreground;
            EXPECT_EQ(ssdo[i].visibility, 1.0f);
            EXPECT_EQ(ao[i].visibility, 1.0f);
            EXPECT_EQ(ssdo[i].cosAperture, 0.0f);
            EXPECT_LT(glm::length(ssdo[i].bentNormal - glm::vec3(0, 1, 0)), 1e-5f) << "pixel " << i;
            EXPECT_EQ(ssdo[i].bounce, glm::vec3(0.0f));
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(ssdo[i].direct[c], ambient[c], stratification * ambient[c]);
                EXPECT_NEAR(ao[i].direct[c], ambient[c], 1e-4f * ambient[c]);  // E / pi = L exactly (band 0)
            }
        }
        EXPECT_GT(foreground, int(w * h / 2));
    }
}

// ---- 90-degree corner

TEST(SsdoReference, CornerOracleClosedFormAgreesWithIntegral) {
    for (double a : {0.0, 0.05, 0.2, 0.45, 0.6}) {
        EXPECT_NEAR(cornerOracle(a, 0.5).visibility, closedFormCornerVisibility(a, 0.5), 2e-3) << a;
    }
    EXPECT_NEAR(closedFormCornerVisibility(0.0, 0.5), 0.5, 1e-12);
    glm::dvec2 bent0 = cornerOracle(0.0, 0.5).bentXY;
    EXPECT_NEAR(bent0.x, std::sqrt(0.5), 2e-3);
    EXPECT_NEAR(bent0.y, std::sqrt(0.5), 2e-3);
}

TEST(SsdoReference, InsideCornerMatchesAnalyticVisibilityAndBentDirection) {
    // Tolerances: the pattern-averaged estimate uses 16 N = 512 directions (QMC error well below
    // 0.01 in V), plus the pixel-sized band along the corner line where a sample inside the wall
    // projects onto a floor pixel and is missed; at 320x180 that band is about 0.01 m wide.
    // Stated: |V - V(a)| <= 0.025, bent direction within 3 degrees of the oracle (measured at
    // 320x180, N = 32, a from 0.013 to 0.7 m, r = 0.5 m: V at most 0.018 above the oracle, the bent
    // direction at most 1.7 degrees from it; at a = 0.013, V = 0.549 against 0.533 and the bent
    // normal 49.1 degrees from the floor against 47.5).
    const uint32_t w = 320, h = 180;
    const float radius = 0.5f;
    lpv::test::SyntheticScene scene = lpv::test::cornerScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    lpv::SsdoSettings settings;
    settings.sampleCount = 32;
    settings.radius = radius;
    settings.ambient = constantAmbient(glm::vec3(1.0f));

    int checked = 0;
    double smallestA = 1e9;
    for (const auto& [x, y, a] : cornerFloorColumn(buffers, view)) {
        smallestA = std::min(smallestA, a);
        double v = 0.0;
        glm::dvec3 bent(0.0);
        for (uint32_t pattern = 0; pattern < SSDO_PATTERN_COUNT; ++pattern) {
            lpv::SsdoPixel px = lpv::ssdoReferencePixel(buffers, view, settings, x, y, pattern);
            v += px.visibility;
            bent += glm::dvec3(px.bentNormal) * double(px.visibility);
        }
        v /= SSDO_PATTERN_COUNT;
        bent = glm::normalize(bent);
        CornerOracle oracle = cornerOracle(a, radius);
        EXPECT_NEAR(v, oracle.visibility, 0.025) << "a = " << a;
        double angle = std::acos(std::clamp(bent.x * oracle.bentXY.x + bent.y * oracle.bentXY.y, -1.0, 1.0));
        EXPECT_LT(angle * 180.0 / kPi, 3.0) << "a = " << a << " bent " << bent.x << "," << bent.y << "," << bent.z;
        EXPECT_NEAR(bent.z, 0.0, 0.03) << "a = " << a;
        ++checked;
    }
    EXPECT_GT(checked, 10);
    EXPECT_LT(smallestA, 0.02);  // the corner line itself is among the checked pixels
}

TEST(SsdoReference, CornerBouncesWallColourOntoTheFloorAndConeNarrows) {
    const uint32_t w = 160, h = 90;
    lpv::test::SyntheticScene scene = lpv::test::cornerScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    lpv::SsdoSettings settings;
    settings.sampleCount = 16;
    settings.radius = 0.5f;
    settings.ambient = constantAmbient(glm::vec3(1.0f));
    std::vector<lpv::SsdoPixel> ssdo = lpv::ssdoReference(buffers, view, settings);
    settings.bentCone = true;
    std::vector<lpv::SsdoPixel> cone = lpv::ssdoReference(buffers, view, settings);
    settings.bentCone = false;
    settings.mode = SSDO_MODE_AO;
    std::vector<lpv::SsdoPixel> ao = lpv::ssdoReference(buffers, view, settings);

    glm::vec3 floorBounce(0.0f), wallBounce(0.0f);
    int occludedFloor = 0;
    for (size_t i = 0; i < ssdo.size(); ++i) {
        if (buffers.depth[i] >= 1.0f) continue;
        bool floor = buffers.normal[i].y > 0.5f;
        (floor ? floorBounce : wallBounce) += ssdo[i].bounce;
        EXPECT_EQ(ao[i].visibility, ssdo[i].visibility);
        EXPECT_NEAR(ssdo[i].cosAperture, 1.0f - ssdo[i].visibility, 1e-6f);
        // ao mode: E / pi = V * pi L / pi = V for L = 1.
        EXPECT_NEAR(ao[i].direct.x, ao[i].visibility, 1e-4f);
        EXPECT_EQ(ao[i].bounce, glm::vec3(0.0f));
        // Through the cone of a constant sky: E = pi L (1 - c^2), so E / pi = 1 - c^2.
        float c = cone[i].cosAperture;
        EXPECT_NEAR(cone[i].direct.x, 1.0f - c * c, 1e-4f);
        EXPECT_EQ(cone[i].bounce, ssdo[i].bounce);
        if (floor && ssdo[i].visibility < 0.9f) {
            ++occludedFloor;
            EXPECT_GT(ssdo[i].bounce.r, 2.0f * ssdo[i].bounce.g);  // red wall
            EXPECT_NEAR(ssdo[i].gi.r, ssdo[i].direct.r + ssdo[i].bounce.r, 1e-6f);
        }
    }
    EXPECT_GT(occludedFloor, 20);
    EXPECT_GT(floorBounce.r, 3.0f * floorBounce.g);
    EXPECT_NEAR(wallBounce.r, wallBounce.g, 1e-3f * wallBounce.r);  // grey floor onto the wall
    EXPECT_GT(wallBounce.r, 0.0f);
}

// ---- cone-limited SH irradiance (sh.h)

TEST(SsdoCone, ConeIrradianceMatchesIntegrationAndIsPlainIrradianceAt90Degrees) {
    std::mt19937 rng(43);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    gpu::SH9Color radiance;
    for (glm::vec3& c : radiance.c) c = glm::vec3(u(rng), u(rng), u(rng));
    radiance.c[0] += glm::vec3(3.0f);
    glm::vec3 axis = glm::normalize(glm::vec3(0.3f, 0.8f, -0.4f));
    // At 90 degrees: the plain irradiance, to float precision.
    glm::vec3 at90 = gpu::shConeIrradiance3(radiance, axis, 0.0f);
    glm::vec3 plain = gpu::shIrradiance3(radiance, axis);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at90[k], plain[k], 1e-5f * std::abs(plain[k]) + 1e-6f);
    for (double degrees : {15.0, 40.0, 60.0, 75.0}) {
        float c = float(std::cos(degrees * kPi / 180.0));
        glm::vec3 code = gpu::shConeIrradiance3(radiance, axis, c);
        for (int k = 0; k < 3; ++k) {
            double integral = integrateSphere(
                [&](glm::vec3 w) {
                    double t = glm::dot(axis, w);
                    return t >= c ? double(gpu::shEvaluate3(radiance, w)[k]) * t : 0.0;
                },
                2000, 800);
            EXPECT_NEAR(code[k], integral, 2e-3 * std::abs(integral) + 1e-3) << degrees << " deg, channel " << k;
        }
    }
}

TEST(SsdoCone, TwoBandConeLookupsMatchIntegrationAndFaceAgainstTheAxisForIntensity) {
    glm::vec4 sh(1.5f, 0.3f, -0.5f, 0.2f);
    glm::vec3 axis = glm::normalize(glm::vec3(-0.5f, 0.2f, 0.7f));
    const float cellSize = 0.25f;
    EXPECT_NEAR(gpu::shConeIrradiance2(sh, axis, 0.0f), gpu::shIrradiance2(sh, axis), 1e-5f);
    EXPECT_NEAR(gpu::shConeIrradianceFromIntensity2(sh, axis, 0.0f, cellSize),
                gpu::shIrradianceFromIntensity2(sh, axis, cellSize), 1e-4f);
    for (double degrees : {20.0, 50.0, 80.0}) {
        float c = float(std::cos(degrees * kPi / 180.0));
        double radiance = integrateSphere([&](glm::vec3 w) {
            double t = glm::dot(axis, w);
            return t >= c ? double(gpu::shEvaluate2(sh, w)) * t : 0.0;
        });
        double intensity = integrateSphere([&](glm::vec3 w) {
            double t = -glm::dot(axis, w);  // light travelling along w arrives from -w
            return t >= c ? double(gpu::shEvaluate2(sh, w)) * t : 0.0;
        });
        EXPECT_NEAR(gpu::shConeIrradiance2(sh, axis, c), radiance, 2e-3) << degrees;
        EXPECT_NEAR(gpu::shConeIrradianceFromIntensity2(sh, axis, c, cellSize), intensity / (cellSize * cellSize),
                    2e-3 / (cellSize * cellSize))
            << degrees;
    }
}

// ---- HBAO

namespace {

// HBAO's estimate in a 90-degree corner (floor y = 0, wall x = 0, the point at distance a from
// the wall) for vertical slices at uniform azimuth: in a slice at azimuth phi towards the wall,
// the wall stands at horizontal distance d = a / |cos phi|, its point at height z has
// sin h = z / sqrt(d^2 + z^2) and falloff W = 1 - (d^2 + z^2) / R^2 = 1 - d^2 / ((1 - sin^2 h) R^2), so
// the slice's occlusion integral of W d(sin h) from the bias to the horizon at r = R is
// (t_max - t_0) - (d^2 / R^2)(atanh t_max - atanh t_0), t_max = sqrt(1 - d^2 / R^2).
double hbaoCornerOracle(double a, double radius, double sinBias) {
    const int phiSteps = 20000;
    double occlusion = 0.0;
    for (int k = 0; k < phiSteps; ++k) {
        const double phi = 2.0 * kPi * (k + 0.5) / phiSteps;
        if (std::cos(phi) >= 0.0) continue;  // facing away from the wall: an open floor
        const double d = a / -std::cos(phi);
        if (d >= radius) continue;
        if (d <= 0.0) {  // on the corner line: the wall rises to the zenith at no distance
            occlusion += 1.0 - sinBias;
            continue;
        }
        const double tMax = std::sqrt(1.0 - d * d / (radius * radius));
        if (tMax <= sinBias) continue;
        occlusion += (tMax - sinBias) - d * d / (radius * radius) * (std::atanh(tMax) - std::atanh(sinBias));
    }
    return 1.0 - occlusion / phiSteps;
}

}  // namespace

TEST(HbaoReference, FlatPlaneIsUnoccludedForAnySettings) {
    const uint32_t w = 96, h = 54;
    lpv::test::SyntheticScene scene = lpv::test::flatPlaneScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    for (const auto& [directions, steps, bias] : {std::tuple{4u, 4u, 10.0f}, std::tuple{16u, 32u, 0.0f}}) {
        lpv::SsdoSettings settings;
        settings.mode = SSDO_MODE_HBAO;
        settings.hbaoDirections = directions;
        settings.hbaoSteps = steps;
        settings.hbaoAngleBiasDeg = bias;
        settings.ambient = constantAmbient(glm::vec3(1.0f));
        const std::vector<lpv::SsdoPixel> result = lpv::ssdoReference(buffers, view, settings);
        int foreground = 0;
        for (size_t i = 0; i < result.size(); ++i) {
            if (buffers.depth[i] >= 1.0f) continue;
            ++foreground;
            // With a bias the plane is exactly open; without, the float noise of the reconstructed
            // positions (depth precision) raises a few horizons a hair above the plane: V 0.9999.
            if (bias > 0.0f) EXPECT_EQ(result[i].visibility, 1.0f) << "pixel " << i;
            else EXPECT_NEAR(result[i].visibility, 1.0f, 1e-3f) << "pixel " << i;
            EXPECT_NEAR(result[i].direct.x, 1.0f, 1e-3f);  // E / pi = L for a constant sky
        }
        EXPECT_GT(foreground, int(w * h / 2));
    }
}

TEST(HbaoReference, OracleAgreesWithSsaoAtTheCornerLineAndOpensWithDistance) {
    // On the corner line the wall hides half the hemisphere's solid angle (the falloff vanishes
    // as the wall comes to no distance): 0.5, as SSAO's oracle; past the radius nothing is hidden.
    EXPECT_NEAR(hbaoCornerOracle(0.0, 0.5, 0.0), 0.5, 1e-9);
    EXPECT_NEAR(hbaoCornerOracle(1e-4, 0.5, 0.0), 0.5, 1e-3);
    EXPECT_NEAR(hbaoCornerOracle(0.5, 0.5, 0.0), 1.0, 1e-9);
    double previous = 0.0;
    for (double a = 0.0; a < 0.5; a += 0.05) {  // opens monotonically
        const double v = hbaoCornerOracle(a, 0.5, 0.0);
        EXPECT_GE(v, previous);
        previous = v;
    }
}

// The oracle takes vertical slices about the floor's normal; HBAO's slices contain the view ray,
// and with this camera (2.5 m up and out, looking down at the corner) they cut the wall
// obliquely and find lower horizons: HBAO is never more occluded than the oracle, and the gap,
// 0.126 in V on the corner line (0.651 against 0.526), closes smoothly to under 0.01 by a = 0.6 R
// (measured at 320x180, 16 directions, 32 steps, no bias, 16 patterns averaged). A discretisation
// bug (steps, radius in pixels, falloff, bias) would show as noise or as a gap away from the wall.
TEST(HbaoReference, InsideCornerFollowsTheHorizonOracle) {
    const uint32_t w = 320, h = 180;
    const float radius = 0.5f;
    lpv::test::SyntheticScene scene = lpv::test::cornerScene(w, h);
    lpv::SsdoBuffers buffers = lpv::test::rayCast(scene, w, h);
    gpu::ViewUniforms view = lpv::viewUniformsFor(scene.camera, w, h);
    lpv::SsdoSettings settings;
    settings.mode = SSDO_MODE_HBAO;
    settings.radius = radius;
    settings.hbaoDirections = 16;
    settings.hbaoSteps = 32;
    settings.hbaoAngleBiasDeg = 0.0f;
    settings.ambient = constantAmbient(glm::vec3(1.0f));
    int checked = 0;
    double previousGap = 1.0, previousV = 0.0, smallestA = 1.0;
    for (const auto& [x, y, a] : cornerFloorColumn(buffers, view)) {  // from the corner line outwards (a grows with y here)
        double v = 0.0;
        for (uint32_t pattern = 0; pattern < SSDO_PATTERN_COUNT; ++pattern)
            v += lpv::ssdoReferencePixel(buffers, view, settings, x, y, pattern).visibility;
        v /= SSDO_PATTERN_COUNT;
        const double gap = v - hbaoCornerOracle(a, radius, 0.0);
        EXPECT_GT(gap, -0.01) << "a = " << a << ": more occluded than the oracle";
        EXPECT_LT(gap, 0.15) << "a = " << a;
        if (a > 0.3) EXPECT_LT(std::fabs(gap), 0.01) << "a = " << a;
        if (checked > 0) {
            EXPECT_LT(gap, previousGap + 0.005) << "a = " << a << ": the gap must close with distance";
            EXPECT_GT(v, previousV - 1e-3) << "a = " << a << ": V must grow with distance";
        }
        previousGap = gap;
        previousV = v;
        smallestA = std::min(smallestA, a);
        ++checked;
    }
    EXPECT_GT(checked, 10);
    EXPECT_LT(smallestA, 0.02);  // the corner line is among the checked pixels
}
