// The LPV's scene surfels (src/renderer/lpv_scene_surfels.h): the scene's triangles sampled into
// geometry-volume surfels with the right total area, on the triangles, with the material's
// diffuse albedo and texture, without alpha-masked cut-outs, within the budget, and the same on
// every run. CPU only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "renderer/lpv_scene_surfels.h"

namespace lpv {
namespace {

// A square of side `side` in the y = 0 plane from (0, 0, 0), split into cells x cells quads
// (2 triangles each), UVs 0..1 across it, one material.
Scene squareScene(float side, int cells, const Material& material) {
    Scene scene;
    const float step = side / float(cells);
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            gpu::Vertex v{};
            v.position = glm::vec3(float(i) * step, 0.0f, float(j) * step);
            v.normal = glm::vec3(0.0f, 1.0f, 0.0f);
            v.u = float(i) / float(cells);
            v.v = float(j) / float(cells);
            scene.vertices.push_back(v);
        }
    }
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            uint32_t a = uint32_t(j * (cells + 1) + i), b = a + 1, c = a + uint32_t(cells + 1), d = c + 1;
            for (uint32_t index : {a, c, b, b, c, d}) scene.indices.push_back(index);
        }
    }
    scene.draws.push_back(Draw{.firstIndex = 0, .indexCount = uint32_t(scene.indices.size())});
    scene.worldFromObject.push_back(glm::mat4(1.0f));
    scene.materials.push_back(material);
    return scene;
}

Material diffuse(glm::vec3 color) {
    Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    return m;
}

double area(const SceneSurfels& s) {
    double sum = 0.0;
    for (const gpu::LpvSurfel& surfel : s.surfels) sum += surfel.area;
    return sum;
}

}  // namespace

TEST(SceneSurfels, LargeTrianglesAreCoveredWithTheirArea) {
    const Scene scene = squareScene(2.0f, 1, diffuse(glm::vec3(0.5f)));
    const SceneSurfels s = sampleSceneSurfels(scene, 0.1f, 1u << 20);
    std::printf("2 x 2 square, spacing 0.1: %zu surfels, area %.4f of %.4f\n", s.surfels.size(), area(s), s.sceneArea);
    EXPECT_NEAR(s.sceneArea, 4.0, 1e-5);
    EXPECT_NEAR(area(s), 4.0, 0.02);  // 400 surfels of 0.01: one coin per triangle at most
    EXPECT_NEAR(s.sampledArea, area(s), 1e-6);
    EXPECT_FLOAT_EQ(s.spacing, 0.1f);
    for (const gpu::LpvSurfel& surfel : s.surfels) {
        EXPECT_EQ(surfel.source, LPV_SURFEL_FROM_SCENE);
        EXPECT_NEAR(surfel.position.y, 0.0f, 1e-6f);
        EXPECT_GE(surfel.position.x, 0.0f);
        EXPECT_LE(surfel.position.x, 2.0f);
        EXPECT_GE(surfel.position.z, 0.0f);
        EXPECT_LE(surfel.position.z, 2.0f);
        EXPECT_NEAR(std::abs(surfel.normal.y), 1.0f, 1e-6f);
        EXPECT_EQ(surfel.albedo, glm::vec3(0.5f));
    }
    // Spread over the square: every 0.5 x 0.5 quarter-of-a-quarter gets its share (25 each).
    int bins[16] = {};
    for (const gpu::LpvSurfel& surfel : s.surfels)
        ++bins[std::min(int(surfel.position.x / 0.5f), 3) + 4 * std::min(int(surfel.position.z / 0.5f), 3)];
    for (int count : bins) EXPECT_NEAR(count, 25, 6);
}

TEST(SceneSurfels, SmallTrianglesKeepTheirAreaOnAverage) {
    // 20000 triangles of 5e-5 each, surfels of 0.01: one triangle in 200 gets one.
    const Scene scene = squareScene(1.0f, 100, diffuse(glm::vec3(0.5f)));
    const SceneSurfels s = sampleSceneSurfels(scene, 0.1f, 1u << 20);
    std::printf("100 x 100 quads of 1 cm, spacing 0.1: %zu surfels, area %.4f of %.4f\n", s.surfels.size(), area(s), s.sceneArea);
    EXPECT_NEAR(s.sceneArea, 1.0, 1e-4);
    EXPECT_GE(s.surfels.size(), 99u);  // systematic rounding: the expected 100 to within one
    EXPECT_LE(s.surfels.size(), 101u);
    // The triangles are stored row by row (z), 200 per row: one surfel per row, so each tenth of
    // the square along z holds its tenth to within one; within a row the jitter places it at
    // random along x (binomial, 10 +- 3), not at the same x in every row.
    int rows[10] = {}, columns[10] = {};
    for (const gpu::LpvSurfel& surfel : s.surfels) {
        ++rows[std::min(int(surfel.position.z * 10.0f), 9)];
        ++columns[std::min(int(surfel.position.x * 10.0f), 9)];
    }
    for (int count : rows) EXPECT_NEAR(count, 10, 1);
    for (int count : columns) EXPECT_NEAR(count, 10, 9);
}

TEST(SceneSurfels, TheBudgetWidensTheSpacing) {
    const Scene scene = squareScene(10.0f, 8, diffuse(glm::vec3(0.5f)));
    const SceneSurfels s = sampleSceneSurfels(scene, 0.05f, 1024);  // would be 40000
    std::printf("10 x 10 square, spacing 0.05, budget 1024: %zu surfels, spacing %.4f\n", s.surfels.size(), s.spacing);
    EXPECT_LE(s.surfels.size(), 1024u);
    EXPECT_GT(s.surfels.size(), 950u);
    EXPECT_GT(s.spacing, 0.3f);
    EXPECT_NEAR(area(s), 100.0, 3.0);
    EXPECT_EQ(sceneSurfelCountBound(scene, 0.05f, 1024), s.surfels.size());
}

TEST(SceneSurfels, AlbedoFollowsTheMaterialMappingAndTexture) {
    // The glTF default material (metallic 1, roughness 1) is a diffuse surface of its base colour.
    Material metal;
    metal.baseColorFactor = glm::vec4(0.8f, 0.6f, 0.4f, 1.0f);
    const SceneSurfels rough = sampleSceneSurfels(squareScene(1.0f, 1, metal), 0.25f, 1u << 20);
    ASSERT_FALSE(rough.surfels.empty());
    EXPECT_NEAR(rough.surfels[0].albedo.r, 0.8f, 1e-6f);
    EXPECT_NEAR(rough.surfels[0].albedo.b, 0.4f, 1e-6f);
    // A polished metal has no diffuse albedo.
    metal.roughness = 0.2f;
    const SceneSurfels polished = sampleSceneSurfels(squareScene(1.0f, 1, metal), 0.25f, 1u << 20);
    ASSERT_FALSE(polished.surfels.empty());
    EXPECT_EQ(polished.surfels[0].albedo, glm::vec3(0.0f));

    // A 2 x 1 sRGB texture: left half 255 (linear 1), right half 188 (linear 0.5), times the factor.
    Scene textured = squareScene(1.0f, 1, diffuse(glm::vec3(0.5f)));
    Texture t;
    t.width = 2;
    t.height = 1;
    t.srgb = true;
    t.rgba = {255, 255, 255, 255, 188, 188, 188, 255};
    textured.textures.push_back(t);
    textured.materials[0].baseColorTexture = 0;
    const SceneSurfels s = sampleSceneSurfels(textured, 0.1f, 1u << 20);
    int left = 0, right = 0;
    for (const gpu::LpvSurfel& surfel : s.surfels) {
        const float expected = surfel.position.x < 0.5f ? 0.5f : 0.5f * 0.50289f;
        EXPECT_NEAR(surfel.albedo.g, expected, 1e-4f) << surfel.position.x;
        (surfel.position.x < 0.5f ? left : right) += 1;
    }
    EXPECT_GT(left, 30);
    EXPECT_GT(right, 30);
}

TEST(SceneSurfels, AlphaMaskedCutOutsGiveNoSurfels) {
    Scene scene = squareScene(1.0f, 4, diffuse(glm::vec3(0.5f)));
    Texture t;
    t.width = 2;
    t.height = 1;
    t.rgba = {255, 255, 255, 255, 255, 255, 255, 0};  // right half transparent
    scene.textures.push_back(t);
    scene.materials[0].baseColorTexture = 0;
    scene.materials[0].alphaMode = AlphaMode::Mask;
    const SceneSurfels s = sampleSceneSurfels(scene, 0.05f, 1u << 20);
    std::printf("half-masked square: %zu surfels, area %.4f of %.4f\n", s.surfels.size(), s.sampledArea, s.sceneArea);
    EXPECT_NEAR(s.sampledArea, 0.5, 0.03);
    for (const gpu::LpvSurfel& surfel : s.surfels) EXPECT_LT(surfel.position.x, 0.5f);
    // The memory plan's count is the one before masking.
    EXPECT_GT(sceneSurfelCountBound(scene, 0.05f, 1u << 20), s.surfels.size() + 150);
}

TEST(SceneSurfels, SameSceneSameSurfels) {
    const Scene scene = squareScene(3.0f, 7, diffuse(glm::vec3(0.3f)));
    const SceneSurfels a = sampleSceneSurfels(scene, 0.07f, 1u << 20), b = sampleSceneSurfels(scene, 0.07f, 1u << 20);
    ASSERT_EQ(a.surfels.size(), b.surfels.size());
    EXPECT_EQ(std::memcmp(a.surfels.data(), b.surfels.data(), a.surfels.size() * sizeof(gpu::LpvSurfel)), 0);
}

TEST(SceneSurfels, PointsLinesAndEmptyScenesGiveNone) {
    Scene scene = squareScene(1.0f, 2, diffuse(glm::vec3(0.5f)));
    scene.draws[0].topology = Topology::Lines;
    EXPECT_TRUE(sampleSceneSurfels(scene, 0.1f, 1u << 20).surfels.empty());
    EXPECT_TRUE(sampleSceneSurfels(Scene{}, 0.1f, 1u << 20).surfels.empty());
    EXPECT_EQ(sceneSurfelCountBound(Scene{}, 0.1f, 1u << 20), 0u);
}

}  // namespace lpv
