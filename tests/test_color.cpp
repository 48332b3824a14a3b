// Colour pipeline: the shared CPU/GLSL formulas (shaders/shared/color.h) against reference
// implementations written here independently, in double precision, straight from the
// published definitions; plus the CPU statistics and mapping helpers (src/color/color.h).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "color/color.h"
#include "config/config.h"

namespace {

using Rgb = std::array<double, 3>;

double refLuminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

double refDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double refEncode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

double clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

double refHable(double x) {
    const double a = 0.15, b = 0.50, c = 0.10, d = 0.20, e = 0.02, f = 0.30;
    return (x * (a * x + c * b) + d * e) / (x * (a * x + b) + d * f) - e / f;
}

double refHejl(double c) {
    double x = std::max(0.0, c - 0.004);
    return x * (6.2 * x + 0.5) / (x * (6.2 * x + 1.7) + 0.06);
}

// Display value of the whole pipeline: exposure, operator, clamp, sRGB unless Hejl.
Rgb refTonemap(const Rgb& hdr, uint32_t op, double exposure, double white, double saturation) {
    Rgb c{hdr[0] * exposure, hdr[1] * exposure, hdr[2] * exposure};
    Rgb mapped = c;
    double y = refLuminance(c);
    auto luminanceBased = [&](double yd) {
        for (int i = 0; i < 3; ++i) {
            mapped[i] = y > 0.0 ? yd * std::pow(c[i] / y, saturation) : 0.0;
        }
    };
    switch (op) {
        case TONEMAP_REINHARD: luminanceBased(y / (1.0 + y)); break;
        case TONEMAP_REINHARD_EXTENDED: luminanceBased(y * (1.0 + y / (white * white)) / (1.0 + y)); break;
        case TONEMAP_EXPONENTIAL: luminanceBased(1.0 - std::exp(-y)); break;
        case TONEMAP_FILMIC_HEJL:
            for (int i = 0; i < 3; ++i) mapped[i] = refHejl(c[i]);
            break;
        case TONEMAP_UNCHARTED2:
            for (int i = 0; i < 3; ++i) mapped[i] = refHable(2.0 * c[i]) / refHable(white);
            break;
        default: break;
    }
    Rgb display;
    for (int i = 0; i < 3; ++i) {
        display[i] = op == TONEMAP_FILMIC_HEJL ? clamp01(mapped[i]) : refEncode(clamp01(mapped[i]));
    }
    return display;
}

gpu::vec3 toVec(const Rgb& c) { return gpu::vec3(float(c[0]), float(c[1]), float(c[2])); }

}  // namespace

TEST(ColorLuminance, Rec709WeightsSumToOne) {
    EXPECT_NEAR(gpu::luminance(gpu::vec3(1.0f)), 1.0f, 1e-7f);
    EXPECT_NEAR(gpu::luminance(gpu::vec3(1.0f, 0.0f, 0.0f)), 0.2126f, 1e-7f);
    EXPECT_NEAR(gpu::luminance(gpu::vec3(0.0f, 1.0f, 0.0f)), 0.7152f, 1e-7f);
    EXPECT_NEAR(gpu::luminance(gpu::vec3(0.0f, 0.0f, 1.0f)), 0.0722f, 1e-7f);
    EXPECT_NEAR(gpu::luminance(gpu::vec3(0.3f)), 0.3f, 1e-7f);
}

TEST(ColorSrgb, DecodeMatchesPiecewiseDefinition) {
    for (double v : {0.0, 0.01, 0.04, 0.04045, 0.0405, 0.1, 0.5, 0.8, 1.0}) {
        EXPECT_NEAR(gpu::srgbDecodeChannel(float(v)), refDecode(v), 1e-6) << v;
    }
    EXPECT_NEAR(gpu::srgbDecodeChannel(0.5f), 0.214041, 1e-6);
}

TEST(ColorSrgb, EncodeMatchesPiecewiseDefinition) {
    for (double v : {0.0, 0.001, 0.003, 0.0031308, 0.0032, 0.05, 0.214041, 0.5, 1.0}) {
        EXPECT_NEAR(gpu::srgbEncodeChannel(float(v)), refEncode(v), 1e-6) << v;
    }
    // The two pieces meet at the threshold (continuity of the standard's curve).
    EXPECT_NEAR(12.92 * 0.0031308, 1.055 * std::pow(0.0031308, 1.0 / 2.4) - 0.055, 1e-6);
}

TEST(ColorSrgb, RoundTripOverUnitInterval) {
    double worst = 0.0;
    for (int i = 0; i <= 10000; ++i) {
        float v = float(i) / 10000.0f;
        worst = std::max(worst, double(std::fabs(gpu::srgbEncodeChannel(gpu::srgbDecodeChannel(v)) - v)));
        worst = std::max(worst, double(std::fabs(gpu::srgbDecodeChannel(gpu::srgbEncodeChannel(v)) - v)));
    }
    EXPECT_LE(worst, 1e-6);
    gpu::vec3 c = gpu::srgbEncode(gpu::srgbDecode(gpu::vec3(0.2f, 0.5f, 0.9f)));
    EXPECT_NEAR(c.x, 0.2f, 1e-6f);
    EXPECT_NEAR(c.y, 0.5f, 1e-6f);
    EXPECT_NEAR(c.z, 0.9f, 1e-6f);
}

TEST(ColorTonemap, EveryOperatorMatchesItsFormula) {
    const std::vector<Rgb> inputs = {{0, 0, 0},       {0.01, 0.01, 0.01}, {0.18, 0.18, 0.18}, {1, 1, 1},
                                     {4, 4, 4},       {100, 100, 100},    {1e4, 1e4, 1e4},    {0.5, 0.2, 0.05},
                                     {0.02, 0.3, 2.0}, {30, 3, 0.3}};
    for (uint32_t op = TONEMAP_LINEAR; op <= TONEMAP_EXPONENTIAL; ++op) {
        for (double exposure : {0.5, 1.0, 3.0}) {
            for (double saturation : {1.0, 0.6, 0.0}) {
                for (const Rgb& hdr : inputs) {
                    Rgb expected = refTonemap(hdr, op, exposure, 11.2, saturation);
                    gpu::vec3 got = gpu::tonemap(toVec(hdr), op, float(exposure), 11.2f, float(saturation));
                    for (int i = 0; i < 3; ++i) {
                        ASSERT_NEAR(got[i], expected[i], 2e-5)
                            << "op " << op << " exposure " << exposure << " s " << saturation << " input "
                            << hdr[0] << "," << hdr[1] << "," << hdr[2] << " channel " << i;
                    }
                }
            }
        }
    }
}

TEST(ColorTonemap, OutputStaysInUnitRange) {
    for (uint32_t op = TONEMAP_LINEAR; op <= TONEMAP_EXPONENTIAL; ++op) {
        for (float v : {0.0f, 1e-3f, 1.0f, 1e3f, 1e6f}) {
            gpu::vec3 c = gpu::tonemap(gpu::vec3(v, 0.5f * v, 2.0f * v), op, 1.0f, 11.2f, 1.0f);
            for (int i = 0; i < 3; ++i) {
                EXPECT_GE(c[i], 0.0f);
                EXPECT_LE(c[i], 1.0f);
            }
        }
    }
}

TEST(ColorTonemap, HejlIsZeroAtBlackAndMonotone) {
    EXPECT_EQ(gpu::hejlChannel(0.0f), 0.0f);
    EXPECT_EQ(gpu::hejlChannel(0.003f), 0.0f);  // toe: everything below 0.004 is black
    float previous = 0.0f;
    for (int i = 1; i <= 2000; ++i) {
        float value = gpu::hejlChannel(float(i) * 0.01f);
        EXPECT_GE(value, previous) << i;
        previous = value;
    }
    EXPECT_GT(previous, 0.99f);
    EXPECT_LT(previous, 1.0f);
}

TEST(ColorTonemap, OnlyHejlIncludesDisplayEncode) {
    for (uint32_t op = TONEMAP_LINEAR; op <= TONEMAP_EXPONENTIAL; ++op) {
        EXPECT_EQ(gpu::tonemapIncludesDisplayEncode(op), op == TONEMAP_FILMIC_HEJL) << op;
    }
}

TEST(ColorTonemap, WhitePointsMapToOne) {
    for (float white : {1.0f, 4.0f, 11.2f}) {
        // Uncharted 2: Hable's exposure bias of 2 means scaled radiance W / 2 reaches white.
        EXPECT_NEAR(gpu::applyTonemapOperator(gpu::vec3(white / 2.0f), TONEMAP_UNCHARTED2, white, 1.0f).x, 1.0f, 1e-6f);
        EXPECT_NEAR(gpu::applyTonemapOperator(gpu::vec3(white), TONEMAP_REINHARD_EXTENDED, white, 1.0f).y, 1.0f, 1e-6f);
    }
    EXPECT_NEAR(gpu::tonemap(gpu::vec3(5.6f), TONEMAP_UNCHARTED2, 1.0f, 11.2f, 1.0f).z, 1.0f, 1e-6f);
}

TEST(ColorTonemap, SaturationZeroIsGreyAndOneKeepsRatios) {
    gpu::vec3 hdr(0.6f, 0.3f, 0.1f);
    gpu::vec3 grey = gpu::applyTonemapOperator(hdr, TONEMAP_REINHARD, 11.2f, 0.0f);
    EXPECT_NEAR(grey.x, grey.y, 1e-6f);
    EXPECT_NEAR(grey.y, grey.z, 1e-6f);
    gpu::vec3 kept = gpu::applyTonemapOperator(hdr, TONEMAP_REINHARD, 11.2f, 1.0f);
    EXPECT_NEAR(kept.x / kept.z, 6.0f, 1e-4f);
    EXPECT_NEAR(kept.y / kept.z, 3.0f, 1e-4f);
    double y = 0.2126 * 0.6 + 0.7152 * 0.3 + 0.0722 * 0.1;
    EXPECT_NEAR(gpu::luminance(kept), y / (1.0 + y), 1e-6);
}

TEST(ColorExposure, ManualAndKeyScales) {
    EXPECT_FLOAT_EQ(gpu::manualExposureScale(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(gpu::manualExposureScale(3.0f), 8.0f);
    EXPECT_FLOAT_EQ(gpu::manualExposureScale(-2.0f), 0.25f);
    EXPECT_FLOAT_EQ(gpu::keyExposureScale(0.18f, 0.36f), 0.5f);
    EXPECT_FLOAT_EQ(gpu::exposureScaleFromStats(EXPOSURE_MANUAL, 1.0f, 0.18f, 123.0f), 2.0f);
    EXPECT_FLOAT_EQ(gpu::exposureScaleFromStats(EXPOSURE_AUTO, 1.0f, 0.18f, 0.09f), 4.0f);
}

TEST(ColorExposure, ReinhardAutoKey) {
    // Y_avg in the middle of the log range: f = 0, a = 0.18.
    EXPECT_NEAR(gpu::reinhardAutoKey(1.0f, 0.01f, 100.0f), 0.18f, 1e-6f);
    // Y_avg = 10 over [0.01, 100]: f = 2 log2(10) / (2 log2(100)) = 1/2, a = 0.18 * 2.
    EXPECT_NEAR(gpu::reinhardAutoKey(10.0f, 0.01f, 100.0f), 0.36f, 1e-5f);
    // Y_avg = 0.1: f = -1/2, a = 0.09.
    EXPECT_NEAR(gpu::reinhardAutoKey(0.1f, 0.01f, 100.0f), 0.09f, 1e-6f);
    // A flat image has no range: the base key.
    EXPECT_NEAR(gpu::reinhardAutoKey(0.5f, 0.5f, 0.5f), 0.18f, 1e-6f);
}

TEST(ColorExposure, KrawczykAutoKey) {
    EXPECT_NEAR(gpu::krawczykAutoKey(9.0f), 1.03 - 2.0 / 3.0, 1e-6);    // log10(10) = 1
    EXPECT_NEAR(gpu::krawczykAutoKey(0.0f), 0.03, 1e-6);                 // log10(1) = 0
    EXPECT_NEAR(gpu::krawczykAutoKey(99.0f), 1.03 - 2.0 / 4.0, 1e-6);   // log10(100) = 2
}

TEST(ColorStats, LogAverageOfConstantImageIsTheConstant) {
    for (float value : {0.0f, 0.05f, 1.0f, 250.0f}) {
        std::vector<float> rgb(64 * 3, value);
        lpv::LuminanceSummary stats = lpv::computeLuminanceStats(rgb.data(), 64, 3);
        // exp(mean(log(delta + Y))) = delta + Y for a constant Y.
        EXPECT_NEAR(stats.logAverage, value + 1e-4f, 1e-6f * (1.0f + value)) << value;
        EXPECT_FLOAT_EQ(stats.minLum, value);
        EXPECT_FLOAT_EQ(stats.maxLum, value);
    }
}

TEST(ColorStats, LogAverageIsGeometricMean) {
    std::vector<float> rgba = {0.01f, 0.01f, 0.01f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    lpv::LuminanceSummary stats = lpv::computeLuminanceStats(rgba.data(), 2, 4);
    EXPECT_NEAR(stats.logAverage, std::sqrt((0.01 + 1e-4) * (1.0 + 1e-4)), 1e-6);
}

TEST(ColorStats, MinMaxTrimOnePercentAtEachEnd) {
    // Luminances 1..1000 (grey pixels, shuffled order): 10 values dropped at each end.
    std::vector<float> rgb;
    for (int i = 0; i < 1000; ++i) {
        float y = float((i * 389) % 1000 + 1);
        rgb.insert(rgb.end(), {y, y, y});
    }
    lpv::LuminanceSummary stats = lpv::computeLuminanceStats(rgb.data(), 1000, 3);
    EXPECT_FLOAT_EQ(stats.minLum, 11.0f);
    EXPECT_FLOAT_EQ(stats.maxLum, 990.0f);
}

TEST(ColorStats, FireflyDoesNotSetMaximum) {
    std::vector<float> rgb(200 * 3, 0.5f);
    rgb[0] = rgb[1] = rgb[2] = 1e6f;
    rgb[3] = rgb[4] = rgb[5] = -1.0f;  // negative radiance counts as black
    lpv::LuminanceSummary stats = lpv::computeLuminanceStats(rgb.data(), 200, 3);
    EXPECT_FLOAT_EQ(stats.maxLum, 0.5f);
    EXPECT_FLOAT_EQ(stats.minLum, 0.5f);
}

TEST(ColorNames, OperatorNamesRoundTripAndMatchIds) {
    EXPECT_EQ(lpv::tonemapOperatorId("linear"), TONEMAP_LINEAR);
    EXPECT_EQ(lpv::tonemapOperatorId("reinhard"), TONEMAP_REINHARD);
    EXPECT_EQ(lpv::tonemapOperatorId("reinhard_extended"), TONEMAP_REINHARD_EXTENDED);
    EXPECT_EQ(lpv::tonemapOperatorId("filmic_hejl"), TONEMAP_FILMIC_HEJL);
    EXPECT_EQ(lpv::tonemapOperatorId("uncharted2"), TONEMAP_UNCHARTED2);
    EXPECT_EQ(lpv::tonemapOperatorId("exponential"), TONEMAP_EXPONENTIAL);
    for (uint32_t id = TONEMAP_LINEAR; id <= TONEMAP_EXPONENTIAL; ++id) {
        EXPECT_EQ(lpv::tonemapOperatorId(lpv::tonemapOperatorName(id)), id);
    }
    EXPECT_THROW(lpv::tonemapOperatorId("aces"), lpv::InputError);
    EXPECT_EQ(lpv::exposureModeId("auto"), EXPOSURE_AUTO);
    EXPECT_EQ(lpv::exposureModeId("manual"), EXPOSURE_MANUAL);
    EXPECT_THROW(lpv::exposureModeId("sometimes"), lpv::InputError);
}

TEST(ColorNames, EveryConfigOperatorNameIsKnown) {
    // The config's allowed list and the id mapping must agree in both directions.
    for (const std::string& name : lpv::tonemapOperatorNames()) {
        lpv::Config config;
        EXPECT_NO_THROW(lpv::applyOverride(config, "tonemap.operator=" + name)) << name;
    }
    lpv::Config config;
    EXPECT_THROW(lpv::applyOverride(config, "tonemap.operator=aces"), lpv::InputError);
    EXPECT_NO_THROW(lpv::tonemapOperatorId(lpv::Config{}.tonemapOperator));
}

TEST(ColorExposure, ScaleForConfig) {
    lpv::Config config;
    lpv::LuminanceSummary stats{0.045f, 0.001f, 2.0f};
    config.exposureMode = "auto";
    config.exposureKey = 0.18f;
    config.exposureEv = 0.0f;
    EXPECT_NEAR(lpv::exposureScaleFor(config, stats), 4.0f, 1e-5f);
    config.exposureEv = -1.0f;
    EXPECT_NEAR(lpv::exposureScaleFor(config, stats), 2.0f, 1e-5f);
    config.exposureMode = "manual";
    config.exposureEv = 2.0f;
    EXPECT_NEAR(lpv::exposureScaleFor(config, stats), 4.0f, 1e-6f);
}
