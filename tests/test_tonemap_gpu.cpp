// The tone-mapping pass on the GPU against the shared CPU formula (shaders/shared/color.h) for
// every operator, both display encodings and non-default parameters: each pixel of the frame's
// HDR image, mapped on the CPU with the frame's own exposure statistics, must give the 8-bit
// display pixel the GPU wrote. The Cornell box's pixels are the sweep of inputs: black, the
// walls' saturated colours, the spot's hot floor.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "color/color.h"
#include "config/config.h"
#include "render_test_util.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

class TonemapOnGpu : public GpuSuite {};

TEST_F(TonemapOnGpu, EveryOperatorMatchesTheCpuFormulaOnEveryPixel) {
    Config config;
    for (const char* o : {"render.width=64", "render.height=48", "gi.method=none"}) applyOverride(config, o);
    Scene scene = loadGltfScene(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf");
    addDefaultCameraAndLights(scene, config, 64.0f / 48.0f);
    Renderer renderer(*ctx_, scene, config);

    std::vector<std::vector<std::string>> variants;
    for (const std::string& name : tonemapOperatorNames()) variants.push_back({"tonemap.operator=" + name});
    variants.push_back({"tonemap.operator=reinhard", "tonemap.encoding=gamma22", "tonemap.saturation=0.5"});
    variants.push_back({"tonemap.operator=drago", "tonemap.drago_bias=0.7", "tonemap.display_max=180", "tonemap.encoding=gamma22"});
    variants.push_back({"tonemap.operator=reinhard_devlin", "tonemap.photoreceptor_intensity=1", "tonemap.photoreceptor_contrast=0.6",
                        "tonemap.photoreceptor_light_adaptation=0.4", "tonemap.photoreceptor_color_adaptation=0.5"});
    variants.push_back({"tonemap.operator=uncharted2", "tonemap.hable_shoulder_strength=0.22", "tonemap.hable_linear_strength=0.3",
                        "tonemap.hable_toe_numerator=0.01", "tonemap.hable_exposure_bias=1.5", "tonemap.white_point=6"});
    variants.push_back({"tonemap.operator=logarithmic", "tonemap.exposure_mode=manual", "tonemap.exposure_ev=1.5"});
    variants.push_back({"tonemap.operator=duiker", "tonemap.film_curve=" + std::string(LPV_TEST_DATA_DIR) + "/film_curve_sigmoid.txt"});

    for (const std::vector<std::string>& variant : variants) {
        Config next;
        for (const char* o : {"render.width=64", "render.height=48", "gi.method=none"}) applyOverride(next, o);
        std::string label;
        for (const std::string& o : variant) {
            applyOverride(next, o);
            label += o + " ";
        }
        SCOPED_TRACE(label);
        renderer.reconfigure(next);
        renderer.renderFrame(false);
        const HostImage hdr = renderer.readback("hdr");
        const HostImage display = renderer.readback("display");
        const gpu::LuminanceStats stats = renderer.luminanceStats();
        const gpu::ToneCurve curve = gpu::toneCurveFromParams(renderer.tonemapParams(), stats);
        ASSERT_EQ(curve.op, tonemapOperatorId(next.tonemapOperator));
        double worst = 0.0, sum = 0.0;
        size_t distinct = 0, offByALevel = 0;
        float previous = -1.0f;
        for (size_t p = 0; p < size_t(hdr.width) * hdr.height; ++p) {
            const gpu::vec3 radiance(hdr.pixels[3 * p], hdr.pixels[3 * p + 1], hdr.pixels[3 * p + 2]);
            const gpu::vec3 expected = tonemapPixel(radiance, stats.exposureScale, curve, renderer.filmCurve());
            for (int c = 0; c < 3; ++c) {
                const double got = display.pixels[4 * p + c];
                const double difference = std::fabs(got - double(std::round(expected[c] * 255.0f)) / 255.0);
                worst = std::max(worst, difference);
                if (difference > 1e-6) ++offByALevel;
                sum += got;
            }
            if (display.pixels[4 * p + 1] != previous) ++distinct;
            previous = display.pixels[4 * p + 1];
        }
        // The 8-bit rounding of a value within float noise of a half step may go either way, in
        // a few channels (lavapipe: none).
        EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "largest difference " << worst * 255.0 << " / 255";
        EXPECT_LE(offByALevel, size_t(hdr.width) * hdr.height * 3 / 100) << offByALevel << " channels off by one level";
        EXPECT_GT(sum, 0.0);       // something was drawn
        EXPECT_GT(distinct, 100u);  // and it is an image, not a flat fill
    }
}

struct LitPixels {
    std::vector<double> luminance;  // the pixels the exposure pass counts (Y >= delta; the background is black)
    double logAverage = 0.0;
};

LitPixels litPixels(const HostImage& hdr) {
    LitPixels lit;
    double logSum = 0.0;
    for (size_t p = 0; p < size_t(hdr.width) * hdr.height; ++p) {
        const double y = gpu::luminance(gpu::vec3(hdr.pixels[3 * p], hdr.pixels[3 * p + 1], hdr.pixels[3 * p + 2]));
        if (y < gpu::LOG_AVERAGE_DELTA) continue;
        lit.luminance.push_back(y);
        logSum += std::log(double(gpu::LOG_AVERAGE_DELTA) + y);
    }
    std::sort(lit.luminance.begin(), lit.luminance.end());
    lit.logAverage = lit.luminance.empty() ? 1.0 : std::exp(logSum / double(lit.luminance.size()));
    return lit;
}


// The histogram's 1 % and 99 % quantiles against the sorted luminances of the same pixels: the
// exact quantile lies in the bin whose centre the GPU reports, so they differ by at most half a
// bin (1/16 stop). The key of each mode follows from the statistics by its formula.
TEST_F(TonemapOnGpu, TrimmedRangeAndKeysMatchTheCpuOnTheFramesPixels) {
    for (const char* mode : {"fixed", "reinhard", "krawczyk"}) {
        SCOPED_TRACE(mode);
        const auto box = makeCornellBoxRenderer(*ctx_, 96, 72, {std::string("tonemap.key_mode=") + mode});
        Renderer& renderer = *box->renderer;
        renderer.renderFrame(false);
        const LitPixels lit = litPixels(renderer.readback("hdr"));
        const gpu::LuminanceStats stats = renderer.luminanceStats();
        ASSERT_GT(lit.luminance.size(), 1000u);
        const size_t n = lit.luminance.size(), trim = n / 100;
        const double low = lit.luminance[trim], high = lit.luminance[n - 1 - trim];
        const double halfBin = 0.5 / LUMINANCE_HISTOGRAM_BINS_PER_STOP + 1e-4;
        EXPECT_NEAR(std::log2(stats.trimmedMinLum), std::log2(low), halfBin) << stats.trimmedMinLum << " vs " << low;
        EXPECT_NEAR(std::log2(stats.trimmedMaxLum), std::log2(high), halfBin) << stats.trimmedMaxLum << " vs " << high;
        EXPECT_NEAR(stats.logAverage, lit.logAverage, 1e-4 * lit.logAverage);
        EXPECT_NEAR(stats.minLum, lit.luminance.front(), 1e-6);
        EXPECT_NEAR(stats.maxLum, lit.luminance.back(), 1e-5 * lit.luminance.back());
        const double expectedKey =
            std::string(mode) == "fixed"      ? 0.18
            : std::string(mode) == "reinhard" ? 0.18 * std::pow(4.0, (2.0 * std::log2(stats.logAverage) - std::log2(stats.trimmedMinLum) -
                                                                     std::log2(stats.trimmedMaxLum)) /
                                                                        (std::log2(stats.trimmedMaxLum) - std::log2(stats.trimmedMinLum)))
                                              : 1.03 - 2.0 / (2.0 + std::log10(stats.logAverage + 1.0));
        EXPECT_NEAR(stats.key, expectedKey, 1e-5);
        EXPECT_NEAR(stats.exposureScale, stats.key / stats.logAverage, 1e-5 * stats.exposureScale);
        EXPECT_EQ(stats.adaptedLuminance, stats.logAverage);  // adaptation is off
    }
}

// A step in the scene's brightness: with adaptation on and a fixed time step, the adapted
// luminance follows Y_a += (Y - Y_a)(1 - e^(-T / tau)), tau between the rods' and the cones'
// constants, frame by frame; the exposure scale is key / Y_a throughout.
TEST_F(TonemapOnGpu, AdaptationFollowsItsStepResponse) {
    const auto box = makeCornellBoxRenderer(*ctx_, 96, 72, {"tonemap.adaptation=true", "tonemap.adaptation_step_s=0.05",
                                                            "tonemap.adaptation_rod_s=0.8", "tonemap.adaptation_cone_s=0.1"});
    Renderer& renderer = *box->renderer;
    renderer.renderFrame(false);
    gpu::LuminanceStats stats = renderer.luminanceStats();
    EXPECT_EQ(stats.adaptedLuminance, stats.logAverage);  // the first frame starts adapted
    double adapted = stats.adaptedLuminance;
    const double before = stats.logAverage;
    for (Light& light : box->scene.lights) light.intensity *= 16.0f;
    double previousGap = 1e30;
    for (int frame = 0; frame < 8; ++frame) {
        renderer.renderFrame(false);
        stats = renderer.luminanceStats();
        const double rods = 0.04 / (0.04 + adapted);
        const double tau = rods * 0.8 + (1.0 - rods) * 0.1;
        adapted += (stats.logAverage - adapted) * (1.0 - std::exp(-0.05 / tau));
        EXPECT_NEAR(stats.adaptedLuminance, adapted, 1e-4 * adapted) << "frame " << frame;
        EXPECT_NEAR(stats.exposureScale, stats.key / stats.adaptedLuminance, 1e-5 * stats.exposureScale);
        const double gap = std::fabs(stats.logAverage - stats.adaptedLuminance);
        EXPECT_LT(gap, previousGap) << "frame " << frame;  // approaches the new level, never overshoots
        EXPECT_LT(stats.adaptedLuminance, stats.logAverage);
        previousGap = gap;
    }
    EXPECT_GT(stats.logAverage, 8.0 * before);  // the step happened
    EXPECT_GT(stats.adaptedLuminance, 0.5 * stats.logAverage);  // and 0.4 s later most of it is followed
}

}  // namespace
}  // namespace lpv::test
