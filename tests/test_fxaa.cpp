// FXAA (shaders/shared/fxaa.h, src/passes/fxaa_pass): its oracles on synthetic images (flat and
// low-contrast pixels untouched, a straight edge kept nearly sharp, an aliased slanted edge moved
// towards its true pixel coverage), and the GPU pass against the CPU reference on every pixel.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "color/fxaa.h"
#include "config/config.h"
#include "render_test_util.h"

namespace lpv::test {
namespace {

constexpr gpu::FxaaParams kDefaults{.width = 0, .height = 0, .edgeThreshold = 0.166f, .edgeThresholdMin = 0.0833f, .subpixel = 0.75f};

// A grey image where `value(x, y)` gives each pixel's grey level.
template <typename F>
std::vector<float> greyImage(uint32_t width, uint32_t height, F value) {
    std::vector<float> rgba(size_t(width) * height * 4, 1.0f);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) rgba[(size_t(y) * width + x) * 4 + size_t(c)] = value(x, y);
    return rgba;
}

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); i += 4) sum += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(sum / double(a.size() / 4));
}

TEST(FxaaReference, FlatAndLowContrastPixelsAreUntouched) {
    const std::vector<float> flat = greyImage(16, 16, [](uint32_t, uint32_t) { return 0.4f; });
    EXPECT_EQ(fxaaImage(flat, 16, 16, kDefaults), flat);
    // A gentle gradient: every step below the threshold.
    const std::vector<float> gradient = greyImage(32, 8, [](uint32_t x, uint32_t) { return 0.2f + 0.01f * float(x); });
    EXPECT_EQ(fxaaImage(gradient, 32, 8, kDefaults), gradient);
}

TEST(FxaaReference, AStraightEdgeStaysNearlySharp) {
    const std::vector<float> edge = greyImage(32, 32, [](uint32_t x, uint32_t) { return x < 16 ? 0.0f : 1.0f; });
    const std::vector<float> result = fxaaImage(edge, 32, 32, kDefaults);
    for (uint32_t y = 4; y < 28; ++y) {
        for (uint32_t x = 0; x < 32; ++x) {
            const float before = edge[(size_t(y) * 32 + x) * 4], after = result[(size_t(y) * 32 + x) * 4];
            // Only the two columns at the edge move, by the sub-pixel amount (1/3 contrast: 0.05).
            if (x == 15 || x == 16) EXPECT_NEAR(after, before, 0.06f) << x << "," << y;
            else EXPECT_EQ(after, before) << x << "," << y;
        }
    }
}

// A half-plane whose edge has slope 1/5, drawn aliased (each pixel black or white by its centre):
// its true pixel coverage is the area below the line. FXAA's blend along the stair steps brings
// the image closer to the coverage, also with the sub-pixel blend off.
TEST(FxaaReference, ASlantedAliasedEdgeMovesTowardsItsTrueCoverage) {
    const uint32_t size = 64;
    auto lineY = [](double x) { return 20.0 + x / 5.0; };
    const std::vector<float> aliased = greyImage(size, size, [&](uint32_t x, uint32_t y) {
        return double(y) + 0.5 > lineY(double(x) + 0.5) ? 1.0f : 0.0f;
    });
    const std::vector<float> coverage = greyImage(size, size, [&](uint32_t x, uint32_t y) {
        double covered = 0.0;  // 16 x 16 samples per pixel
        for (int sy = 0; sy < 16; ++sy)
            for (int sx = 0; sx < 16; ++sx)
                covered += double(y) + (sy + 0.5) / 16.0 > lineY(double(x) + (sx + 0.5) / 16.0) ? 1.0 : 0.0;
        return float(covered / 256.0);
    });
    const double before = rmse(aliased, coverage);
    const double after = rmse(fxaaImage(aliased, size, size, kDefaults), coverage);
    EXPECT_LT(after, 0.5 * before) << "RMSE against the coverage: " << before << " aliased, " << after << " with FXAA";
    gpu::FxaaParams edgeOnly = kDefaults;
    edgeOnly.subpixel = 0.0f;
    const double withoutSubpixel = rmse(fxaaImage(aliased, size, size, edgeOnly), coverage);
    EXPECT_LT(withoutSubpixel, 0.5 * before) << "the edge blend alone must help too: " << withoutSubpixel;
}

class Fxaa : public GpuSuite {};

TEST_F(Fxaa, MatchesTheCpuReferenceOnEveryPixel) {
    const auto plainBox = makeCornellBoxRenderer(*ctx_, 96, 72);
    plainBox->renderer->renderFrame(false);
    const HostImage plain = plainBox->renderer->readback("display");
    for (const std::vector<std::string>& variant : std::vector<std::vector<std::string>>{
             {"post.fxaa=true"}, {"post.fxaa=true", "post.fxaa_edge_threshold=0.08", "post.fxaa_edge_threshold_min=0.02", "post.fxaa_subpixel=1"}}) {
        SCOPED_TRACE(variant.back());
        const auto box = makeCornellBoxRenderer(*ctx_, 96, 72, variant);
        Renderer& renderer = *box->renderer;
        renderer.renderFrame(false);
        const HostImage antialiased = renderer.readback("display");
        const auto& timed = renderer.timer().lastFrame();
        EXPECT_TRUE(std::any_of(timed.begin(), timed.end(), [](const auto& pass) { return pass.first == "fxaa"; }));
        const std::vector<float> expected = fxaaImage(plain.pixels, plain.width, plain.height, renderer.fxaaParams());
        size_t offByALevel = 0, changed = 0;
        double worst = 0.0;
        for (size_t i = 0; i < expected.size(); ++i) {
            if (i % 4 == 3) continue;
            const double difference = std::fabs(antialiased.pixels[i] - std::round(expected[i] * 255.0f) / 255.0);
            worst = std::max(worst, difference);
            if (difference > 1e-6) ++offByALevel;
            if (std::fabs(antialiased.pixels[i] - plain.pixels[i]) > 0.5 / 255.0) ++changed;
        }
        EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "largest difference " << worst * 255.0 << " / 255";
        EXPECT_LE(offByALevel, expected.size() / 100) << offByALevel << " channels off by one level";
        EXPECT_GT(changed, 100u) << "FXAA changed nothing: the box's edges are aliased";
        EXPECT_LT(changed, expected.size() / 2) << "FXAA changed most of the frame: it must touch edges only";
    }
}

}  // namespace
}  // namespace lpv::test
