// Colour grading (src/color/color_grading, src/passes/color_grading_pass): the trilinear table
// lookup against its oracles (identity, any affine transform reproduced exactly, entries hit
// exactly, DOMAIN_MIN/MAX), levels against the double-precision formula, .cube files good and
// bad, and the GPU pass against the CPU reference on every pixel of the Cornell box.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "color/color_grading.h"
#include "config/config.h"
#include "core/input_error.h"
#include "render_test_util.h"

namespace lpv::test {
namespace {

std::string lutPath(const std::string& name) { return std::string(LPV_TEST_DATA_DIR) + "/luts/" + name; }

gpu::vec3 warm(gpu::vec3 c) {  // the transform baked into affine_warm.cube and affine_domain.cube
    return gpu::vec3(0.8f * c.x + 0.15f * c.y + 0.05f, 0.05f * c.x + 0.9f * c.y + 0.02f, 0.1f * c.x + 0.1f * c.y + 0.6f * c.z + 0.05f);
}

GradingLut bake(uint32_t size, gpu::vec3 (*transform)(gpu::vec3)) {
    GradingLut lut;
    lut.size = size;
    for (uint32_t z = 0; z < size; ++z)
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x)
                lut.entries.push_back(transform(gpu::vec3(float(x), float(y), float(z)) / float(size - 1)));
    return lut;
}

std::vector<gpu::vec3> randomColours(size_t count) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<gpu::vec3> colours = {gpu::vec3(0.0f), gpu::vec3(1.0f), gpu::vec3(1.0f, 0.0f, 0.5f)};
    while (colours.size() < count) colours.push_back(gpu::vec3(unit(random), unit(random), unit(random)));
    return colours;
}

TEST(ColorGradingLookup, IdentityAndAffineTablesAreExactAtAnySize) {
    const GradingLut identity = identityGradingLut();
    for (const gpu::vec3& c : randomColours(500)) {
        const gpu::vec3 got = sampleGradingLut(identity, c);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], c[i], 1e-6f);
    }
    for (uint32_t size : {2u, 5u, 17u, 33u}) {
        SCOPED_TRACE(size);
        const GradingLut lut = bake(size, warm);
        double worst = 0.0;
        for (const gpu::vec3& c : randomColours(500)) {
            const gpu::vec3 got = sampleGradingLut(lut, c), expected = warm(c);
            for (int i = 0; i < 3; ++i) worst = std::max(worst, double(std::fabs(got[i] - expected[i])));
        }
        EXPECT_LT(worst, 2e-6) << "largest difference " << worst;
    }
}

TEST(ColorGradingLookup, EntriesAreHitExactlyAndInputsOutsideTheDomainClamp) {
    const GradingLut lut = loadCubeLut(lutPath("sepia_contrast.cube"), "post.grading_lut");
    ASSERT_EQ(lut.size, 9u);
    for (uint32_t z = 0; z < 9; z += 4)
        for (uint32_t y = 0; y < 9; y += 2)
            for (uint32_t x = 0; x < 9; ++x) {
                const gpu::vec3 got = sampleGradingLut(lut, gpu::vec3(float(x), float(y), float(z)) / 8.0f);
                const gpu::vec3 expected = lut.entries[gpu::gradingLutIndex(x, y, z, 9)];
                for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-6f) << x << " " << y << " " << z;
            }
    const gpu::vec3 below = sampleGradingLut(lut, gpu::vec3(-0.5f)), black = lut.entries.front();
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(below[i], black[i]);
    // A table over 0.1..0.9: inputs map onto its domain, and the affine transform still holds there.
    const GradingLut domain = loadCubeLut(lutPath("affine_domain.cube"), "post.grading_lut");
    EXPECT_FLOAT_EQ(domain.domainMin.x, 0.1f);
    EXPECT_FLOAT_EQ(domain.domainMax.z, 0.9f);
    for (const gpu::vec3& c : randomColours(200)) {
        const gpu::vec3 inside = gpu::clamp(c, 0.1f, 0.9f);
        const gpu::vec3 got = sampleGradingLut(domain, c), expected = warm(inside);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 5e-6f);
    }
}

TEST(ColorGradingLevels, MatchTheFormulaAndKeepBlackForAnyGamma) {
    for (const auto& [inBlack, inWhite, gamma, outBlack, outWhite] :
         std::vector<std::tuple<double, double, double, double, double>>{
             {0.0, 1.0, 1.0, 0.0, 1.0}, {0.1, 0.8, 1.6, 0.05, 0.95}, {0.2, 0.6, 0.4, 1.0, 0.0}, {0.0, 1.0, 10.0, 0.0, 1.0}}) {
        for (double v = 0.0; v <= 1.0; v += 1.0 / 64.0) {
            const double stretched = std::clamp((v - inBlack) / (inWhite - inBlack), 0.0, 1.0);
            const double expected = outBlack + (outWhite - outBlack) * std::pow(stretched, 1.0 / gamma);
            EXPECT_NEAR(gpu::levelsChannel(float(v), float(inBlack), float(inWhite), float(gamma), float(outBlack), float(outWhite)),
                        expected, 2e-6)
                << v << " gamma " << gamma;
        }
        EXPECT_FLOAT_EQ(gpu::levelsChannel(0.0f, float(inBlack), float(inWhite), float(gamma), float(outBlack), float(outWhite)),
                        float(outBlack));
    }
    // Defaults change nothing.
    Config config;
    GradingLuts luts;
    const gpu::ColorGradingParams params = gradingParamsFor(config, luts, 1, 1);
    for (const gpu::vec3& c : randomColours(100)) {
        const gpu::vec3 got = gradeColor(c, luts, params);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], c[i], 1e-6f);
    }
}

TEST(ColorGradingLookup, BlendGoesFromTableAToTableB) {
    Config config;
    GradingLuts luts;
    luts.a = loadCubeLut(lutPath("sepia_contrast.cube"), "post.grading_lut");
    luts.b = loadCubeLut(lutPath("affine_warm.cube"), "post.grading_lut_b");
    for (float blend : {0.0f, 0.3f, 1.0f}) {
        config.gradingBlend = blend;
        const gpu::ColorGradingParams params = gradingParamsFor(config, luts, 1, 1);
        for (const gpu::vec3& c : randomColours(100)) {
            const gpu::vec3 a = sampleGradingLut(luts.a, c), b = sampleGradingLut(luts.b, c), got = gradeColor(c, luts, params);
            for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], std::clamp(a[i] + (b[i] - a[i]) * blend, 0.0f, 1.0f), 1e-6f);
        }
    }
    // Without a second table the blend does nothing.
    luts.b = {};
    config.gradingBlend = 1.0f;
    EXPECT_EQ(gradingParamsFor(config, luts, 1, 1).blend, 0.0f);
}

TEST(ColorGradingCube, GoodFilesLoadAndBadOnesNameTheKeyFileAndReason) {
    const GradingLut warmLut = loadCubeLut(lutPath("affine_warm.cube"), "post.grading_lut");
    EXPECT_EQ(warmLut.size, 5u);
    EXPECT_EQ(warmLut.entries.size(), 125u);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lpv_cube_test";
    std::filesystem::create_directories(dir);
    std::string eightEntries;
    for (int i = 0; i < 8; ++i) eightEntries += "0.5 0.5 0.5\n";
    for (const auto& [name, text, reason] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"one_d.cube", "LUT_1D_SIZE 16\n", "1-D tables are not supported"},
             {"no_size.cube", "TITLE \"x\"\n", "no LUT_3D_SIZE"},
             {"size1.cube", "LUT_3D_SIZE 1\n0 0 0\n", "LUT_3D_SIZE must be 2"},
             {"huge.cube", "LUT_3D_SIZE 100000\n", "LUT_3D_SIZE must be 2"},
             {"short.cube", "LUT_3D_SIZE 2\n0 0 0\n1 1 1\n", "2 entries, LUT_3D_SIZE 2 needs 8"},
             {"long.cube", "LUT_3D_SIZE 2\n" + eightEntries + "0 0 0\n", "more entries"},
             {"nan.cube", "LUT_3D_SIZE 2\n0 nan 0\n", "'nan' is not a finite number"},
             {"two.cube", "LUT_3D_SIZE 2\n0 0\n", "expected three numbers"},
             {"four.cube", "LUT_3D_SIZE 2\n0 0 0 0\n", "more than three numbers"},
             {"keyword.cube", "LUT_4D_SIZE 2\n", "unknown keyword 'LUT_4D_SIZE'"},
             {"domain.cube", "LUT_3D_SIZE 2\nDOMAIN_MIN 1 0 0\nDOMAIN_MAX 0 1 1\n" + eightEntries, "DOMAIN_MAX must exceed"}}) {
        std::ofstream(dir / name) << text;
        try {
            loadCubeLut((dir / name).string(), "post.grading_lut_b");
            ADD_FAILURE() << name << " loaded";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(reason), std::string::npos) << name << ": " << what;
            EXPECT_NE(what.find("post.grading_lut_b"), std::string::npos) << what;
            EXPECT_NE(what.find(name), std::string::npos) << what;
        }
    }
    EXPECT_THROW(loadCubeLut((dir / "missing.cube").string(), "post.grading_lut"), InputError);
    std::filesystem::remove_all(dir);
    // Levels whose input range is empty are refused up front.
    Config config;
    config.levelsInBlack = 0.6f;
    config.levelsInWhite = 0.6f;
    EXPECT_THROW(validateConfig(config), InputError);
}

class ColorGrading : public GpuSuite {};

// The pass reads the tone map's 8-bit display image and writes it back graded: the CPU grade of
// the ungraded frame's pixels must give the graded frame's, to the 8-bit rounding.
TEST_F(ColorGrading, MatchesTheCpuReferenceOnEveryPixel) {
    const auto plainBox = makeCornellBoxRenderer(*ctx_, 64, 48);
    plainBox->renderer->renderFrame(false);
    const HostImage plain = plainBox->renderer->readback("display");
    for (const std::vector<std::string>& variant : std::vector<std::vector<std::string>>{
             {"post.grading=true", "post.grading_lut=" + lutPath("sepia_contrast.cube")},
             {"post.grading=true", "post.grading_lut=" + lutPath("sepia_contrast.cube"), "post.grading_lut_b=" + lutPath("affine_warm.cube"),
              "post.grading_blend=0.3", "post.levels_in_black=0.05", "post.levels_in_white=0.9", "post.levels_gamma=1.4",
              "post.levels_out_black=0.02", "post.levels_out_white=0.97"},
             {"post.grading=true", "post.levels_gamma=0.5"}}) {
        std::string label;
        for (const std::string& o : variant) label += o + " ";
        SCOPED_TRACE(label);
        const auto box = makeCornellBoxRenderer(*ctx_, 64, 48, variant);
        Renderer& renderer = *box->renderer;
        renderer.renderFrame(false);
        const HostImage graded = renderer.readback("display");
        const auto& timed = renderer.timer().lastFrame();
        EXPECT_TRUE(std::any_of(timed.begin(), timed.end(), [](const auto& pass) { return pass.first == "color_grading"; }));
        size_t offByALevel = 0, changed = 0;
        double worst = 0.0;
        for (size_t p = 0; p < size_t(graded.width) * graded.height; ++p) {
            const gpu::vec3 before(plain.pixels[4 * p], plain.pixels[4 * p + 1], plain.pixels[4 * p + 2]);
            const gpu::vec3 expected = gradeColor(before, renderer.gradingLuts(), renderer.gradingParams());
            for (int c = 0; c < 3; ++c) {
                const double got = graded.pixels[4 * p + size_t(c)];
                const double difference = std::fabs(got - std::round(expected[c] * 255.0f) / 255.0);
                worst = std::max(worst, difference);
                if (difference > 1e-6) ++offByALevel;
                if (std::fabs(got - before[c]) > 1.5 / 255.0) ++changed;
            }
        }
        EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << "largest difference " << worst * 255.0 << " / 255";
        EXPECT_LE(offByALevel, size_t(graded.width) * graded.height * 3 / 100) << offByALevel << " channels off by one level";
        EXPECT_GT(changed, size_t(graded.width) * graded.height / 2) << "the grade changed too little";
    }
}

TEST_F(ColorGrading, OffOrIdentityLeavesTheFrameAloneAndBadTablesKeepTheRenderer) {
    const auto plainBox = makeCornellBoxRenderer(*ctx_, 64, 48);
    plainBox->renderer->renderFrame(false);
    const HostImage plain = plainBox->renderer->readback("display");
    const auto identityBox = makeCornellBoxRenderer(*ctx_, 64, 48, {"post.grading=true"});
    identityBox->renderer->renderFrame(false);
    EXPECT_EQ(identityBox->renderer->readback("display").pixels, plain.pixels);
    // A table that does not load: one clear error, and the renderer carries on with the old config.
    Config next = identityBox->config;
    applyOverride(next, "post.grading_lut=" + lutPath("no_such_table.cube"));
    EXPECT_THROW(identityBox->renderer->reconfigure(next), InputError);
    identityBox->renderer->renderFrame(false);
    EXPECT_EQ(identityBox->renderer->readback("display").pixels, plain.pixels);
}

}  // namespace
}  // namespace lpv::test
