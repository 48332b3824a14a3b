// The SH ambient light, SSAO, SSDO and bent cones in the frame (renderer/screen_space_gi,
// docs/SSDO.md "Composition order"), with the validation layer on: closed-form radiance under a
// constant environment, and the facts each method must show in the Cornell box (contact
// occlusion in the corners, colour bleeding from the walls, the bent cone's effect and bound).
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/image_io.h"
#include "lpv/specular_environment.h"
#include "render_test_util.h"

namespace lpv::test {
namespace {

std::string scene(const std::string& file) { return std::string(LPV_SCENES_DIR) + "/" + file; }

// A lat-long environment of constant radiance L (32x16, RGB).
std::filesystem::path writeConstantEnvironment(const std::filesystem::path& dir, float radiance) {
    std::vector<float> rgb(32 * 16 * 3, radiance);
    std::filesystem::path path = dir / "constant.exr";
    writeExr(path.string(), 32, 16, rgb.data(), 3);
    return path;
}

// Mean of channel c of a 3-channel image over the pixels of `region` (x0, y0, x1, y1 exclusive).
float regionMean(const HostImage& image, glm::ivec4 region, int c) {
    double sum = 0.0;
    int n = 0;
    for (int y = region.y; y < region.w; ++y)
        for (int x = region.x; x < region.z; ++x, ++n) sum += image.pixels[(size_t(y) * image.width + x) * image.channels + c];
    return float(sum / n);
}

double imageSum(const HostImage& image) {
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    return sum;
}

// ---- a 10 m white floor (albedo 0.5, Lambertian) seen from 3 m above under a constant sky of
// radiance L, no direct light: every method's indirect radiance has a closed form there.

class ConstantSky : public ::testing::Test {
protected:
    static constexpr float kRadiance = 0.5f, kAlbedo = 0.5f;
    RenderedFrame render(const std::string& method, float metallic = 0.0f, float roughness = 1.0f) {
        std::filesystem::path dir = scratchDirectory("constant_sky_" + std::to_string(counter_++));
        TestQuad floor{.corners = {glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5), glm::vec3(-5, 0, -5)},
                       .baseColor = glm::vec3(kAlbedo),
                       .metallic = metallic,
                       .roughness = roughness};
        TestLight dark{.type = LightType::Directional, .direction = {0, -1, 0}, .intensity = 0.0f};
        TestCamera camera{.eye = {0.0f, 3.0f, 0.0f}, .forward = {0, -1, 0}, .up = {0, 0, -1}, .yfov = 1.2f};
        std::filesystem::path file = writeTestScene(dir, "floor", TestScene{.quads = {floor}, .lights = {dark}, .cameras = {camera}});
        std::filesystem::path sky = writeConstantEnvironment(dir, kRadiance);
        return renderSceneForTest(file.string(), 160, 120,
                                  {"shadow.resolution=256", "gi.method=" + method, "ambient.enabled=true",
                                   "ambient.environment=" + sky.string()});
    }
    // The indirect radiance over the inner image (away from the border, where screen-space
    // samples leave the image).
    static float innerMean(const HostImage& image, int c) { return regionMean(image, {20, 20, 140, 100}, c); }
    int counter_ = 0;
};

TEST_F(ConstantSky, AmbientGivesAlbedoTimesRadiance) {
    RenderedFrame frame = render("ambient");
    EXPECT_EQ(frame.validationMessages, 0u);
    // E = pi L (the SH9 projection of a constant is exact to 2e-4), radiance albedo / pi * E;
    // RGBA16F light and radiance buffers add about 1e-3 relative.
    const float expected = kAlbedo * kRadiance;
    for (uint32_t y = 4; y < 120; y += 23)
        for (uint32_t x = 4; x < 160; x += 31)
            EXPECT_NEAR(meanRgb(frame.indirect, glm::vec2(x, y), 0).g, expected, 0.005f * expected) << x << ", " << y;
}

// A constant sky prefilters to itself at every roughness, so a metal floor's environment
// reflection is exactly base colour * L * E(n.v, roughness), E the specular albedo table the
// GPU reads (CPU lookup at each pixel's n.v from the frame's camera): a mirror gives base * L
// everywhere. Half-float buffers and the table's 16-bit texels allow 0.5 %.
TEST_F(ConstantSky, AMetalFloorReflectsTheSkyTimesItsSpecularAlbedo) {
    const std::vector<float> table = specularAlbedoTable();
    for (float roughness : {0.0f, 0.5f, 0.8f}) {
        RenderedFrame frame = render("ambient", 1.0f, roughness);
        EXPECT_EQ(frame.validationMessages, 0u);
        for (uint32_t y = 6; y < 120; y += 19)
            for (uint32_t x = 6; x < 160; x += 29) {
                // The camera looks straight down (yfov 1.2): n.v is the cosine of the pixel ray's
                // angle to the view axis.
                float tanHalf = std::tan(0.6f);
                glm::vec2 ndc((x + 0.5f) / 80.0f - 1.0f, (y + 0.5f) / 60.0f - 1.0f);
                float cosView = 1.0f / std::sqrt(1.0f + glm::dot(ndc * tanHalf * glm::vec2(160.0f / 120.0f, 1.0f),
                                                                 ndc * tanHalf * glm::vec2(160.0f / 120.0f, 1.0f)));
                float expected = kAlbedo * kRadiance *
                                 specularAlbedoLookup(table, kSpecularAlbedoTableSize, cosView, roughness);
                EXPECT_NEAR(frame.indirect.pixels[(size_t(y) * 160 + x) * 3 + 1], expected, 0.005f * expected)
                    << "roughness " << roughness << " at " << x << ", " << y;
            }
    }
}

TEST_F(ConstantSky, OcclusionMethodsLeaveAnOpenFloorUnoccluded) {
    const float expected = kAlbedo * kRadiance;
    // SSAO: V = 1 on a plane, so exactly the ambient. SSDO gathers the constant sky over the
    // samples: per pixel within the cos(theta) stratification error 1/M = 1/8 at 16 samples, and
    // the blur averages the 16 interleaved patterns (measured 0.8 % low), asserted within 2 %.
    for (const auto& [method, tolerance] : std::vector<std::pair<std::string, float>>{{"ssao", 0.005f}, {"ssdo", 0.02f}}) {
        RenderedFrame frame = render(method);
        EXPECT_EQ(frame.validationMessages, 0u) << method;
        std::printf("%s on an open floor: indirect %.5f, expected %.5f\n", method.c_str(), innerMean(frame.indirect, 1), expected);
        EXPECT_NEAR(innerMean(frame.indirect, 1), expected, tolerance * expected) << method;
        EXPECT_NEAR(regionMean(frame.ao, {20, 20, 140, 100}, 0), 1.0f, 1e-3f) << method;
        EXPECT_NEAR(innerMean(frame.bentNormal, 1), 1.0f, 1e-3f) << method;  // the bent normal is +Y
        EXPECT_NEAR(innerMean(frame.ssdoBounce, 1), 0.0f, 1e-6f) << method;
    }
}

// ---- the Cornell box (scripts/gen_scenes.py: red wall x = -0.275, green wall x = 0.278, floor
// y = 0, back wall z = -0.5592), default SSDO settings (16 samples, r_max 0.5 m, blur on).

class CornellGi : public ::testing::Test {
protected:
    // One render per method (and extra setting), shared by the suite's tests.
    static const RenderedFrame& frame(const std::string& method, const std::string& extra = "") {
        auto found = frames_.find(method + " " + extra);
        if (found == frames_.end()) {
            // The sky (scenes/environments/sky.exr) lights these frames unless a test turns it off.
            std::vector<std::string> settings = {"shadow.resolution=512", "gi.method=" + method, "ambient.enabled=true"};
            std::istringstream words(extra);  // space-separated key=value settings
            for (std::string word; words >> word;) settings.push_back(word);
            found = frames_.emplace(method + " " + extra, renderSceneForTest(scene("cornell_box.gltf"), 320, 240, settings))
                        .first;
        }
        return found->second;
    }
    static void TearDownTestSuite() { frames_.clear(); }
    static glm::vec2 pixelOf(const RenderedFrame& f, const glm::vec3& p) { return projectWorldPoint(f, p).pixel; }
    // Indirect light at a point, per unit albedo (E / pi of the GI).
    static glm::vec3 indirectLight(const RenderedFrame& f, const glm::vec3& p) {
        return meanRgb(f.indirect, pixelOf(f, p)) / glm::max(meanRgb(f.albedo, pixelOf(f, p)), glm::vec3(1e-3f));
    }
    static std::map<std::string, RenderedFrame> frames_;

    // Floor points 2 cm from the red and green walls and from the back wall, and open floor
    // between the blocks. (Seen from the front, what lies behind a side wall projects outside the
    // box, onto the background: screen-space occlusion cannot see it. The back wall faces the
    // camera, so the corner with the floor is the one SSAO can darken.)
    const glm::vec3 floorByRedWall{-0.255f, 0.0f, -0.12f}, floorByGreenWall{0.258f, 0.0f, -0.2f};
    const glm::vec3 floorByBackWall{-0.24f, 0.0f, -0.54f};
    const glm::vec3 openFloor{-0.06f, 0.0f, -0.2f};
};
std::map<std::string, RenderedFrame> CornellGi::frames_;

TEST_F(CornellGi, SampleFloorPointsAreVisible) {
    const RenderedFrame& f = frame("ssao");
    EXPECT_EQ(f.validationMessages, 0u);
    EXPECT_TRUE(showsSurface(f, floorByRedWall, {0, 1, 0}));
    EXPECT_TRUE(showsSurface(f, floorByGreenWall, {0, 1, 0}));
    EXPECT_TRUE(showsSurface(f, floorByBackWall, {0, 1, 0}));
    EXPECT_TRUE(showsSurface(f, openFloor, {0, 1, 0}));
}

TEST_F(CornellGi, SsaoDarkensTheCornersRelativeToOpenFloor) {
    const RenderedFrame& f = frame("ssao");
    float corner = sampleScalar(f.ao, pixelOf(f, floorByBackWall)), open = sampleScalar(f.ao, pixelOf(f, openFloor));
    std::printf("ssao: V corner %.3f, open floor %.3f\n", corner, open);
    // 2 cm from a wall, the wall takes almost half of the samples (V(0) = 1/2 for a 90-degree
    // corner, docs/SSDO.md); the open floor still sees the blocks and walls within r_max = 0.5 m.
    EXPECT_LT(corner, 0.6f);
    EXPECT_LT(corner, open - 0.1f);
    // The occlusion multiplies the ambient: the indirect light follows V.
    EXPECT_LT(indirectLight(f, floorByBackWall).b, indirectLight(f, openFloor).b);
}

TEST_F(CornellGi, SsdoCarriesTheWallColoursOntoTheFloor) {
    const RenderedFrame& ssdo = frame("ssdo");
    const RenderedFrame& ssao = frame("ssao");
    EXPECT_EQ(ssdo.validationMessages, 0u);
    glm::vec3 red = meanRgb(ssdo.ssdoBounce, pixelOf(ssdo, floorByRedWall), 2);
    glm::vec3 green = meanRgb(ssdo.ssdoBounce, pixelOf(ssdo, floorByGreenWall), 2);
    std::printf("ssdo bounce: by the red wall (%.4f, %.4f, %.4f), by the green wall (%.4f, %.4f, %.4f)\n", red.r, red.g,
                red.b, green.r, green.g, green.b);
    EXPECT_GT(red.r, 2.0f * red.g);
    EXPECT_GT(green.g, 1.5f * green.r);
    // With the ambient light off, the indirect light SSDO adds is the bounce alone: red by the red
    // wall, green by the green wall, and (SSAO has no bounce) nothing at all with SSAO.
    const RenderedFrame& bounceOnly = frame("ssdo", "ambient.enabled=false");
    glm::vec3 byRed = indirectLight(bounceOnly, floorByRedWall), byGreen = indirectLight(bounceOnly, floorByGreenWall);
    EXPECT_GT(byRed.r, 2.0f * byRed.g);
    EXPECT_GT(byGreen.g, 1.5f * byGreen.r);
    EXPECT_EQ(imageSum(frame("ssao", "ambient.enabled=false").indirect), 0.0);
    EXPECT_GT(imageSum(ssao.indirect), 0.0);
}

TEST_F(CornellGi, SsdoGathersTheLpvFromItsUnblockedDirections) {
    // lpv+ssdo with the ambient and the bounce off: the indirect light is the LPV's radiance
    // gathered by the unblocked samples alone. On open floor (few blockers within r_max) it must
    // come close to the LPV's own irradiance lookup; in the corner by the back wall, where the
    // wall blocks about half of the samples, it must lose more of it.
    const RenderedFrame& gathered = frame("lpv+ssdo", "ssdo.bounce_strength=0 ambient.enabled=false");
    const RenderedFrame& lookup = frame("lpv");
    EXPECT_EQ(gathered.validationMessages, 0u);
    auto luminance = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    float open = luminance(indirectLight(gathered, openFloor)) / luminance(indirectLight(lookup, openFloor));
    float corner = luminance(indirectLight(gathered, floorByBackWall)) / luminance(indirectLight(lookup, floorByBackWall));
    std::printf("lpv gather / lpv lookup: open floor %.3f, corner %.3f\n", open, corner);
    EXPECT_GT(open, 0.6f);
    EXPECT_LT(open, 1.15f);  // 16 samples of a smooth field, blurred: a few per cent of noise
    EXPECT_LT(corner, open - 0.1f);
}

TEST_F(CornellGi, BentConeChangesTheLookupWithinThePlainLookupsEnergy) {
    const RenderedFrame& cone = frame("lpv+ssdo+bentcone");
    const RenderedFrame& plain = frame("lpv+ssdo");
    EXPECT_EQ(cone.validationMessages, 0u);
    double coneSum = imageSum(cone.indirect), plainSum = imageSum(plain.indirect);
    double difference = 0.0;
    for (size_t i = 0; i < cone.indirect.pixels.size(); ++i)
        difference += std::abs(cone.indirect.pixels[i] - plain.indirect.pixels[i]);
    // Unoccluded lookups bound both: the LPV alone and the ambient alone (V = 1, the normal's
    // whole hemisphere), plus the same bounce.
    double unoccluded = imageSum(frame("lpv").indirect) + imageSum(frame("ambient").indirect) + imageSum(cone.ssdoBounce);
    std::printf("indirect sums: bent cone %.1f, plain %.1f, unoccluded bound %.1f; mean |difference| %.2f %%\n", coneSum,
                plainSum, unoccluded, 100.0 * difference / plainSum);
    EXPECT_GT(difference, 0.02 * plainSum);
    EXPECT_LE(coneSum, 1.01 * unoccluded);
    EXPECT_GT(coneSum, 0.5 * plainSum);
}

TEST_F(CornellGi, EveryMethodAddsOnlyIndirectLight) {
    // The direct light (hdr minus indirect) is the same whatever the method: occlusion never
    // touches the light pre-pass's buffer.
    const RenderedFrame& none = frame("none");
    for (const char* method : {"ssao", "ssdo", "lpv+ssdo+bentcone"}) {
        const RenderedFrame& f = frame(method);
        double worst = 0.0;
        for (size_t i = 0; i < none.hdr.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(f.direct.pixels[i] - none.hdr.pixels[i]) /
                                           std::max(1.0f, none.hdr.pixels[i])));
        // hdr - indirect carries both RGBA16F roundings (about 1e-3 of the larger value).
        EXPECT_LT(worst, 4e-3) << method;
    }
}

}  // namespace
}  // namespace lpv::test
