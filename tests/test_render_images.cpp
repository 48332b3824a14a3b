// Renderer integration tests: full frames of the project's scenes with the validation layer on,
// compared with goldens (tests/goldens, lavapipe), plus physical facts that hold whatever the
// goldens say: wall colours, where the spot light reaches, shadows, the alpha cut-out, and
// absolute radiance against closed-form values (checks the radiometric units end to end).
#include <algorithm>
#include <cmath>
#include <exception>
#include <tuple>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render_test_util.h"
#include "color/color.h"
#include "scene/camera.h"

namespace lpv::test {
namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;
constexpr float kPi = 3.14159265358979f;

// Fixed, deterministic settings for every golden: one frame, auto exposure, a small shadow map.
std::vector<std::string> goldenSettings(std::vector<std::string> extra = {}) {
    std::vector<std::string> settings = {"render.frames=1", "render.warmup=0", "tonemap.exposure_mode=auto",
                                         "shadow.resolution=512"};
    settings.insert(settings.end(), extra.begin(), extra.end());
    return settings;
}

std::string scene(const std::string& file) { return std::string(LPV_SCENES_DIR) + "/" + file; }

// The sRGB transfer function (IEC 61966-2-1), written out here so that the expected values do
// not come from the code under test.
float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// Direct radiance divided by albedo at a pixel, averaged over a window: E/pi for a Lambertian
// surface, independent of a texture's pattern.
float diffuseLightAt(const RenderedFrame& frame, glm::vec2 pixel, int radius) {
    float sum = 0.0f;
    int count = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            glm::vec2 p = pixel + glm::vec2(dx, dy);
            glm::vec3 radiance = meanRgb(frame.direct, p, 0), albedo = meanRgb(frame.albedo, p, 0);
            sum += (radiance.r + radiance.g + radiance.b) / (albedo.r + albedo.g + albedo.b);
            ++count;
        }
    }
    return sum / float(count);
}

// The point of the floor plane y = 0 seen at the centre of the pixel containing `pixel`, so
// that an expected value can be computed exactly where the renderer shaded.
glm::vec3 floorPointAtPixelCentre(const RenderedFrame& frame, glm::vec2 pixel) {
    const CameraState& cam = frame.camera;
    glm::mat4 worldFromClip = cam.worldFromView * glm::inverse(clipFromViewPerspective(cam.yfov, cam.aspect, cam.znear, cam.zfar));
    glm::vec2 centre = glm::floor(pixel) + 0.5f;
    glm::vec2 ndc = centre / glm::vec2(float(frame.hdr.width), float(frame.hdr.height)) * 2.0f - 1.0f;
    glm::vec4 onRay = worldFromClip * glm::vec4(ndc, 0.5f, 1.0f);
    glm::vec3 eye(cam.worldFromView[3]);
    glm::vec3 direction = glm::vec3(onRay) / onRay.w - eye;
    return eye + direction * (-eye.y / direction.y);
}

// Where the ray from `from` through `through` meets the plane y = 0.
glm::vec3 hitFloor(const glm::vec3& from, const glm::vec3& through) {
    glm::vec3 d = through - from;
    return from + d * (-from.y / d.y);
}

// ---- goldens

void expectGolden(const std::string& sceneFile, const std::string& goldenName, std::vector<std::string> extra = {}) {
    RenderedFrame frame = renderSceneForTest(scene(sceneFile), kWidth, kHeight, goldenSettings(std::move(extra)));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, goldenName));
}

TEST(RenderImages, CornellBoxFinalMatchesGolden) { expectGolden("cornell_box.gltf", "cornell_box"); }
TEST(RenderImages, CornellBoxAlbedoMatchesGolden) {
    expectGolden("cornell_box.gltf", "cornell_box_albedo", {"render.debug_view=albedo"});
}
TEST(RenderImages, CornellBoxNormalMatchesGolden) {
    expectGolden("cornell_box.gltf", "cornell_box_normal", {"render.debug_view=normal"});
}
TEST(RenderImages, CornellBoxDepthMatchesGolden) {
    expectGolden("cornell_box.gltf", "cornell_box_depth", {"render.debug_view=depth"});
}
TEST(RenderImages, CourtyardMatchesGolden) { expectGolden("courtyard.gltf", "courtyard"); }
TEST(RenderImages, TexturedMaskMatchesGolden) { expectGolden("textured_mask.gltf", "textured_mask"); }
// Three camera-centred cascades pushed ahead, so that both inner borders cross the ground.
TEST(RenderImages, CourtyardCascadesMatchGolden) {
    expectGolden("courtyard.gltf", "courtyard_cascades",
                 {"lpv.mode=manual", "lpv.cascades=3", "lpv.extent=10", "lpv.view_offset=0.3"});
}
TEST(RenderImages, CornellBoxWithoutGiMatchesGolden) {
    expectGolden("cornell_box.gltf", "cornell_box_direct", {"gi.method=none"});
}

// Every gi.method on both scenes, small (160x120): gi_<scene>_<method> with '+' written as '_'.
// The shipped sky (turned on here: the default has no environment) carries its own sun disc and is
// as bright as the scenes' lights (the Cornell box is closed, so it is a pure fill light there): at
// a quarter of its radiance the direct light's shadows, the contact shadows and the bounce stay
// readable.
class GiMethodGolden : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(GiMethodGolden, MatchesGolden) {
    const auto& [sceneName, method] = GetParam();
    std::vector<std::string> settings = goldenSettings({"gi.method=" + method});
    settings.push_back("ambient.enabled=true");
    settings.push_back("ambient.intensity=0.25");
    RenderedFrame frame = renderSceneForTest(scene(sceneName + ".gltf"), 160, 120, settings);
    EXPECT_EQ(frame.validationMessages, 0u);
    std::string name = "gi_" + sceneName + "_" + method;
    std::replace(name.begin(), name.end(), '+', '_');
    EXPECT_TRUE(matchesGolden(frame.display, name));
}

INSTANTIATE_TEST_SUITE_P(RenderImages, GiMethodGolden,
                         ::testing::Combine(::testing::Values("cornell_box", "courtyard"),
                                            ::testing::Values("none", "ambient", "ssao", "ssdo", "lpv", "lpv+ssao",
                                                              "lpv+ssdo", "lpv+ssdo+bentcone", "radiance_hints")),
                         [](const auto& info) {
                             std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
                             std::replace(name.begin(), name.end(), '+', '_');
                             return name;
                         });

// Every tone-mapping operator on the Cornell box (160x120, the default GI): tonemap_<operator>.
// The per-pixel check against the CPU formula is tests/test_tonemap_gpu.cpp; these keep the
// whole pipeline's picture for each.
class ToneOperatorGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(ToneOperatorGolden, MatchesGolden) {
    RenderedFrame frame = renderSceneForTest(scene("cornell_box.gltf"), 160, 120, goldenSettings({"tonemap.operator=" + GetParam()}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "tonemap_" + GetParam()));
}

INSTANTIATE_TEST_SUITE_P(RenderImages, ToneOperatorGolden, ::testing::ValuesIn(tonemapOperatorNames()),
                         [](const auto& info) { return info.param; });

TEST(RenderImages, CornellBoxBloomMatchesGolden) {
    RenderedFrame frame = renderSceneForTest(scene("cornell_box.gltf"), 160, 120,
                                             goldenSettings({"post.bloom=true", "post.bloom_threshold=0.6", "post.bloom_intensity=0.8"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "post_bloom"));
}

TEST(RenderImages, CornellBoxColorGradingMatchesGolden) {
    const std::string luts = std::string(LPV_TEST_DATA_DIR) + "/luts/";
    RenderedFrame frame = renderSceneForTest(
        scene("cornell_box.gltf"), 160, 120,
        goldenSettings({"post.grading=true", "post.grading_lut=" + luts + "sepia_contrast.cube", "post.grading_lut_b=" + luts + "affine_warm.cube",
                        "post.grading_blend=0.3", "post.levels_gamma=1.3"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "post_grading"));
}

TEST(RenderImages, CornellBoxFxaaMatchesGolden) {
    RenderedFrame frame = renderSceneForTest(scene("cornell_box.gltf"), 160, 120, goldenSettings({"post.fxaa=true"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "post_fxaa"));
}

TEST(RenderImages, CornellBoxAoViewMatchesGolden) {
    RenderedFrame frame = renderSceneForTest(scene("cornell_box.gltf"), 160, 120,
                                             goldenSettings({"gi.method=ssdo", "render.debug_view=ao"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "gi_cornell_box_ao_view"));
}
TEST(RenderImages, CornellBoxBentNormalViewMatchesGolden) {
    RenderedFrame frame = renderSceneForTest(scene("cornell_box.gltf"), 160, 120,
                                             goldenSettings({"gi.method=ssdo", "render.debug_view=bent_normal"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    EXPECT_TRUE(matchesGolden(frame.display, "gi_cornell_box_bent_normal_view"));
}

// ---- the Cornell box (scripts/gen_scenes.py: red wall at x = -0.275, green wall at x = 0.278,
// floor y = 0, ceiling y = 0.5488, spot light at (0, 0.5388, -0.2796) pointing straight down)

class CornellBox : public ::testing::Test {
protected:
    // One render shared by the suite's tests; a failure to render fails each of them.
    static void SetUpTestSuite() {
        try {
            frame_ = new RenderedFrame(renderSceneForTest(scene("cornell_box.gltf"), kWidth, kHeight, goldenSettings()));
        } catch (const std::exception& e) {
            renderError_ = e.what();
        }
    }
    static void TearDownTestSuite() {
        delete frame_;
        frame_ = nullptr;
    }
    void SetUp() override { ASSERT_NE(frame_, nullptr) << "rendering the Cornell box failed: " << renderError_; }
    static glm::vec2 pixelOf(const glm::vec3& p) { return projectWorldPoint(*frame_, p).pixel; }
    static RenderedFrame* frame_;
    static std::string renderError_;

    // Points on the surfaces, derived from the scene's construction (see above).
    const glm::vec3 redWall{-0.2745f, 0.2f, -0.28f}, greenWall{0.278f, 0.2f, -0.28f};
    const glm::vec3 ceiling{0.0f, 0.5488f, -0.45f};
    // Open floor near the spot, between the blocks and seen past the short block's left corner.
    const glm::vec3 openFloor{-0.06f, 0.0f, -0.2f};
    // Beside the short block on the side away from the light: the segment to the light passes
    // through the block at about 0.12 m height (block top 0.165 m).
    const glm::vec3 shadowedFloor{0.2f, 0.0f, -0.085f};
};
RenderedFrame* CornellBox::frame_ = nullptr;
std::string CornellBox::renderError_;

TEST_F(CornellBox, RendersWithoutValidationMessages) { EXPECT_EQ(frame_->validationMessages, 0u); }

TEST_F(CornellBox, SamplePointsShowTheirSurfaces) {
    EXPECT_TRUE(showsSurface(*frame_, redWall, {1, 0, 0}));
    EXPECT_TRUE(showsSurface(*frame_, greenWall, {-1, 0, 0}));
    EXPECT_TRUE(showsSurface(*frame_, ceiling, {0, -1, 0}));
    EXPECT_TRUE(showsSurface(*frame_, openFloor, {0, 1, 0}));
    EXPECT_TRUE(showsSurface(*frame_, shadowedFloor, {0, 1, 0}));
}

TEST_F(CornellBox, LeftWallIsRedAndRightWallIsGreen) {
    glm::vec3 redAlbedo = meanRgb(frame_->albedo, pixelOf(redWall)), redRadiance = meanRgb(frame_->hdr, pixelOf(redWall));
    glm::vec3 greenAlbedo = meanRgb(frame_->albedo, pixelOf(greenWall));
    glm::vec3 greenRadiance = meanRgb(frame_->hdr, pixelOf(greenWall));
    // Albedo AOV: the glTF base colours (0.63, 0.065, 0.05) and (0.14, 0.45, 0.09).
    EXPECT_NEAR(redAlbedo.r, 0.63f, 0.01f);
    EXPECT_NEAR(greenAlbedo.g, 0.45f, 0.01f);
    EXPECT_GT(redAlbedo.r, 5.0f * std::max(redAlbedo.g, redAlbedo.b));
    EXPECT_GT(greenAlbedo.g, 3.0f * std::max(greenAlbedo.r, greenAlbedo.b));
    // Both points are inside the spot's inner cone, so the lit radiance keeps the hue.
    EXPECT_GT(redRadiance.r, 0.0f);
    EXPECT_GT(redRadiance.r, 3.0f * std::max(redRadiance.g, redRadiance.b));
    EXPECT_GT(greenRadiance.g, 2.0f * std::max(greenRadiance.r, greenRadiance.b));
}

TEST_F(CornellBox, FloorUnderTheSpotIsBrighterThanTheCeiling) {
    // The spot points straight down: the ceiling gets no direct light at all (its indirect light
    // is the GI's business).
    glm::vec3 floor = meanRgb(frame_->direct, pixelOf(openFloor)), top = meanRgb(frame_->direct, pixelOf(ceiling));
    EXPECT_GT(floor.g, 0.1f);
    EXPECT_LT(top.g, 0.01f * floor.g);
}

TEST_F(CornellBox, ShadowBesideTheShortBlockIsDarkerThanOpenFloor) {
    glm::vec3 openAlbedo = meanRgb(frame_->albedo, pixelOf(openFloor));
    glm::vec3 shadowAlbedo = meanRgb(frame_->albedo, pixelOf(shadowedFloor));
    EXPECT_NEAR(openAlbedo.g, shadowAlbedo.g, 0.01f);  // same white floor: the difference is light
    // Direct light: the shadow holds indirect light from the walls, as it should.
    float open = meanRgb(frame_->direct, pixelOf(openFloor)).g, shadow = meanRgb(frame_->direct, pixelOf(shadowedFloor)).g;
    EXPECT_LT(shadow, 0.1f * open);
}

// ---- textured_mask (scripts/gen_scenes.py): a leaf-textured quad x in [-0.8, 0.8],
// y in [0.3, 1.9] at z = 0 with a round hole of radius 0.35 m centred at (0, 1.1, 0); the back
// wall (albedo 0.8) at z = -2.5; a 60 cd spot at (1.5, 3.2, 3) aimed at (0, 0.6, -1.2).

const glm::vec3 kHoleCentre{0.0f, 1.1f, 0.0f}, kOnLeaf{0.55f, 1.1f, 0.0f};
const glm::vec3 kMaskSpotPosition{1.5f, 3.2f, 3.0f};

TEST(TexturedMask, CutOutShowsTheBackWallThroughTheQuad) {
    RenderedFrame frame = renderSceneForTest(scene("textured_mask.gltf"), kWidth, kHeight, goldenSettings());
    EXPECT_EQ(frame.validationMessages, 0u);
    glm::vec3 eye = glm::vec3(frame.camera.worldFromView[3]);
    glm::vec3 wallBehindHole = eye + (kHoleCentre - eye) * ((-2.5f - eye.z) / (kHoleCentre.z - eye.z));
    ASSERT_TRUE(showsSurface(frame, wallBehindHole, {0, 0, 1}));
    ASSERT_TRUE(showsSurface(frame, kOnLeaf, {0, 0, 1}));

    glm::vec3 wall = meanRgb(frame.albedo, projectWorldPoint(frame, kHoleCentre).pixel);
    glm::vec3 leaf = meanRgb(frame.albedo, projectWorldPoint(frame, kOnLeaf).pixel);
    EXPECT_NEAR(wall.r, 0.8f, 0.01f);
    EXPECT_NEAR(wall.g, 0.8f, 0.01f);
    // leaf_mask.png is sRGB (60, 140, 50) where opaque.
    EXPECT_NEAR(leaf.r, srgbToLinear(60.0f / 255.0f), 0.01f);
    EXPECT_NEAR(leaf.g, srgbToLinear(140.0f / 255.0f), 0.01f);
    EXPECT_NEAR(leaf.b, srgbToLinear(50.0f / 255.0f), 0.01f);
}

TEST(TexturedMask, ShadowOfTheQuadHasTheHolesLightSpot) {
    // Seen from the default camera the quad hides its own shadow; look straight down on it
    // from above, through a copy of the scene with one more camera.
    glm::vec3 litThroughHole = hitFloor(kMaskSpotPosition, kHoleCentre);
    glm::vec3 shadowOfLeaf = hitFloor(kMaskSpotPosition, kOnLeaf);
    TestCamera above{.eye = glm::vec3(litThroughHole.x, 3.0f, litThroughHole.z), .forward = {0, -1, 0}, .up = {0, 0, -1}};
    std::filesystem::path copy = copySceneWithExtraCamera(scene("textured_mask.gltf"),
                                                          scratchDirectory("textured_mask_above"), above);
    RenderedFrame frame = renderSceneForTest(copy.string(), kWidth, kHeight, goldenSettings({"render.camera=1"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    ASSERT_TRUE(showsSurface(frame, litThroughHole, {0, 1, 0}));
    ASSERT_TRUE(showsSurface(frame, shadowOfLeaf, {0, 1, 0}));

    // Both floor points are well inside the spot's 30-degree inner cone, so through the hole
    // the floor gets the full E = I cos(theta) / d^2 and reflects E/pi per unit albedo.
    glm::vec3 toFloor = litThroughHole - kMaskSpotPosition;
    glm::vec3 spotAxis = glm::normalize(glm::vec3(0.0f, 0.6f, -1.2f) - kMaskSpotPosition);
    ASSERT_GT(glm::dot(glm::normalize(toFloor), spotAxis), std::cos(30.0f * kPi / 180.0f));
    float cosTheta = -toFloor.y / glm::length(toFloor);
    float expected = 60.0f * cosTheta / glm::dot(toFloor, toFloor) / kPi;

    float lit = diffuseLightAt(frame, projectWorldPoint(frame, litThroughHole).pixel, 2);
    float shadow = diffuseLightAt(frame, projectWorldPoint(frame, shadowOfLeaf).pixel, 2);
    EXPECT_NEAR(lit, expected, 0.03f * expected);
    EXPECT_LT(shadow, 0.05f * lit);
}

// ---- absolute radiance on generated scenes: a 10 m square floor of albedo 0.5 (metallic 0,
// roughness 1: purely Lambertian) seen from straight above.

TestScene floorScene(TestLight light) {
    TestQuad floor{.corners = {glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5), glm::vec3(-5, 0, -5)},
                   .baseColor = glm::vec3(0.5f)};
    TestCamera camera{.eye = {0.0f, 3.0f, 0.0f}, .forward = {0, -1, 0}, .up = {0, 0, -1}, .yfov = 1.2f};
    return TestScene{.quads = {floor}, .lights = {light}, .cameras = {camera}};
}

TEST(AnalyticRadiance, DirectionalLightGivesAlbedoOverPiTimesIlluminance) {
    const float illuminance = 2.0f, albedo = 0.5f;
    TestLight sun{.type = LightType::Directional, .direction = {0, -1, 0}, .intensity = illuminance};
    std::filesystem::path file = writeTestScene(scratchDirectory("analytic_sun"), "sun", floorScene(sun));
    RenderedFrame frame = renderSceneForTest(file.string(), 160, 120, {"shadow.resolution=512"});
    EXPECT_EQ(frame.validationMessages, 0u);
    const float expected = albedo / kPi * illuminance;
    // Every pixel sees the floor under the same sun: check a grid across the whole image.
    for (uint32_t y = 5; y < frame.hdr.height; y += 22) {
        for (uint32_t x = 5; x < frame.hdr.width; x += 30) {
            glm::vec3 radiance = meanRgb(frame.direct, glm::vec2(x, y), 0);
            EXPECT_NEAR(radiance.r, expected, 0.01f * expected) << "pixel " << x << ", " << y;
            EXPECT_NEAR(radiance.b, expected, 0.01f * expected) << "pixel " << x << ", " << y;
        }
    }
}

TEST(AnalyticRadiance, SpotLightFollowsInverseSquareAndCosine) {
    const float intensity = 3.0f, height = 1.5f, albedo = 0.5f, inner = 0.5f, outer = 0.7f;
    TestLight spot{.type = LightType::Spot, .position = {0.0f, height, 0.0f}, .direction = {0, -1, 0},
                   .intensity = intensity, .innerConeAngle = inner, .outerConeAngle = outer};
    std::filesystem::path file = writeTestScene(scratchDirectory("analytic_spot"), "spot", floorScene(spot));
    RenderedFrame frame = renderSceneForTest(file.string(), 160, 120, {"shadow.resolution=512"});
    EXPECT_EQ(frame.validationMessages, 0u);

    // Straight below: E = I / d^2. At angle theta off the axis (inside the inner cone):
    // distance d / cos(theta) and incidence cos(theta), so E = I cos^3(theta) / d^2.
    for (float theta : {0.0f, 0.2f, 0.45f}) {
        glm::vec3 aimed(height * std::tan(theta), 0.0f, 0.0f);
        ASSERT_TRUE(showsSurface(frame, aimed, {0, 1, 0}));
        glm::vec2 pixel = projectWorldPoint(frame, aimed).pixel;
        glm::vec3 point = floorPointAtPixelCentre(frame, pixel);  // where the pixel was shaded
        float cosTheta = height / glm::length(point - spot.position);
        float expected = albedo / kPi * intensity * std::pow(cosTheta, 3.0f) / (height * height);
        glm::vec3 radiance = meanRgb(frame.direct, pixel, 0);
        EXPECT_NEAR(radiance.g, expected, 0.01f * expected) << "theta " << theta;
    }
    // Outside the outer cone the spot gives nothing.
    glm::vec3 outside(height * std::tan(outer + 0.1f), 0.0f, 0.0f);
    ASSERT_TRUE(showsSurface(frame, outside, {0, 1, 0}));
    EXPECT_EQ(meanRgb(frame.direct, projectWorldPoint(frame, outside).pixel, 0).g, 0.0f);
}

// ---- points_and_lines (scripts/gen_test_data.py): red POINTS on a grid in z = 0, a green
// LINE_LOOP, blue LINES along the grid's diagonals, all without normals; a white LINE_STRIP with
// normal +Z at z = 0.5. No camera and no lights: the CLI's fitted camera and default sun
// (elevation 55 deg, azimuth 30 deg, 5 lux).

// The brightest pixel of channel c in the 3x3 window around the pixel holding `point` (a
// one-pixel line covers a pixel whose centre is within half a pixel of it, not always the
// pixel the point falls in).
glm::vec3 brightestNear(const HostImage& image, glm::vec2 point, int c) {
    glm::vec3 best(0.0f);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            glm::vec3 v = meanRgb(image, point + glm::vec2(dx, dy), 0);
            if (v[c] > best[c]) best = v;
        }
    return best;
}

TEST(PointsAndLines, DrawnOnePixelWideUnlitOrLitAndKeptOutOfTheLpv) {
    RenderedFrame frame = renderSceneForTest(std::string(LPV_TEST_DATA_DIR) + "/gltf/points_and_lines.gltf", kWidth, kHeight,
                                             goldenSettings({"gi.method=lpv"}));
    EXPECT_EQ(frame.validationMessages, 0u);
    // Unlit points show their base colour exactly, one pixel each (away from the diagonals and
    // the strip in front of the middle rows).
    int checked = 0;
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i) {
            if (i == j || i + j == 8 || j == 4 || j == 5) continue;
            ProjectedPoint p = projectWorldPoint(frame, glm::vec3(-1.0f + 0.25f * i, -1.0f + 0.25f * j, 0.0f));
            ASSERT_TRUE(p.onScreen);
            glm::vec3 hdr = brightestNear(frame.hdr, p.pixel, 0);  // a point on a pixel edge may land either side
            EXPECT_NEAR(hdr.r, 1.0f, 2e-3f) << i << ", " << j;
            EXPECT_NEAR(hdr.g + hdr.b, 0.0f, 1e-6f) << i << ", " << j;
            ++checked;
        }
    EXPECT_EQ(checked, 49);
    // The unlit loop and diagonals show theirs.
    EXPECT_NEAR(brightestNear(frame.hdr, projectWorldPoint(frame, {0.0f, -1.2f, 0.0f}).pixel, 1).g, 1.0f, 2e-3f);
    EXPECT_NEAR(brightestNear(frame.hdr, projectWorldPoint(frame, {-0.6f, -0.6f, 0.0f}).pixel, 2).b, 1.0f, 2e-3f);
    // The strip has normals, so it is lit: Lambertian albedo 1 under the sun, E / pi with
    // E = 5 lux * cos(55 deg) cos(30 deg) (n = +Z); nothing shadows it (points and lines are
    // not in the shadow maps).
    const float expected = 5.0f * std::cos(glm::radians(55.0f)) * std::cos(glm::radians(30.0f)) / kPi;
    glm::vec3 strip = brightestNear(frame.hdr, projectWorldPoint(frame, {-0.75f, 0.1f, 0.5f}).pixel, 0);
    EXPECT_NEAR(strip.r, expected, 0.01f * expected);
    EXPECT_NEAR(strip.b, expected, 0.01f * expected);
    // Kept out of the RSMs and the geometry volume: the LPV has no light to carry.
    float indirect = 0.0f;
    for (float v : frame.indirect.pixels) indirect = std::max(indirect, v);
    EXPECT_EQ(indirect, 0.0f);
    float lit = 0.0f;
    for (float v : frame.hdr.pixels) lit += v;
    EXPECT_GT(lit, 0.0f);
}

}  // namespace
}  // namespace lpv::test
