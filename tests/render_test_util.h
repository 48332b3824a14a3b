// Helpers for the renderer's integration tests: render a scene in-process with the Vulkan
// validation layer on, locate world points in the rendered images, compare a frame with its
// golden PNG, and write tiny glTF scenes whose lighting has a closed-form answer.
//
// Goldens live in tests/goldens/<name>.png and are rendered on Mesa lavapipe (the helper picks
// the llvmpipe device unless LPV_TEST_DEVICE names another). LPV_BLESS_GOLDENS=1 turns every
// golden comparison into "write the actual image as the new golden" (scripts/bless_goldens.sh).
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "config/config.h"
#include "core/vk_context.h"
#include "io/image_io.h"
#include "core/resource_sync.h"
#include "renderer/renderer.h"
#include "scene/scene.h"

namespace lpv::test {

// Everything a test needs from one rendered frame (the same images `lpv render` writes).
struct RenderedFrame {
    Rgba8Image display;  // the 8-bit output (tone-mapped, or the configured debug view)
    HostImage hdr;       // linear radiance, 3 channels
    HostImage direct;    // hdr minus indirect
    HostImage indirect;  // the GI technique's radiance alone
    HostImage albedo;    // linear diffuse albedo, 3 channels
    HostImage normal;    // world-space shading normal, 3 channels
    HostImage depth;     // view distance along -Z, 1 channel
    // With ssao or ssdo in gi.method (else empty): visibility (1 channel), bent normal, and the
    // SSDO direct and bounce terms as radiance.
    HostImage ao, bentNormal, ssdoDirect, ssdoBounce;
    CameraState camera;  // the camera the frame was rendered with
    uint32_t validationMessages = 0;
    std::vector<std::string> sceneWarnings;
};

// Loads the scene, adds the default camera/lights like the CLI does, applies the `--set`-style
// overrides ("key=value") over the default config with render.width/height set, renders
// render.warmup + render.frames frames and reads every image back.
RenderedFrame renderSceneForTest(const std::string& scenePath, uint32_t width, uint32_t height,
                                 const std::vector<std::string>& overrides = {});

// A 64x48 frame on the shared test device `ctx` (GpuSuite): the scene with the CLI's default
// camera and lights, the overrides over the default config, one frame; returns the indirect and
// direct images and the camera. `inspect`, when given, sees the renderer before it is destroyed
// (to read buffers such as the VPLs).
RenderedFrame renderSmallFrame(VulkanContext& ctx, const std::filesystem::path& file, const std::vector<std::string>& overrides,
                               const std::function<void(const Renderer&)>& inspect = {});

// The Cornell box with the CLI's default camera and lights at width x height, gi.method=none and
// the overrides over the default config (validated): the colour pipeline's tests render it frame
// by frame and read the renderer's state. Not movable: the renderer holds the scene.
struct CornellBoxRenderer {
    Scene scene;
    Config config;
    std::unique_ptr<Renderer> renderer;
};
std::unique_ptr<CornellBoxRenderer> makeCornellBoxRenderer(VulkanContext& ctx, uint32_t width, uint32_t height,
                                                           const std::vector<std::string>& overrides = {});

// Continuous pixel coordinates of a world point (pixel (x, y) covers [x, x+1) x [y, y+1), row
// 0 at the top) and its view depth along -Z, using the frame's own camera.
struct ProjectedPoint {
    glm::vec2 pixel{0.0f};
    float viewDepth = 0.0f;
    bool onScreen = false;  // in front of the camera and inside the image
};
ProjectedPoint projectWorldPoint(const RenderedFrame& frame, const glm::vec3& worldPoint);

// Mean of a (2r+1)^2 window of a 3-channel image around the pixel containing `pixel`.
glm::vec3 meanRgb(const HostImage& image, glm::vec2 pixel, int radius = 1);
float sampleScalar(const HostImage& image, glm::vec2 pixel);

// Checks that the pixel where `worldPoint` projects really shows that surface: on screen, the
// depth AOV agrees with the point's view depth within `depthTolerance` (relative) and the
// normal AOV with `expectedNormal` within 0.1. Guards sample positions against a wrong
// projection or an occluder in front.
::testing::AssertionResult showsSurface(const RenderedFrame& frame, const glm::vec3& worldPoint,
                                        const glm::vec3& expectedNormal, float depthTolerance = 0.02f);

// Golden comparison: a pixel fails when any channel differs by more than
// maxChannelDifference (of 255); the image fails when more than maxFailingFraction of its
// pixels fail (or its size differs, or the golden is missing). On failure the actual image and
// an amplified difference image go to ${LPV_BINARY_DIR}/test_output/ and the message names them.
struct GoldenTolerance {
    int maxChannelDifference = 5;
    double maxFailingFraction = 0.001;
};
std::filesystem::path goldenPath(const std::string& name);
::testing::AssertionResult matchesGolden(const Rgba8Image& actual, const std::string& name,
                                         const GoldenTolerance& tolerance = {});

// The context every GPU test uses: validation layer on, the llvmpipe device unless
// LPV_TEST_DEVICE names another.
ContextOptions testContextOptions();

// A suite that shares one Vulkan context (testContextOptions) with the validation layer on,
// created for the suite and destroyed after it; every test must leave the layer silent.
class GpuSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;
    void TearDown() override;
    // Records `commands` with this test's ResourceSync (fresh for every test), submits them and
    // waits.
    static void record(const std::function<void(const PassRecorder&)>& commands);
    static std::unique_ptr<VulkanContext> ctx_;
    static std::unique_ptr<ResourceSync> sync_;
};

// A fresh, empty folder ${LPV_BINARY_DIR}/test_output/scratch/<name> for generated files.
std::filesystem::path scratchDirectory(const std::string& name);

// ---- tiny generated scenes (written as .gltf + .bin, read back by the real loader)

struct TestQuad {
    std::array<glm::vec3, 4> corners{};  // counter-clockwise seen from the lit (front) side
    glm::vec3 baseColor{0.5f};
    float metallic = 0.0f;
    float roughness = 1.0f;
    std::string baseColorTextureUri{};  // "" = none; a relative uri next to the .gltf
};

struct TestLight {
    LightType type = LightType::Directional;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // where it shines
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // lux (directional) or candela
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853981634f;
};

struct TestCamera {
    glm::vec3 eye{0.0f, 1.0f, 0.0f};
    glm::vec3 forward{0.0f, -1.0f, 0.0f};
    glm::vec3 up{0.0f, 0.0f, -1.0f};
    float yfov = 0.8f;
    float znear = 0.05f;
    float zfar = 100.0f;
};

struct TestScene {
    std::vector<TestQuad> quads{};
    std::vector<TestLight> lights{};
    std::vector<TestCamera> cameras{};
};

// Writes <dir>/<name>.gltf and <dir>/<name>.bin; returns the .gltf path.
std::filesystem::path writeTestScene(const std::filesystem::path& dir, const std::string& name, const TestScene& scene);

// Copies a .gltf scene (and the files it references by relative uri) into `dir`, appending one
// perspective camera as the last camera; returns the copy's path. Lets a test look at a
// scene from a viewpoint of its own without touching the scene file.
std::filesystem::path copySceneWithExtraCamera(const std::filesystem::path& scenePath, const std::filesystem::path& dir,
                                               const TestCamera& camera);

}  // namespace lpv::test
