// Specular image-based lighting on the CPU (lpv/specular_environment.h) against closed forms and
// independent quadrature: the prefiltered chain keeps a constant map constant, copies a map of
// its base size into the mirror level and scales a linear map by the GGX lobe's mean cosine
// (a 1-D integral); the specular albedo is 1 for a mirror, matches a brute-force hemisphere
// integral of the GGX BRDF, and falls with roughness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "lpv/sh_environment.h"
#include "lpv/specular_environment.h"
#include "test_support.h"

namespace {

constexpr double kPi = std::numbers::pi;

lpv::FloatRgbImage mapOf(uint32_t width, const std::function<glm::vec3(glm::vec3)>& radiance) {
    lpv::FloatRgbImage map{width, width / 2, {}};
    for (uint32_t y = 0; y < map.height; ++y)
        for (uint32_t x = 0; x < map.width; ++x) {
            glm::vec3 d = lpv::directionFromLatLong({(x + 0.5f) / map.width, (y + 0.5f) / map.height});
            glm::vec3 c = radiance(d);
            map.rgb.insert(map.rgb.end(), {c.r, c.g, c.b});
        }
    return map;
}

double ggxD(double cosHalf, double alpha) {
    double a2 = alpha * alpha, d = cosHalf * cosHalf * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

double smithG1(double c, double alpha) {
    double a2 = alpha * alpha;
    return 2.0 * c / (c + std::sqrt(a2 + (1.0 - a2) * c * c));
}

// The prefilter's weight for a half-vector at theta_h around r (n = v = r): GGX density of the
// half-vector times n.l with n.l = cos(2 theta_h). A linear map L = 1 + w.y comes out as
// 1 + c r.y with c the weighted mean of l.r = n.l.
double lobeMeanCosine(double alpha) {
    double weighted = 0.0, total = 0.0;
    const int steps = 200000;
    for (int i = 0; i < steps; ++i) {
        double theta = (i + 0.5) * (kPi / 4.0) / steps;  // n.l > 0 needs theta_h < 45 degrees
        double cosLight = std::cos(2.0 * theta);
        double density = ggxD(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta);
        weighted += density * cosLight * cosLight;
        total += density * cosLight;
    }
    return weighted / total;
}

TEST(SpecularEnvironment, AConstantMapStaysConstantAtEveryLevel) {
    lpv::PrefilteredEnvironment env = lpv::prefilterEnvironment(mapOf(64, [](glm::vec3) { return glm::vec3(0.5f, 1.0f, 2.0f); }));
    ASSERT_EQ(env.levels.size(), 6u);
    for (size_t k = 0; k < env.levels.size(); ++k) {
        EXPECT_EQ(env.levels[k].size(), size_t(env.width >> k) * (env.height >> k));
        for (const glm::vec3& texel : env.levels[k]) {
            EXPECT_NEAR(texel.r, 0.5f, 1e-5f);
            EXPECT_NEAR(texel.g, 1.0f, 1e-5f);
            ASSERT_NEAR(texel.b, 2.0f, 1e-5f) << "level " << k;
        }
    }
}

TEST(SpecularEnvironment, TheMirrorLevelIsTheMapItselfAtTheBaseSize) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> value(0.0f, 4.0f);
    lpv::FloatRgbImage map{128, 64, {}};
    for (int i = 0; i < 128 * 64 * 3; ++i) map.rgb.push_back(value(rng));
    lpv::PrefilteredEnvironment env = lpv::prefilterEnvironment(map, {.levels = 2, .samples = 16});
    ASSERT_EQ(env.width, 128u);
    for (size_t i = 0; i < env.levels[0].size(); ++i) ASSERT_EQ(env.levels[0][i], glm::vec3(map.rgb[3 * i], map.rgb[3 * i + 1], map.rgb[3 * i + 2]));
    // A small map is resampled up to the smallest base, a large one filtered down to the largest.
    EXPECT_EQ(lpv::prefilterEnvironment(mapOf(8, [](glm::vec3) { return glm::vec3(1.0f); }), {.levels = 1}).width, 64u);
    EXPECT_EQ(lpv::prefilterEnvironment(mapOf(1024, [](glm::vec3) { return glm::vec3(1.0f); }), {.levels = 1}).width, 512u);
}

TEST(SpecularEnvironment, ALinearMapIsScaledByTheLobesMeanCosine) {
    lpv::PrefilteredEnvironment env = lpv::prefilterEnvironment(mapOf(256, [](glm::vec3 d) { return glm::vec3(1.0f + d.y); }));
    double previous = 1.0;
    for (uint32_t k = 1; k < env.levels.size(); ++k) {
        double roughness = double(k) / double(env.levels.size() - 1);
        double c = lobeMeanCosine(roughness * roughness);
        EXPECT_LT(c, previous);
        previous = c;
        uint32_t w = env.width >> k, h = env.height >> k;
        double worst = 0.0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; x += 3) {
                glm::vec3 r = lpv::directionFromLatLong({(x + 0.5f) / w, (y + 0.5f) / h});
                double e = std::abs(double(env.levels[k][size_t(y) * w + x].g) - (1.0 + c * r.y));
                worst = std::max(worst, e);
            }
        std::printf("roughness %.1f: lobe mean cosine %.4f, largest error %.5f\n", roughness, c, worst);
        EXPECT_LT(worst, 0.01) << "roughness " << roughness << ", lobe mean cosine " << c;
    }
}

TEST(SpecularEnvironment, TrilinearReadsBlendNeighbouringRoughnessLevels) {
    lpv::PrefilteredEnvironment env = lpv::prefilterEnvironment(mapOf(64, [](glm::vec3 d) { return glm::vec3(1.0f + d.y); }));
    glm::vec3 up(0.0f, 1.0f, 0.0f);
    glm::vec3 a = lpv::sampleLevel(env, 2, up), b = lpv::sampleLevel(env, 3, up);
    EXPECT_NEAR(lpv::samplePrefiltered(env, up, 0.4f).g, a.g, 1e-5f);
    EXPECT_NEAR(lpv::samplePrefiltered(env, up, 0.5f).g, 0.5f * (a.g + b.g), 1e-5f);
}

TEST(SpecularEnvironment, AMirrorReflectsEverythingAtEveryAngle) {
    for (float cosView : {0.05f, 0.3f, 0.7f, 1.0f}) EXPECT_NEAR(lpv::ggxSpecularAlbedo(cosView, 0.0f), 1.0f, 1e-5f);
}

TEST(SpecularEnvironment, SpecularAlbedoMatchesAHemisphereIntegralOfTheBrdf) {
    for (float roughness : {0.3f, 0.6f, 1.0f})
        for (float cosView : {0.2f, 0.5f, 0.9f}) {
            double alpha = double(roughness) * roughness;
            glm::dvec3 v(std::sqrt(1.0 - double(cosView) * cosView), 0.0, cosView);
            double expected = lpv::test::integrateSphere(
                [&](glm::vec3 lf) {
                    glm::dvec3 l(lf);
                    if (l.z <= 0.0) return 0.0;
                    glm::dvec3 h = glm::normalize(l + v);
                    return ggxD(h.z, alpha) * smithG1(l.z, alpha) * smithG1(v.z, alpha) / (4.0 * v.z);
                },
                2000, 800);
            EXPECT_NEAR(lpv::ggxSpecularAlbedo(cosView, roughness, 4096), expected, 0.01 * expected)
                << "roughness " << roughness << ", n.v " << cosView;
        }
}

TEST(SpecularEnvironment, RougherSurfacesLoseMoreToMasking) {
    float previous = 1.0f;
    for (float roughness : {0.2f, 0.4f, 0.6f, 0.8f, 1.0f}) {
        float albedo = lpv::ggxSpecularAlbedo(0.5f, roughness);
        EXPECT_LT(albedo, previous);
        EXPECT_GT(albedo, 0.35f);
        previous = albedo;
    }
}

TEST(SpecularEnvironment, TheTableHoldsTheAlbedoAtItsNodesAndInterpolatesBetween) {
    const uint32_t n = 8;
    std::vector<float> table = lpv::specularAlbedoTable(n);
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            float cosView = (i + 0.5f) / n, roughness = float(j) / (n - 1);
            EXPECT_FLOAT_EQ(lpv::specularAlbedoLookup(table, n, cosView, roughness), lpv::ggxSpecularAlbedo(cosView, roughness));
        }
    float between = lpv::specularAlbedoLookup(table, n, 2.0f / n, 0.5f / (n - 1));
    float corners = 0.25f * (table[1] + table[2] + table[n + 1] + table[n + 2]);
    EXPECT_NEAR(between, corners, 1e-6f);
}

}  // namespace
