// Tests of the glTF loader on the fixtures written by scripts/gen_test_data.py (expected values
// below are the ones that script writes, derived by hand where the loader transforms them) and
// on the scenes written by scripts/gen_scenes.py.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/input_error.h"
#include "render_test_util.h"
#include "scene/gltf_loader.h"
#include "scene/mesh_geometry.h"

namespace {

using lpv::Scene;

std::string fixture(const std::string& name) { return std::string(LPV_TEST_DATA_DIR) + "/gltf/" + name; }
std::string sceneFile(const std::string& name) { return std::string(LPV_SCENES_DIR) + "/" + name; }

constexpr float kEps = 1e-5f;

void expectVec(const glm::vec3& actual, const glm::vec3& expected, float eps = kEps) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

size_t countWarningsContaining(const Scene& scene, const std::string& text) {
    size_t count = 0;
    for (const std::string& w : scene.warnings) count += w.find(text) != std::string::npos;
    return count;
}

glm::vec3 faceNormal(const Scene& scene, const lpv::Draw& draw, uint32_t triangle) {
    auto p = [&](uint32_t k) {
        return scene.vertices[size_t(draw.vertexOffset) + scene.indices[draw.firstIndex + 3 * triangle + k]].position;
    };
    return glm::normalize(glm::cross(p(1) - p(0), p(2) - p(0)));
}

std::vector<uint32_t> drawIndices(const Scene& scene, const lpv::Draw& draw) {
    return {scene.indices.begin() + draw.firstIndex, scene.indices.begin() + draw.firstIndex + draw.indexCount};
}

// ---- valid fixtures

class MinimalTriangle : public ::testing::TestWithParam<const char*> {};

TEST_P(MinimalTriangle, LoadsGeometryAndMaterial) {
    const Scene scene = lpv::loadGltfScene(fixture(GetParam()));
    ASSERT_EQ(scene.draws.size(), 1u);
    ASSERT_EQ(scene.vertices.size(), 3u);
    EXPECT_EQ(drawIndices(scene, scene.draws[0]), (std::vector<uint32_t>{0, 1, 2}));
    expectVec(scene.vertices[1].position, {1, 0, 0});
    expectVec(scene.vertices[2].position, {0, 1, 0});
    expectVec(scene.vertices[0].normal, {0, 0, 1});
    EXPECT_FLOAT_EQ(scene.vertices[1].u, 1.0f);
    EXPECT_FLOAT_EQ(scene.vertices[2].v, 1.0f);
    EXPECT_EQ(scene.vertices[0].tangent, glm::vec4(0.0f));  // no normal map: tangents unknown

    ASSERT_EQ(scene.materials.size(), 1u);
    const lpv::Material& m = scene.materials[0];
    EXPECT_EQ(m.name, "red_plastic");
    EXPECT_NEAR(m.baseColorFactor.r, 0.8f, kEps);
    EXPECT_NEAR(m.baseColorFactor.g, 0.2f, kEps);
    EXPECT_NEAR(m.baseColorFactor.b, 0.1f, kEps);
    EXPECT_NEAR(m.metallic, 0.25f, kEps);
    EXPECT_NEAR(m.roughness, 0.6f, kEps);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_EQ(m.alphaMode, lpv::AlphaMode::Opaque);

    expectVec(scene.bounds.min, {0, 0, 0});
    expectVec(scene.bounds.max, {1, 1, 0});
    // All three vertices are sqrt(0.5) from the box centre (0.5, 0.5, 0).
    ASSERT_EQ(scene.drawBounds.size(), 1u);
    expectVec(scene.drawBounds[0].center, {0.5f, 0.5f, 0.0f});
    EXPECT_NEAR(scene.drawBounds[0].radius, std::sqrt(0.5f), kEps);
    EXPECT_EQ(scene.stats.triangleCount, 1u);
    EXPECT_EQ(scene.stats.drawCount, 1u);
    EXPECT_EQ(scene.stats.nodeCount, 1u);
    EXPECT_EQ(scene.stats.materialCount, 1u);
    EXPECT_TRUE(scene.warnings.empty());
}

INSTANTIATE_TEST_SUITE_P(Containers, MinimalTriangle,
                         ::testing::Values("triangle.gltf", "triangle.glb", "triangle_embedded.gltf"));

TEST(GltfLoader, InterleavedBuffersAndNormalizedUvs) {
    const Scene scene = lpv::loadGltfScene(fixture("interleaved.gltf"));
    ASSERT_EQ(scene.draws.size(), 2u);
    const gpu::Vertex* quad = &scene.vertices[size_t(scene.draws[0].vertexOffset)];
    expectVec(quad[2].position, {2, 2, 0});
    expectVec(quad[3].normal, {0, 0, 1});
    // Unsigned short normalized: c / 65535; 13107 / 65535 = 0.2 exactly.
    EXPECT_NEAR(quad[1].u, 1.0f, kEps);
    EXPECT_NEAR(quad[2].v, 1.0f, kEps);
    EXPECT_NEAR(quad[3].u, 0.2f, kEps);
    EXPECT_EQ(scene.draws[0].indexCount, 6u);
    // Unsigned byte normalized: c / 255; 51 / 255 = 0.2. No NORMAL: flat normal of a z = 1 triangle.
    const gpu::Vertex* tri = &scene.vertices[size_t(scene.draws[1].vertexOffset)];
    expectVec(tri[1].position, {1, 0, 1});
    EXPECT_NEAR(tri[1].u, 1.0f, kEps);
    EXPECT_NEAR(tri[1].v, 0.2f, kEps);
    EXPECT_NEAR(tri[2].u, 0.2f, kEps);
    expectVec(tri[0].normal, {0, 0, 1});
}

TEST(GltfLoader, AllIndexComponentTypes) {
    for (const char* name : {"indices_u8.gltf", "indices_u16.gltf", "indices_u32.gltf"}) {
        SCOPED_TRACE(name);
        const Scene scene = lpv::loadGltfScene(fixture(name));
        ASSERT_EQ(scene.draws.size(), 1u);
        EXPECT_EQ(drawIndices(scene, scene.draws[0]), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
    }
}

TEST(GltfLoader, TriangleStripBecomesList) {
    const Scene scene = lpv::loadGltfScene(fixture("strip.gltf"));
    ASSERT_EQ(scene.draws.size(), 1u);
    // glTF spec: triangle i = (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]) for 5 generated indices.
    EXPECT_EQ(drawIndices(scene, scene.draws[0]), (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    for (uint32_t t = 0; t < 3; ++t) expectVec(faceNormal(scene, scene.draws[0], t), {0, 0, 1});  // one winding
}

TEST(GltfLoader, TriangleFanBecomesList) {
    const Scene scene = lpv::loadGltfScene(fixture("fan.gltf"));
    ASSERT_EQ(scene.draws.size(), 1u);
    // glTF spec: triangle i = (v[i + 1], v[i + 2], v[0]).
    EXPECT_EQ(drawIndices(scene, scene.draws[0]), (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    for (uint32_t t = 0; t < 3; ++t) expectVec(faceNormal(scene, scene.draws[0], t), {0, 0, 1});
}

TEST(GltfLoader, PointsBesideTrianglesAreDrawsOfTheirOwn) {
    const Scene scene = lpv::loadGltfScene(fixture("points_and_triangles.gltf"));
    ASSERT_EQ(scene.draws.size(), 3u);
    EXPECT_EQ(scene.stats.triangleCount, 1u);  // points are not triangles
    EXPECT_TRUE(scene.warnings.empty());
    EXPECT_EQ(scene.draws[0].topology, lpv::Topology::Points);
    EXPECT_EQ(drawIndices(scene, scene.draws[0]), (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(scene.draws[2].topology, lpv::Topology::Triangles);
    expectVec(scene.bounds.max, {6, 6, 5});  // the points frame the default camera too
}

// tests/data/gltf/points_and_lines.gltf (scripts/gen_test_data.py): POINTS, an indexed
// LINE_LOOP, LINES and a LINE_STRIP with normals, no triangles, no camera, no lights.
TEST(GltfLoader, EveryPointAndLineModeBecomesAPointOrLineList) {
    const Scene scene = lpv::loadGltfScene(fixture("points_and_lines.gltf"));
    ASSERT_EQ(scene.draws.size(), 4u);
    EXPECT_EQ(scene.stats.triangleCount, 0u);
    EXPECT_EQ(scene.draws[0].topology, lpv::Topology::Points);
    EXPECT_EQ(scene.draws[0].indexCount, 81u);
    EXPECT_EQ(scene.draws[1].topology, lpv::Topology::Lines);
    EXPECT_EQ(drawIndices(scene, scene.draws[1]), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 0}));  // the loop closes
    EXPECT_EQ(drawIndices(scene, scene.draws[2]), (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(drawIndices(scene, scene.draws[3]), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 4}));  // strip pairs
    // Without NORMAL the normal stays zero (the shaders draw such points and lines unlit); the
    // strip keeps its +Z.
    expectVec(scene.vertices[size_t(scene.draws[0].vertexOffset)].normal, {0, 0, 0});
    expectVec(scene.vertices[size_t(scene.draws[3].vertexOffset)].normal, {0, 0, 1});
}

TEST(MeshGeometry, LineModesFollowTheSpec) {
    std::vector<uint32_t> out;
    lpv::appendLineList(lpv::LineMode::List, {4, 5, 6, 7, 8}, out);  // the unpaired 8 is dropped
    EXPECT_EQ(out, (std::vector<uint32_t>{4, 5, 6, 7}));
    out.clear();
    lpv::appendLineList(lpv::LineMode::Loop, {4, 5, 6}, out);
    EXPECT_EQ(out, (std::vector<uint32_t>{4, 5, 5, 6, 6, 4}));
    out.clear();
    lpv::appendLineList(lpv::LineMode::Strip, {4}, out);  // one vertex makes no line
    lpv::appendLineList(lpv::LineMode::Loop, {4}, out);
    EXPECT_TRUE(out.empty());
}

TEST(GltfLoader, MissingNormalsAreFlat) {
    const Scene scene = lpv::loadGltfScene(fixture("no_normals.gltf"));
    ASSERT_EQ(scene.draws.size(), 1u);
    ASSERT_EQ(scene.draws[0].indexCount, 6u);
    ASSERT_EQ(scene.vertices.size(), 6u);  // unwelded: shared vertices would blend the normals
    for (int k = 0; k < 3; ++k) {
        const uint32_t first = scene.indices[size_t(k)], second = scene.indices[size_t(3 + k)];
        expectVec(scene.vertices[first].normal, {0, 0, 1});   // triangle in z = 0
        expectVec(scene.vertices[second].normal, {0, 1, 0});  // triangle in y = 0
    }
    expectVec(scene.vertices[scene.indices[4]].position, {0, 0, 1});
}

TEST(GltfLoader, NodeHierarchyCamerasAndLights) {
    const Scene scene = lpv::loadGltfScene(fixture("hierarchy.gltf"));
    EXPECT_EQ(scene.stats.nodeCount, 7u);
    ASSERT_EQ(scene.draws.size(), 1u);
    const glm::mat4 parent = glm::scale(glm::translate(glm::mat4(1.0f), {1, 2, 3}), glm::vec3(2.0f));
    const glm::mat4 child = parent * glm::translate(glm::mat4(1.0f), {0, 1, 0}) *
                            glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                            glm::scale(glm::mat4(1.0f), {1, 1, 3});
    const glm::mat4& world = scene.worldFromObject[scene.draws[0].transformIndex];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(world[c][r], child[c][r], kEps) << c << "," << r;
    // By hand: (1,0,0) -> S (1,0,0) -> Rz90 (0,1,0) -> T (0,2,0) -> parent 2*(0,2,0) + (1,2,3).
    expectVec(glm::vec3(world * glm::vec4(1, 0, 0, 1)), {1, 6, 3});
    expectVec(scene.bounds.min, {-1, 4, 3});
    expectVec(scene.bounds.max, {1, 6, 3});

    ASSERT_EQ(scene.cameras.size(), 1u);  // the orthographic one is skipped
    EXPECT_EQ(countWarningsContaining(scene, "orthographic"), 1u);
    const lpv::Camera& camera = scene.cameras[0];
    expectVec(glm::vec3(camera.worldFromView[3]), {1, 2, 13});  // 2 * (0,0,5) + (1,2,3)
    expectVec(glm::vec3(camera.worldFromView[0]), {1, 0, 0});   // scale removed
    expectVec(glm::vec3(camera.worldFromView[1]), {0, 1, 0});
    expectVec(glm::vec3(camera.worldFromView[2]), {0, 0, 1});
    EXPECT_NEAR(camera.yfov, 0.9f, kEps);
    EXPECT_NEAR(camera.aspectRatio, 1.5f, kEps);
    EXPECT_NEAR(camera.znear, 0.1f, kEps);
    EXPECT_NEAR(camera.zfar, 100.0f, kEps);

    ASSERT_EQ(scene.lights.size(), 3u);
    const lpv::Light* spot = nullptr;
    const lpv::Light* sun = nullptr;
    const lpv::Light* bulb = nullptr;
    for (const lpv::Light& light : scene.lights) {
        if (light.name == "spot") spot = &light;
        if (light.name == "sun") sun = &light;
        if (light.name == "bulb") bulb = &light;
    }
    ASSERT_TRUE(spot && sun && bulb);
    EXPECT_EQ(spot->type, lpv::LightType::Spot);
    expectVec(spot->position, {3, 2, 3});   // 2 * (1,0,0) + (1,2,3)
    expectVec(spot->direction, {0, 1, 0});  // Rx(+90) turns -Z into +Y
    EXPECT_FLOAT_EQ(spot->intensity, 7.0f);
    EXPECT_FLOAT_EQ(spot->range, 12.0f);
    EXPECT_NEAR(spot->innerConeAngle, 0.3f, kEps);
    EXPECT_NEAR(spot->outerConeAngle, 0.6f, kEps);
    EXPECT_EQ(sun->type, lpv::LightType::Directional);
    expectVec(sun->direction, {0, 0, -1});
    expectVec(sun->color, {1, 1, 1});
    EXPECT_FLOAT_EQ(sun->intensity, 4.5f);
    EXPECT_EQ(bulb->type, lpv::LightType::Point);
    expectVec(bulb->position, {0, 3, 0});
    expectVec(bulb->color, {1, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(bulb->range, 10.0f);
}

TEST(GltfLoader, DefaultSceneIsSelected) {
    const Scene scene = lpv::loadGltfScene(fixture("default_scene.gltf"));
    EXPECT_EQ(scene.draws.size(), 1u);
    expectVec(scene.bounds.min, {10, 0, 0});
    expectVec(scene.bounds.max, {11, 1, 0});
}

TEST(GltfLoader, WithoutScenesAllRootsAreDrawnAndMeshesShared) {
    const Scene scene = lpv::loadGltfScene(fixture("no_scene.gltf"));
    ASSERT_EQ(scene.draws.size(), 3u);
    EXPECT_EQ(scene.vertices.size(), 3u);  // one mesh, converted once
    EXPECT_EQ(scene.worldFromObject.size(), 3u);
    for (const lpv::Draw& draw : scene.draws) {
        EXPECT_EQ(draw.firstIndex, scene.draws[0].firstIndex);
        EXPECT_EQ(draw.vertexOffset, scene.draws[0].vertexOffset);
    }
    EXPECT_EQ(scene.stats.nodeCount, 3u);
    EXPECT_EQ(scene.stats.triangleCount, 3u);
    expectVec(scene.bounds.min, {0, 0, -4});
    expectVec(scene.bounds.max, {4, 1, 0});
}

TEST(GltfLoader, TexturesSamplersAndComputedTangents) {
    const Scene scene = lpv::loadGltfScene(fixture("textured.gltf"));
    ASSERT_EQ(scene.textures.size(), 2u);
    ASSERT_EQ(scene.materials.size(), 1u);
    const lpv::Material& m = scene.materials[0];
    ASSERT_GE(m.baseColorTexture, 0);
    ASSERT_GE(m.normalTexture, 0);
    EXPECT_NEAR(m.normalScale, 0.5f, kEps);
    const lpv::Texture& base = scene.textures[size_t(m.baseColorTexture)];
    EXPECT_TRUE(base.srgb);
    EXPECT_EQ(base.width, 2u);
    EXPECT_EQ(base.height, 2u);
    EXPECT_EQ(base.rgba, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128}));
    EXPECT_EQ(base.wrapS, lpv::WrapMode::ClampToEdge);
    EXPECT_EQ(base.wrapT, lpv::WrapMode::MirroredRepeat);
    EXPECT_TRUE(base.nearestMag);
    const lpv::Texture& normal = scene.textures[size_t(m.normalTexture)];
    EXPECT_FALSE(normal.srgb);
    EXPECT_EQ(normal.rgba, (std::vector<uint8_t>{128, 128, 255, 255}));  // RGB expanded to RGBA
    EXPECT_EQ(normal.wrapS, lpv::WrapMode::Repeat);
    EXPECT_FALSE(normal.nearestMag);

    // u runs along +x in the first triangle and along -x in the second; v along +y in both.
    ASSERT_EQ(scene.draws.size(), 2u);
    for (size_t d = 0; d < 2; ++d) {
        const float expectedX = d == 0 ? 1.0f : -1.0f;
        for (uint32_t i = 0; i < 3; ++i) {
            const gpu::Vertex& v = scene.vertices[size_t(scene.draws[d].vertexOffset) + i];
            expectVec(glm::vec3(v.tangent), {expectedX, 0, 0});
            EXPECT_FLOAT_EQ(v.tangent.w, expectedX);
            // glTF: bitangent = cross(normal, tangent) * w must point along +v (here +y).
            expectVec(glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w, {0, 1, 0});
        }
    }
    EXPECT_EQ(scene.stats.textureCount, 2u);
}

TEST(GltfLoader, MissingAndUndecodableImagesFallBackToWhite) {
    for (const char* name : {"missing_texture.gltf", "bad_image.gltf"}) {
        SCOPED_TRACE(name);
        const Scene scene = lpv::loadGltfScene(fixture(name));
        ASSERT_EQ(scene.textures.size(), 1u);
        EXPECT_EQ(scene.textures[0].width, 1u);
        EXPECT_EQ(scene.textures[0].rgba, (std::vector<uint8_t>{255, 255, 255, 255}));
        const std::string image = std::string(name) == "bad_image.gltf" ? "not_an_image.dds" : "missing.png";
        EXPECT_EQ(countWarningsContaining(scene, image), 1u);
        EXPECT_EQ(scene.warnings.size(), 1u);
        EXPECT_EQ(scene.warnings[0].rfind(fixture(name), 0), 0u);  // "<file>: ..."
    }
}

// An image URI that names a folder is a missing image (warning, white), not an allocation of the
// folder's "size" (it used to end in std::bad_alloc).
TEST(GltfLoader, ImageUriNamingAFolderFallsBackToWhite) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lpv_gltf_folder_image";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "missing.png");  // the URI missing_texture.gltf names
    for (const char* file : {"missing_texture.gltf", "missing_texture.bin"})
        std::filesystem::copy_file(fixture(file), dir / file);
    const Scene scene = lpv::loadGltfScene((dir / "missing_texture.gltf").string());
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].rgba, (std::vector<uint8_t>{255, 255, 255, 255}));
    EXPECT_EQ(countWarningsContaining(scene, "missing.png"), 1u);
    std::filesystem::remove_all(dir);
}

// glTF allows a URI that leaves the scene's folder: it loads with a warning naming it, and is
// refused with strict (lpv render --strict).
TEST(GltfLoader, FilesOutsideTheScenesFolderWarnOrAreRefused) {
    const std::string path = fixture("outside_folder/up_one.gltf");  // its buffer is "../interleaved.bin"
    const Scene scene = lpv::loadGltfScene(path);
    EXPECT_FALSE(scene.draws.empty());
    EXPECT_EQ(countWarningsContaining(scene, "'../interleaved.bin' lies outside the scene's folder"), 1u);
    try {
        lpv::loadGltfScene(path, {.strict = true});
        ADD_FAILURE() << "no error with strict";
    } catch (const lpv::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("outside the scene's folder (refused with --strict)"), std::string::npos)
            << e.what();
    }
    // Inside the folder, strict changes nothing.
    EXPECT_EQ(countWarningsContaining(lpv::loadGltfScene(fixture("interleaved.gltf"), {.strict = true}), "outside"), 0u);
}

TEST(GltfLoader, BlendIsLoadedAsMask) {
    const Scene scene = lpv::loadGltfScene(fixture("blend.gltf"));
    EXPECT_EQ(scene.materials[0].alphaMode, lpv::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(scene.materials[0].alphaCutoff, 0.5f);
    EXPECT_EQ(countWarningsContaining(scene, "BLEND"), 1u);
}

TEST(GltfLoader, PrimitiveWithoutMaterialGetsSpecDefault) {
    const Scene scene = lpv::loadGltfScene(fixture("no_material.gltf"));
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].baseColorFactor, glm::vec4(1.0f));
    EXPECT_FLOAT_EQ(scene.materials[0].metallic, 1.0f);
    EXPECT_FLOAT_EQ(scene.materials[0].roughness, 1.0f);
    EXPECT_EQ(scene.draws[0].materialIndex, 0u);
}

TEST(GltfLoader, Version21WithoutMinVersionLoads) {
    EXPECT_EQ(lpv::loadGltfScene(fixture("version_21.gltf")).draws.size(), 1u);
}

// ---- invalid fixtures: InputError whose message starts with the file and says what is wrong

struct BadFile {
    const char* file;
    const char* expectedText;
};

class RefusedFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(RefusedFile, ThrowsInputErrorNamingTheFile) {
    const std::string path = fixture(GetParam().file);
    try {
        lpv::loadGltfScene(path);
        FAIL() << "no error for " << path;
    } catch (const lpv::InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(GetParam().expectedText), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;  // one line
    }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, RefusedFile,
    ::testing::Values(BadFile{"malformed.gltf", "malformed JSON"},
                      BadFile{"unknown_extension.gltf", "EXT_made_up_extension"},
                      BadFile{"index_out_of_range.gltf", "index 7 is out of range"},
                      BadFile{"missing_bin.gltf", "does_not_exist.bin"}, BadFile{"version3.gltf", "version 3.0"},
                      BadFile{"minversion_21.gltf", "minVersion 2.1"}, BadFile{"minversion_22.gltf", "minVersion 2.2"},
                      BadFile{"oob_accessor.gltf", "past the end"}, BadFile{"nan_position.gltf", "NaN"},
                      BadFile{"sparse.gltf", "sparse"}, BadFile{"does_not_exist.gltf", "not found"}));

// Numbers that are finite as doubles but not as floats (1e39) would reach the GPU as infinity and
// leave NaN in the frame: the loader refuses them, naming what is wrong.
TEST(GltfLoader, NumbersInfiniteAsFloatAreRefused) {
    namespace fs = std::filesystem;
    const fs::path dir = lpv::test::scratchDirectory("float_overflow");
    fs::copy_file(fixture("triangle.bin"), dir / "triangle.bin");
    const nlohmann::json base = nlohmann::json::parse(std::ifstream(fixture("triangle.gltf")));
    struct Case {
        const char* name;
        void (*edit)(nlohmann::json&);
        const char* expected;
    };
    const Case cases[] = {
        {"base_color", [](nlohmann::json& g) { g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][0] = 1e39; },
         "non-finite factor"},
        {"roughness", [](nlohmann::json& g) { g["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = -1e39; },
         "non-finite factor"},
        {"light_color",
         [](nlohmann::json& g) {
             g["extensionsUsed"] = {"KHR_lights_punctual"};
             g["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"color", {1e39, 1.0, 1.0}}}};
             g["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
             g["scenes"][0]["nodes"].push_back(g["nodes"].size() - 1);
         },
         "non-finite color"},
    };
    for (const Case& c : cases) {
        nlohmann::json gltf = base;
        c.edit(gltf);
        const fs::path path = dir / (std::string(c.name) + ".gltf");
        std::ofstream(path) << gltf.dump();
        try {
            lpv::loadGltfScene(path.string());
            ADD_FAILURE() << c.name << ": no error";
        } catch (const lpv::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << c.name << ": " << e.what();
        }
    }
    // Out of [0, 1] but finite: clamped, with a warning.
    nlohmann::json bright = base;
    bright["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][0] = 3.0;
    std::ofstream(dir / "bright.gltf") << bright.dump();
    const Scene scene = lpv::loadGltfScene((dir / "bright.gltf").string());
    EXPECT_EQ(scene.materials.at(0).baseColorFactor.r, 1.0f);
    ASSERT_FALSE(scene.warnings.empty());
    EXPECT_NE(scene.warnings.back().find("clamped"), std::string::npos);
}

// A published model's material inputs that the renderer does not draw are each named in one
// warning (the Khronos asset-generator models use all of them), never dropped without a word;
// what it does draw loads as before.
TEST(GltfLoader, IgnoredMaterialInputsAreNamed) {
    namespace fs = std::filesystem;
    const fs::path dir = lpv::test::scratchDirectory("ignored_material_inputs");
    fs::copy_file(fixture("triangle.bin"), dir / "triangle.bin");
    fs::copy_file(fixture("tex_2x2.png"), dir / "tex_2x2.png");
    nlohmann::json gltf = nlohmann::json::parse(std::ifstream(fixture("triangle.gltf")));
    gltf["images"] = {{{"uri", "tex_2x2.png"}}};
    gltf["textures"] = {{{"source", 0}}};
    nlohmann::json& material = gltf["materials"][0];
    material["pbrMetallicRoughness"]["metallicFactor"] = 0.25;
    material["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
    material["occlusionTexture"] = {{"index", 0}};
    material["emissiveFactor"] = {1.0, 0.5, 0.0};
    material["extensions"]["KHR_materials_clearcoat"] = nlohmann::json::object();
    material["pbrMetallicRoughness"]["baseColorTexture"] = {
        {"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2.0, 2.0}}}}}}};
    gltf["extensionsUsed"] = {"KHR_materials_clearcoat"};
    std::ofstream(dir / "inputs.gltf") << gltf.dump();
    const Scene scene = lpv::loadGltfScene((dir / "inputs.gltf").string());
    EXPECT_EQ(countWarningsContaining(scene, "metallicRoughnessTexture is ignored; its factors (metallic 0.25, roughness"), 1u);
    EXPECT_EQ(countWarningsContaining(scene, "occlusionTexture is ignored"), 1u);
    EXPECT_EQ(countWarningsContaining(scene, "emission (emissiveFactor, emissiveTexture) is not rendered"), 1u);
    EXPECT_EQ(countWarningsContaining(scene, "extension KHR_materials_clearcoat is ignored"), 1u);
    EXPECT_EQ(countWarningsContaining(scene, "texture extension KHR_texture_transform is ignored"), 1u);
    EXPECT_EQ(scene.materials.at(0).metallic, 0.25f);

    // The plain triangle names nothing of the kind.
    const Scene plain = lpv::loadGltfScene(fixture("triangle.gltf"));
    for (const char* text : {"is ignored", "not rendered"}) EXPECT_EQ(countWarningsContaining(plain, text), 0u) << text;
}

// ---- the generated scenes in scenes/

const lpv::Material& materialNamed(const Scene& scene, const std::string& name) {
    for (const lpv::Material& m : scene.materials)
        if (m.name == name) return m;
    throw std::runtime_error("no material " + name);
}

TEST(GeneratedScenes, CornellBox) {
    const Scene scene = lpv::loadGltfScene(sceneFile("cornell_box.gltf"));
    const glm::vec3 size = scene.bounds.extent();
    EXPECT_NEAR(size.x, 0.556f, 0.005f);
    EXPECT_NEAR(size.y, 0.549f, 0.005f);
    EXPECT_NEAR(size.z, 0.559f, 0.005f);
    expectVec(glm::vec3(materialNamed(scene, "white").baseColorFactor), {0.73f, 0.73f, 0.73f});
    expectVec(glm::vec3(materialNamed(scene, "red").baseColorFactor), {0.63f, 0.065f, 0.05f});
    expectVec(glm::vec3(materialNamed(scene, "green").baseColorFactor), {0.14f, 0.45f, 0.09f});
    for (const lpv::Material& m : scene.materials) {
        EXPECT_EQ(m.metallic, 0.0f);
        EXPECT_EQ(m.roughness, 1.0f);
    }
    EXPECT_EQ(scene.draws.size(), 7u);  // 5 walls and 2 blocks

    ASSERT_EQ(scene.lights.size(), 1u);
    const lpv::Light& light = scene.lights[0];
    EXPECT_EQ(light.type, lpv::LightType::Spot);
    EXPECT_GT(light.intensity, 1.0f);
    EXPECT_LT(light.intensity, 10.0f);
    expectVec(light.direction, {0, -1, 0});
    EXPECT_NEAR(light.outerConeAngle, glm::radians(60.0f), 1e-4f);
    EXPECT_NEAR(light.innerConeAngle, glm::radians(50.0f), 1e-4f);
    EXPECT_GT(scene.bounds.max.y - light.position.y, 0.0f);
    EXPECT_LT(scene.bounds.max.y - light.position.y, 0.05f);
    EXPECT_NEAR(light.position.x, scene.bounds.center().x, 0.01f);
    EXPECT_NEAR(light.position.z, scene.bounds.center().z, 0.01f);

    ASSERT_EQ(scene.cameras.size(), 1u);
    const lpv::Camera& camera = scene.cameras[0];
    EXPECT_NEAR(camera.yfov, glm::radians(39.3f), 1e-4f);
    EXPECT_NEAR(camera.aspectRatio, 4.0f / 3.0f, 1e-5f);
    expectVec(glm::vec3(camera.worldFromView[2]), {0, 0, 1});  // looks down -Z
    EXPECT_GT(camera.worldFromView[3].z, scene.bounds.max.z);  // in front of the open side

    // Seen from the camera, the red wall is on the left and the green wall on the right; every
    // wall's flat normal faces the inside of the box.
    const glm::mat4 viewFromWorld = glm::inverse(camera.worldFromView);
    for (size_t d = 0; d < scene.draws.size(); ++d) {
        const std::string& name = scene.materials[scene.draws[d].materialIndex].name;
        const glm::vec3 centre = glm::vec3(viewFromWorld * glm::vec4(scene.drawAabbs[d].center(), 1.0f));
        if (name == "red") {
            EXPECT_LT(centre.x, -0.2f);
        }
        if (name == "green") {
            EXPECT_GT(centre.x, 0.2f);
        }
        if (name == "red" || name == "green") {
            const gpu::Vertex& v = scene.vertices[size_t(scene.draws[d].vertexOffset)];
            EXPECT_GT(glm::dot(v.normal, scene.bounds.center() - v.position), 0.0f) << name;
        }
    }
}

TEST(GeneratedScenes, Courtyard) {
    const Scene scene = lpv::loadGltfScene(sceneFile("courtyard.gltf"));
    EXPECT_GE(scene.bounds.extent().x, 20.0f);
    EXPECT_GE(scene.bounds.extent().z, 20.0f);
    ASSERT_EQ(scene.lights.size(), 1u);
    const lpv::Light& sun = scene.lights[0];
    EXPECT_EQ(sun.type, lpv::LightType::Directional);
    EXPECT_GE(sun.intensity, 1.0f);
    EXPECT_LE(sun.intensity, 10.0f);
    const float elevationDeg = glm::degrees(std::asin(-sun.direction.y));
    EXPECT_NEAR(elevationDeg, 35.0f, 0.01f);  // low-ish: shadows longer than the columns
    ASSERT_EQ(scene.cameras.size(), 1u);
    EXPECT_NEAR(scene.cameras[0].worldFromView[3].y, 7.0f, 0.01f);  // raised above the courtyard
    EXPECT_GT(scene.cameras[0].worldFromView[2].y, 0.2f);           // looking down into it (view +Z points up-back)

    size_t columns = 0;  // the colonnade shares one mesh
    const lpv::Material& column = materialNamed(scene, "column");
    for (const lpv::Draw& draw : scene.draws)
        columns += &scene.materials[draw.materialIndex] == &column;
    EXPECT_GE(columns, 8u);
    const glm::vec3 red = glm::vec3(materialNamed(scene, "red_wall").baseColorFactor);
    EXPECT_GT(red.r, 4.0f * red.g);
}

TEST(GeneratedScenes, TexturedMask) {
    const Scene scene = lpv::loadGltfScene(sceneFile("textured_mask.gltf"));
    const lpv::Material& mask = materialNamed(scene, "leaf_mask");
    EXPECT_EQ(mask.alphaMode, lpv::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(mask.alphaCutoff, 0.5f);
    ASSERT_GE(mask.baseColorTexture, 0);
    const lpv::Texture& leaf = scene.textures[size_t(mask.baseColorTexture)];
    size_t transparent = 0, opaque = 0;
    for (size_t i = 3; i < leaf.rgba.size(); i += 4) {
        transparent += leaf.rgba[i] == 0;
        opaque += leaf.rgba[i] == 255;
    }
    EXPECT_GT(transparent, leaf.rgba.size() / 4 / 10);  // a clear cut-out
    EXPECT_GT(opaque, leaf.rgba.size() / 4 / 3);

    const lpv::Material& floor = materialNamed(scene, "checker_floor");
    ASSERT_GE(floor.baseColorTexture, 0);
    EXPECT_EQ(scene.textures[size_t(floor.baseColorTexture)].wrapS, lpv::WrapMode::Repeat);
    float maxU = 0.0f;
    for (const gpu::Vertex& v : scene.vertices) maxU = std::max(maxU, v.u);
    EXPECT_GE(maxU, 2.0f);  // the checker repeats
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.cameras.size(), 1u);
    EXPECT_TRUE(scene.warnings.empty());

    // The light shines on the masked quad from in front, so its shadow falls behind it.
    const lpv::Light& light = scene.lights[0];
    for (size_t d = 0; d < scene.draws.size(); ++d) {
        if (&scene.materials[scene.draws[d].materialIndex] != &mask) continue;
        const glm::vec3 toQuad = glm::normalize(scene.drawAabbs[d].center() - light.position);
        EXPECT_LT(std::acos(glm::dot(toQuad, light.direction)), light.innerConeAngle);
        EXPECT_GT(light.position.z, scene.drawAabbs[d].max.z);
    }
}

}  // namespace
