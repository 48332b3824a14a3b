// The glTF material mapping in the frame (shaders/include/material.glsl, docs/CONVENTIONS.md):
// a fully rough material's specular part is Lambertian, so it is counted as diffuse albedo in
// every pass. The glTF default material (metallic 1, roughness 1) must then render exactly like
// a dielectric of the same base colour and roughness 1, direct and indirect light alike, as the
// path-traced reference renders both (diffuse). Before, it lost its indirect light (diffuse
// albedo 0): it neither bounced light into the LPV nor received any.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "render_test_util.h"

namespace lpv::test {
namespace {

double channelSum(const HostImage& image) {
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    return sum;
}

double maxAbsDifference(const HostImage& a, const HostImage& b) {
    double worst = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::fabs(a.pixels[i] - b.pixels[i])));
    return worst;
}

double maxValue(const HostImage& image) {
    double m = 0.0;
    for (float v : image.pixels) m = std::max(m, double(v));
    return m;
}

// A sunlit floor with an orange wall beside it, seen from above at an angle: the wall bounces
// light onto the floor and the floor onto the wall. Every surface has the given metallic and
// roughness.
RenderedFrame renderFloorAndWall(float metallic, float roughness, const std::string& method) {
    std::filesystem::path dir = scratchDirectory("material_mapping_" + method + "_" + std::to_string(int(metallic * 100)) + "_" +
                                                 std::to_string(int(roughness * 100)));
    TestQuad floor{.corners = {glm::vec3(-3, 0, 3), glm::vec3(3, 0, 3), glm::vec3(3, 0, -3), glm::vec3(-3, 0, -3)},
                   .baseColor = glm::vec3(0.7f), .metallic = metallic, .roughness = roughness};
    TestQuad wall{.corners = {glm::vec3(-3, 0, -1), glm::vec3(3, 0, -1), glm::vec3(3, 3, -1), glm::vec3(-3, 3, -1)},
                  .baseColor = glm::vec3(0.9f, 0.5f, 0.1f), .metallic = metallic, .roughness = roughness};
    TestLight sun{.type = LightType::Directional, .direction = glm::normalize(glm::vec3(0.2f, -1.0f, -0.6f)), .intensity = 3.0f};
    TestCamera camera{.eye = {0.0f, 4.0f, 5.0f}, .forward = glm::normalize(glm::vec3(0.0f, -0.6f, -1.0f)), .up = {0, 1, 0}, .yfov = 1.0f};
    std::filesystem::path file = writeTestScene(dir, "scene", TestScene{.quads = {floor, wall}, .lights = {sun}, .cameras = {camera}});
    return renderSceneForTest(file.string(), 96, 72, {"shadow.resolution=512", "gi.method=" + method});
}

// Under lights, through the LPV and through the gather of its VPLs, the default material equals
// the Lambertian one to the half-float rounding of the light buffers.
TEST(MaterialMapping, TheGltfDefaultMaterialIsLambertianInEveryPass) {
    for (const std::string method : {"lpv", "vpl_gather"}) {
        RenderedFrame diffuse = renderFloorAndWall(0.0f, 1.0f, method);
        RenderedFrame defaultMaterial = renderFloorAndWall(1.0f, 1.0f, method);
        EXPECT_EQ(diffuse.validationMessages, 0u);
        EXPECT_EQ(defaultMaterial.validationMessages, 0u);
        const double indirectDiffuse = channelSum(diffuse.indirect), indirectDefault = channelSum(defaultMaterial.indirect);
        std::printf("%s: indirect sum diffuse %.4f, default material %.4f; largest difference direct %.5f, indirect %.5f "
                    "(largest value %.4f)\n",
                    method.c_str(), indirectDiffuse, indirectDefault, maxAbsDifference(diffuse.direct, defaultMaterial.direct),
                    maxAbsDifference(diffuse.indirect, defaultMaterial.indirect), maxValue(diffuse.hdr));
        ASSERT_GT(indirectDiffuse, 0.0) << method << ": the scene must have indirect light for the comparison to mean anything";
        EXPECT_NEAR(indirectDefault / indirectDiffuse, 1.0, 1e-3) << method;
        EXPECT_LT(maxAbsDifference(diffuse.direct, defaultMaterial.direct), 2e-3 * maxValue(diffuse.hdr)) << method;
        EXPECT_LT(maxAbsDifference(diffuse.indirect, defaultMaterial.indirect), 2e-3 * maxValue(diffuse.hdr)) << method;
        EXPECT_LT(maxAbsDifference(diffuse.albedo, defaultMaterial.albedo), 1e-3) << method;
    }
}

// Just short of fully rough a metal keeps its specular reading: no diffuse albedo, so no
// indirect light from the LPV (the environment reflections are its only indirect term).
TEST(MaterialMapping, ARoughMetalShortOfFullyRoughStaysSpecular) {
    RenderedFrame metal = renderFloorAndWall(1.0f, 0.95f, "lpv");
    EXPECT_EQ(metal.validationMessages, 0u);
    EXPECT_EQ(maxValue(metal.albedo), 0.0);
    EXPECT_EQ(channelSum(metal.indirect), 0.0);
    EXPECT_GT(channelSum(metal.direct), 0.0);
}

}  // namespace
}  // namespace lpv::test
