// Film grain (src/passes/film_grain_pass, shaders/film_grain.comp.glsl): the GPU's grain against
// the shared CPU formula on every pixel, the noise's statistics, and its contract: a fixed seed
// repeats, seed 0 changes every frame, strength 0 and the debug views are left alone.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "color/color.h"
#include "config/config.h"
#include "render_test_util.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

TEST(FilmGrainFormula, OffsetsAreUniformAndZeroMean) {
    const float strength = 0.1f;
    double sum = 0.0, squares = 0.0, lowest = 1.0, highest = -1.0;
    const int side = 256;
    for (uint32_t y = 0; y < side; ++y) {
        for (uint32_t x = 0; x < side; ++x) {
            const double o = gpu::grainOffset(x, y, 12345u, strength);
            sum += o;
            squares += o * o;
            lowest = std::min(lowest, o);
            highest = std::max(highest, o);
        }
    }
    const double n = double(side) * side, mean = sum / n, deviation = std::sqrt(squares / n - mean * mean);
    EXPECT_LT(std::fabs(mean), 0.01 * strength);
    EXPECT_NEAR(deviation, strength / std::sqrt(3.0), 0.01 * strength);  // uniform on [-s, s)
    EXPECT_GE(lowest, -strength);
    EXPECT_LT(highest, strength);
    EXPECT_GT(highest - lowest, 1.99 * strength);
    // Neighbours and seeds decorrelate.
    EXPECT_NE(gpu::grainHash(10, 10, 1), gpu::grainHash(11, 10, 1));
    EXPECT_NE(gpu::grainHash(10, 10, 1), gpu::grainHash(10, 10, 2));
    const gpu::vec3 clamped = gpu::applyFilmGrain(gpu::vec3(0.98f, 0.5f, 0.01f), 0.05f);
    EXPECT_FLOAT_EQ(clamped.x, 1.0f);
    EXPECT_FLOAT_EQ(clamped.y, 0.55f);
    EXPECT_FLOAT_EQ(gpu::applyFilmGrain(gpu::vec3(0.01f), -0.05f).z, 0.0f);
}

class FilmGrain : public GpuSuite {
protected:
    std::vector<std::vector<float>> render(const std::vector<std::string>& overrides, int frames = 1) {
        const auto box = makeCornellBoxRenderer(*ctx_, 64, 48, overrides);
        Renderer& renderer = *box->renderer;
        const Config& config = box->config;
        std::vector<std::vector<float>> displays;
        for (int f = 0; f < frames; ++f) {
            renderer.renderFrame(false);
            displays.push_back(renderer.readback("display").pixels);
            const auto& timed = renderer.timer().lastFrame();
            EXPECT_EQ(std::any_of(timed.begin(), timed.end(), [](const auto& pass) { return pass.first == "film_grain"; }),
                      config.grain && config.debugView == "final");
        }
        return displays;
    }
};

TEST_F(FilmGrain, MatchesTheCpuFormulaOnEveryPixel) {
    const std::vector<float> plain = render({}).front();
    const std::vector<float> grained = render({"post.grain=true", "post.grain_strength=0.1", "post.grain_seed=77"}).front();
    size_t offByALevel = 0, changed = 0;
    for (uint32_t y = 0; y < 48; ++y) {
        for (uint32_t x = 0; x < 64; ++x) {
            const size_t i = (size_t(y) * 64 + x) * 4;
            const float offset = gpu::grainOffset(x, y, 77u, 0.1f);
            const gpu::vec3 expected = gpu::applyFilmGrain(gpu::vec3(plain[i], plain[i + 1], plain[i + 2]), offset);
            for (int c = 0; c < 3; ++c) {
                const double difference = std::fabs(grained[i + size_t(c)] - std::round(expected[c] * 255.0f) / 255.0);
                ASSERT_LE(difference, 1.0 / 255.0 + 1e-6) << "pixel " << x << "," << y << " channel " << c;
                if (difference > 1e-6) ++offByALevel;
                if (grained[i + size_t(c)] != plain[i + size_t(c)]) ++changed;
            }
            EXPECT_EQ(grained[i + 3], plain[i + 3]);  // alpha untouched
        }
    }
    EXPECT_LE(offByALevel, size_t(64 * 48 * 3 / 100));
    EXPECT_GT(changed, size_t(64 * 48 * 3 / 2));  // it is grain, not a no-op
}

TEST_F(FilmGrain, FixedSeedRepeatsSeedZeroChangesEveryFrameAndStrengthZeroIsANoOp) {
    const std::vector<float> plain = render({}).front();
    const auto fixed = render({"post.grain=true", "post.grain_seed=5"}, 2);
    EXPECT_EQ(fixed[0], fixed[1]);
    EXPECT_EQ(render({"post.grain=true", "post.grain_seed=5"}).front(), fixed[0]);
    EXPECT_NE(fixed[0], plain);
    const auto moving = render({"post.grain=true", "post.grain_seed=0"}, 2);
    EXPECT_NE(moving[0], moving[1]);
    EXPECT_EQ(render({"post.grain=true", "post.grain_strength=0"}).front(), plain);
    // Debug views show the buffers as they are.
    EXPECT_EQ(render({"post.grain=true", "render.debug_view=albedo"}).front(), render({"render.debug_view=albedo"}).front());
}

}  // namespace
}  // namespace lpv::test
