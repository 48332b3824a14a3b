// Colour pipeline: the shared CPU/GLSL formulas (shaders/shared/color.h) against reference
// implementations written here independently, in double precision, straight from the
// published definitions; plus the CPU statistics and mapping helpers (src/color/color.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>
#include <vector>

#include "color/color.h"
#include "config/config.h"
#include "core/input_error.h"

namespace {

using Rgb = std::array<double, 3>;

double refLuminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

double refDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double refEncode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

double clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

// Every parameter of a tone curve, in double precision (the defaults are the papers' values).
struct RefCurve {
    uint32_t op = TONEMAP_LINEAR;
    double exposure = 1.0, white = 11.2, saturation = 1.0;
    bool gamma22 = false;
    double maxY = 1.0, minY = 1.0, averageY = 1.0;  // exposure-scaled frame statistics
    double dragoBias = 0.85, displayMax = 100.0;
    double receptorIntensity = 0.0, receptorContrast = 0.0, lightAdaptation = 1.0, colorAdaptation = 0.0;
    std::array<double, 6> hable = {0.15, 0.50, 0.10, 0.20, 0.02, 0.30};
    double hableBias = 2.0;
};

gpu::ToneCurve toGpu(const RefCurve& r) {
    gpu::ToneCurve c = gpu::makeToneCurve(r.op, float(r.white), float(r.saturation));
    c.encoding = r.gamma22 ? DISPLAY_ENCODING_GAMMA22 : DISPLAY_ENCODING_SRGB;
    c.maxLuminance = float(r.maxY);
    c.minLuminance = float(r.minY);
    c.averageLuminance = float(r.averageY);
    c.dragoBias = float(r.dragoBias);
    c.displayMax = float(r.displayMax);
    c.receptorIntensity = float(r.receptorIntensity);
    c.receptorContrast = float(r.receptorContrast);
    c.receptorLightAdaptation = float(r.lightAdaptation);
    c.receptorColorAdaptation = float(r.colorAdaptation);
    c.hableA = float(r.hable[0]);
    c.hableB = float(r.hable[1]);
    c.hableC = float(r.hable[2]);
    c.hableD = float(r.hable[3]);
    c.hableE = float(r.hable[4]);
    c.hableF = float(r.hable[5]);
    c.hableExposureBias = float(r.hableBias);
    return c;
}

double refHable(double x, const std::array<double, 6>& p) {
    const double a = p[0], b = p[1], c = p[2], d = p[3], e = p[4], f = p[5];
    return (x * (a * x + c * b) + d * e) / (x * (a * x + b) + d * f) - e / f;
}

double refHejl(double c) {
    double x = std::max(0.0, c - 0.004);
    return x * (6.2 * x + 0.5) / (x * (6.2 * x + 1.7) + 0.06);
}

// Drago et al. 2003, eq. 4.
double refDrago(double y, const RefCurve& r) {
    const double exponent = std::log(r.dragoBias) / std::log(0.5);
    return r.displayMax * 0.01 / std::log10(1.0 + r.maxY) * std::log(1.0 + y) /
           std::log(2.0 + 8.0 * std::pow(y / r.maxY, exponent));
}

// Reinhard and Devlin 2005: V = I / (I + (f I_a)^m), then stretched so that grey pixels at the
// frame's extremes reach 0 and 1.
double refPhotoreceptorContrast(const RefCurve& r) {
    if (r.receptorContrast > 0.0) return r.receptorContrast;
    const double range = std::log(r.maxY) - std::log(r.minY);
    const double k = range > 1e-6 ? std::clamp((std::log(r.maxY) - std::log(r.averageY)) / range, 0.0, 1.0) : 0.5;
    return 0.3 + 0.7 * std::pow(k, 1.4);
}

double refPhotoreceptor(double channel, double y, const RefCurve& r) {
    const double f = std::exp(-r.receptorIntensity), m = refPhotoreceptorContrast(r);
    auto response = [&](double i, double yi) {
        const double local = r.colorAdaptation * i + (1.0 - r.colorAdaptation) * yi;
        const double adaptation = r.lightAdaptation * local + (1.0 - r.lightAdaptation) * r.averageY;
        return i / (i + std::pow(f * std::max(adaptation, 1e-6), m));
    };
    const double lo = response(r.minY, r.minY), hi = response(r.maxY, r.maxY);
    return (response(channel, y) - lo) / (hi - lo);
}

// Display value of the whole pipeline: exposure, operator, clamp, display encoding unless Hejl.
Rgb refTonemap(const Rgb& hdr, const RefCurve& r) {
    Rgb c{hdr[0] * r.exposure, hdr[1] * r.exposure, hdr[2] * r.exposure};
    Rgb mapped = c;
    double y = refLuminance(c);
    auto luminanceBased = [&](double yd) {
        for (int i = 0; i < 3; ++i) {
            mapped[i] = y > 0.0 ? yd * std::pow(c[i] / y, r.saturation) : 0.0;
        }
    };
    switch (r.op) {
        case TONEMAP_REINHARD: luminanceBased(y / (1.0 + y)); break;
        case TONEMAP_REINHARD_EXTENDED: luminanceBased(y * (1.0 + y / (r.white * r.white)) / (1.0 + y)); break;
        case TONEMAP_EXPONENTIAL: luminanceBased(1.0 - std::exp(-y)); break;
        case TONEMAP_LOGARITHMIC: luminanceBased(std::log10(1.0 + y) / std::log10(1.0 + r.maxY)); break;
        case TONEMAP_DRAGO: luminanceBased(y > 0.0 ? refDrago(y, r) : 0.0); break;
        case TONEMAP_FILMIC_HEJL:
            for (int i = 0; i < 3; ++i) mapped[i] = refHejl(c[i]);
            break;
        case TONEMAP_UNCHARTED2:
            for (int i = 0; i < 3; ++i) mapped[i] = refHable(r.hableBias * c[i], r.hable) / refHable(r.white, r.hable);
            break;
        case TONEMAP_REINHARD_DEVLIN:
            for (int i = 0; i < 3; ++i) mapped[i] = refPhotoreceptor(c[i], y, r);
            break;
        default: break;
    }
    Rgb display;
    for (int i = 0; i < 3; ++i) {
        const double v = clamp01(mapped[i]);
        display[i] = r.op == TONEMAP_FILMIC_HEJL ? v : (r.gamma22 ? std::pow(v, 1.0 / 2.2) : refEncode(v));
    }
    return display;
}

Rgb refTonemap(const Rgb& hdr, uint32_t op, double exposure, double white, double saturation) {
    return refTonemap(hdr, RefCurve{.op = op, .exposure = exposure, .white = white, .saturation = saturation});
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

// The operators that read the frame's statistics or have parameters of their own, over a grid
// of statistics, parameters and both display encodings.
TEST(ColorTonemap, StatisticAndParameterOperatorsMatchTheirFormulas) {
    const std::vector<Rgb> inputs = {{0, 0, 0},      {0.001, 0.001, 0.001}, {0.05, 0.05, 0.05}, {0.18, 0.18, 0.18},
                                     {1, 1, 1},      {6, 6, 6},             {40, 40, 40},       {0.5, 0.2, 0.05},
                                     {0.02, 0.3, 2}, {30, 3, 0.3}};
    struct Stats {
        double minY, averageY, maxY;
    };
    int checked = 0;
    for (uint32_t op : {TONEMAP_LOGARITHMIC, TONEMAP_DRAGO, TONEMAP_REINHARD_DEVLIN, TONEMAP_UNCHARTED2}) {
        for (const Stats& stats : {Stats{0.002, 0.18, 8.0}, Stats{0.01, 0.5, 40.0}, Stats{0.1, 0.18, 0.4}}) {
            for (int variant = 0; variant < 4; ++variant) {
                RefCurve r{.op = op, .exposure = 1.0, .saturation = variant == 1 ? 0.5 : 1.0, .gamma22 = variant >= 2};
                r.minY = stats.minY;
                r.averageY = stats.averageY;
                r.maxY = stats.maxY;
                if (variant == 2) {  // other parameters
                    r.dragoBias = 0.5;
                    r.displayMax = 250.0;
                    r.receptorIntensity = 1.5;
                    r.receptorContrast = 0.6;
                    r.lightAdaptation = 0.5;
                    r.colorAdaptation = 0.3;
                    r.hable = {0.22, 0.30, 0.10, 0.20, 0.01, 0.30};
                    r.hableBias = 1.5;
                    r.white = 6.0;
                }
                if (variant == 3) {
                    r.dragoBias = 1.0;
                    r.lightAdaptation = 0.0;
                    r.colorAdaptation = 1.0;
                }
                for (const Rgb& hdr : inputs) {
                    const Rgb expected = refTonemap(hdr, r);
                    const gpu::vec3 got = gpu::tonemapWithCurve(toVec(hdr), 1.0f, toGpu(r));
                    for (int i = 0; i < 3; ++i) {
                        ASSERT_NEAR(got[i], expected[i], 3e-5)
                            << "op " << op << " variant " << variant << " stats " << stats.minY << "/" << stats.averageY
                            << "/" << stats.maxY << " input " << hdr[0] << "," << hdr[1] << "," << hdr[2] << " channel " << i;
                        ++checked;
                    }
                }
            }
        }
    }
    EXPECT_EQ(checked, 4 * 3 * 4 * 10 * 3);
}

TEST(ColorTonemap, LogarithmicAndDragoMapTheFramesBrightestToTheirTop) {
    for (double maxY : {0.5, 8.0, 1000.0}) {
        RefCurve r{.op = TONEMAP_LOGARITHMIC, .maxY = maxY};
        EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(float(maxY)), toGpu(r)).y, 1.0f, 1e-5f) << maxY;
        for (double displayMax : {100.0, 50.0}) {
            for (double bias : {0.5, 0.85, 1.0}) {
                r = RefCurve{.op = TONEMAP_DRAGO, .maxY = maxY, .dragoBias = bias, .displayMax = displayMax};
                // ln(1 + Y_max) / ln(10) / log10(1 + Y_max) = 1: the brightest reaches L_dmax / 100.
                EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(float(maxY)), toGpu(r)).x, displayMax / 100.0, 1e-5) << maxY;
            }
        }
    }
    // Bias 0.5: exponent 1, so at Y = Y_max / 8 the denominator is ln(3).
    RefCurve r{.op = TONEMAP_DRAGO, .maxY = 8.0, .dragoBias = 0.5};
    EXPECT_NEAR(gpu::dragoCurve(1.0f, 8.0f, 0.5f, 100.0f), std::log(2.0) / std::log(3.0) / std::log10(9.0), 1e-6);
    EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(1.0f), toGpu(r)).z, std::log(2.0) / std::log(3.0) / std::log10(9.0), 1e-6);
}

// Drago's published curve folds over just below Y_max for small biases and wide ranges (b = 0.5
// with Y_max = 20, b = 0.7 with Y_max = 1000: docs/CONVENTIONS.md), so monotony is checked from
// b = 0.75 up, the paper's recommended range.
TEST(ColorTonemap, LogarithmicDragoAndPhotoreceptorAreMonotoneInLuminance) {
    for (uint32_t op : {TONEMAP_LOGARITHMIC, TONEMAP_DRAGO, TONEMAP_REINHARD_DEVLIN}) {
        for (double bias : {0.75, 0.85, 1.0}) {
          for (double maxY : {0.5, 20.0, 1000.0}) {
            RefCurve r{.op = op, .maxY = maxY, .minY = maxY * 5e-5, .averageY = maxY * 0.01, .dragoBias = bias};
            float previous = -1.0f;
            for (int i = 0; i <= 400; ++i) {
                const float y = float(r.minY) * std::pow(20000.0f, float(i) / 400.0f);
                const float value = gpu::applyToneCurve(gpu::vec3(y), toGpu(r)).y;
                ASSERT_GE(value, previous) << "op " << op << " bias " << bias << " Y_max " << maxY << " Y " << y;
                previous = value;
            }
            EXPECT_NEAR(previous, 1.0f, 1e-4f) << op;
          }
        }
    }
}

TEST(ColorTonemap, PhotoreceptorStretchesTheFramesExtremesToZeroAndOne) {
    RefCurve r{.op = TONEMAP_REINHARD_DEVLIN, .maxY = 12.0, .minY = 0.004, .averageY = 0.18};
    EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(0.004f), toGpu(r)).x, 0.0f, 1e-5f);
    EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(12.0f), toGpu(r)).x, 1.0f, 1e-5f);
    // Automatic contrast: m = 0.3 + 0.7 k^1.4 with k the average's place between the log extremes.
    const double k = (std::log(12.0) - std::log(0.18)) / (std::log(12.0) - std::log(0.004));
    EXPECT_NEAR(gpu::photoreceptorAutoContrast(0.18f, 0.004f, 12.0f), 0.3 + 0.7 * std::pow(k, 1.4), 1e-6);
    EXPECT_NEAR(gpu::photoreceptorAutoContrast(1.0f, 1.0f, 1.0f), 0.3 + 0.7 * std::pow(0.5, 1.4), 1e-6);  // flat frame
    // Global adaptation (a = 0): a grey pixel at the average with f = 1 gives Y / (Y + Y^m) before the stretch.
    const double m = 0.3 + 0.7 * std::pow(k, 1.4);
    EXPECT_NEAR(gpu::photoreceptorResponse(0.18f, 0.18f, 1.0f, float(m)), 0.18 / (0.18 + std::pow(0.18, m)), 1e-6);
}

TEST(ColorTonemap, HableParametersMoveTheCurveAndKeepWhiteAtOne) {
    RefCurve r{.op = TONEMAP_UNCHARTED2, .white = 8.0, .hable = {0.3, 0.4, 0.2, 0.3, 0.01, 0.4}, .hableBias = 4.0};
    EXPECT_NEAR(gpu::applyToneCurve(gpu::vec3(2.0f), toGpu(r)).x, 1.0f, 1e-6f);  // W / bias reaches white
    const RefCurve defaults{.op = TONEMAP_UNCHARTED2};
    EXPECT_GT(std::fabs(gpu::applyToneCurve(gpu::vec3(0.5f), toGpu(r)).x - gpu::applyToneCurve(gpu::vec3(0.5f), toGpu(defaults)).x),
              0.05f);
}

TEST(ColorTonemap, Gamma22EncodingIsThePowerLaw) {
    for (float v : {0.0f, 0.001f, 0.2f, 0.5f, 1.0f}) {
        EXPECT_NEAR(gpu::displayEncode(gpu::vec3(v), DISPLAY_ENCODING_GAMMA22).x, std::pow(double(v), 1.0 / 2.2), 1e-6) << v;
        EXPECT_NEAR(gpu::displayEncode(gpu::vec3(v), DISPLAY_ENCODING_SRGB).y, refEncode(v), 1e-6) << v;
    }
    // The two differ most in the darks: 0.001 encodes to 0.0129 (sRGB) and 0.0433 (gamma 2.2).
    EXPECT_GT(gpu::displayEncode(gpu::vec3(0.001f), DISPLAY_ENCODING_GAMMA22).x -
                  gpu::displayEncode(gpu::vec3(0.001f), DISPLAY_ENCODING_SRGB).x,
              0.02f);
}

TEST(ColorTonemap, OutputStaysInUnitRange) {
    for (uint32_t op = TONEMAP_LINEAR; op <= TONEMAP_REINHARD_DEVLIN; ++op) {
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

TEST(ColorTonemap, OnlyTheFilmCurvesIncludeDisplayEncode) {
    for (uint32_t op = 0; op < TONEMAP_OPERATOR_COUNT; ++op) {
        EXPECT_EQ(gpu::tonemapIncludesDisplayEncode(op), op == TONEMAP_FILMIC_HEJL || op == TONEMAP_DUIKER) << op;
    }
}

// Duiker's log axis against its definition in double precision: code = log10(0.4 c / 0.18) /
// 0.002 * 0.45 + 444 over 1023, clamped; grey (0.18 / 0.4) sits at code 444; one decade is 225
// codes; the inverse returns the input over the axis' whole span.
TEST(ColorDuiker, LogAxisMatchesTheCineonStyleFormula) {
    for (double c = 1e-3; c < 500.0; c *= 1.07) {
        const double code = std::log10(0.4 * c / 0.18) / 0.002 * 0.45 + 444.0;
        const double expected = std::clamp(code / 1023.0, 0.0, 1.0);
        EXPECT_NEAR(gpu::duikerLogCode(float(c)), expected, 2e-6) << c;
        if (expected > 0.0 && expected < 1.0) {
            EXPECT_NEAR(gpu::duikerLinearFromLogCode(float(expected)) / c, 1.0, 2e-5) << c;
        }
    }
    EXPECT_NEAR(gpu::duikerLogCode(0.45f) * 1023.0f, 444.0f, 1e-3f);
    EXPECT_NEAR((gpu::duikerLogCode(4.5f) - gpu::duikerLogCode(0.45f)) * 1023.0f, 225.0f, 1e-3f);
    EXPECT_EQ(gpu::duikerLogCode(0.0f), 0.0f);  // black: the table's first entry
    EXPECT_EQ(gpu::duikerLogCode(1e6f), 1.0f);
}

// The table lookup is exact at the entries and linear between them; positions outside 0..1
// (never produced, but clamped by duikerLogCode) would still index inside the table.
TEST(ColorDuiker, TableLookupInterpolatesLinearlyBetweenEntries) {
    const std::vector<float> table = {0.0f, 0.2f, 0.3f, 1.0f};
    for (size_t i = 0; i < table.size(); ++i)
        EXPECT_FLOAT_EQ(lpv::sampleFilmCurve(table, float(i) / 3.0f), table[i]) << i;
    EXPECT_NEAR(lpv::sampleFilmCurve(table, 0.5f), 0.25f, 1e-6f);
    EXPECT_NEAR(lpv::sampleFilmCurve(table, 5.0f / 6.0f), 0.65f, 1e-6f);
    EXPECT_EQ(gpu::filmCurveEntryBelow(1.0f, 4), 2u);
    EXPECT_FLOAT_EQ(gpu::filmCurveWeightAbove(1.0f, 4), 1.0f);
}

// The built-in table holds Hejl and Burgess-Dawson's fit of Duiker's curve: through the table,
// the operator stays within the fit's own interpolation error of the fit itself wherever the
// log axis reaches (0.0048 .. 168 after exposure), monotone, black at black, white at the top.
TEST(ColorDuiker, BuiltInCurveReproducesHejlsFitOfIt) {
    const std::vector<float> table = lpv::builtinFilmCurve();
    ASSERT_EQ(table.size(), size_t(FILM_CURVE_BUILTIN_SIZE));
    const gpu::ToneCurve duiker = gpu::makeToneCurve(TONEMAP_DUIKER, 11.2f, 1.0f);
    double worst = 0.0;
    float previous = -1.0f;
    for (double c = 0.005; c < 160.0; c *= 1.01) {
        const float got = lpv::tonemapPixel(gpu::vec3(float(c)), 1.0f, duiker, table).x;
        worst = std::max(worst, std::fabs(double(got) - refHejl(c)));
        EXPECT_GE(got, previous) << c;
        previous = got;
    }
    // 256 entries over 4.5 decades: the fit's curvature between entries stays under 0.3 %.
    EXPECT_LT(worst, 3e-3) << "largest difference from Hejl's fit " << worst;
    EXPECT_LT(lpv::tonemapPixel(gpu::vec3(0.0f), 1.0f, duiker, table).x, 0.01f);
    EXPECT_GT(lpv::tonemapPixel(gpu::vec3(1000.0f), 1.0f, duiker, table).x, 0.99f);
    // The exposure scale applies before the log axis.
    EXPECT_FLOAT_EQ(lpv::tonemapPixel(gpu::vec3(0.1f), 4.0f, duiker, table).y,
                    lpv::tonemapPixel(gpu::vec3(0.4f), 1.0f, duiker, table).y);
    // Other operators go through the shared formula untouched.
    const gpu::ToneCurve reinhard = gpu::makeToneCurve(TONEMAP_REINHARD, 11.2f, 1.0f);
    EXPECT_EQ(lpv::tonemapPixel(gpu::vec3(0.3f, 0.2f, 0.1f), 2.0f, reinhard, table).x,
              gpu::tonemapWithCurve(gpu::vec3(0.3f, 0.2f, 0.1f), 2.0f, reinhard).x);
}

// A measured curve: a file of display values; comments and any whitespace; bad files refused
// with the file and the reason.
TEST(ColorDuiker, FilmCurveFilesLoadAndBadOnesAreRefused) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lpv_film_curve_test";
    std::filesystem::create_directories(dir);
    auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    };
    const std::vector<float> curve = lpv::loadFilmCurve(write("good.txt", "# a ramp\n0 0.25\n 0.5\t0.75 # comment\n1\n"));
    EXPECT_EQ(curve, (std::vector<float>{0.0f, 0.25f, 0.5f, 0.75f, 1.0f}));
    for (const auto& [name, text, reason] :
         std::vector<std::tuple<std::string, std::string, std::string>>{{"one.txt", "0.5\n", "at least 2"},
                                                                        {"empty.txt", "# nothing\n", "at least 2"},
                                                                        {"range.txt", "0 1.5\n", "'1.5' is not a display value"},
                                                                        {"nan.txt", "0 nan 1\n", "'nan' is not"},
                                                                        {"word.txt", "0 0.5x 1\n", "'0.5x' is not"},
                                                                        {"negative.txt", "-0.1 1\n", "'-0.1' is not"}}) {
        try {
            lpv::loadFilmCurve(write(name, text));
            ADD_FAILURE() << name << " loaded";
        } catch (const lpv::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << name << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
    std::string many;
    for (size_t i = 0; i <= lpv::kMaxFilmCurveEntries; ++i) many += "0.5\n";
    EXPECT_THROW(lpv::loadFilmCurve(write("many.txt", many)), lpv::InputError);
    EXPECT_THROW(lpv::loadFilmCurve((dir / "missing.txt").string()), lpv::InputError);
    std::filesystem::remove_all(dir);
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

TEST(ColorExposure, HistogramBinsAreEighthsOfAStop) {
    EXPECT_EQ(gpu::luminanceHistogramBin(1.0f), 128u);  // log2 1 = 0 sits 16 stops above the bottom
    EXPECT_EQ(gpu::luminanceHistogramBin(std::pow(2.0f, 0.124f)), 128u);
    EXPECT_EQ(gpu::luminanceHistogramBin(std::pow(2.0f, 0.126f)), 129u);
    EXPECT_EQ(gpu::luminanceHistogramBin(0.0f), 0u);                      // clamped at both ends
    EXPECT_EQ(gpu::luminanceHistogramBin(1e9f), LUMINANCE_HISTOGRAM_BINS - 1u);
    for (uint32_t bin : {0u, 37u, 128u, 255u}) {
        EXPECT_EQ(gpu::luminanceHistogramBin(gpu::luminanceHistogramBinCentre(bin)), bin);
    }
    EXPECT_NEAR(gpu::luminanceHistogramBinCentre(128u), std::pow(2.0, 1.0 / 16.0), 1e-6);
}

TEST(ColorExposure, KeyModesAndAdaptationFollowTheirFormulas) {
    EXPECT_FLOAT_EQ(gpu::exposureKeyFor(EXPOSURE_KEY_FIXED, 0.3f, 5.0f, 0.01f, 100.0f), 0.3f);
    EXPECT_FLOAT_EQ(gpu::exposureKeyFor(EXPOSURE_KEY_REINHARD, 0.3f, 10.0f, 0.01f, 100.0f), gpu::reinhardAutoKey(10.0f, 0.01f, 100.0f));
    EXPECT_FLOAT_EQ(gpu::exposureKeyFor(EXPOSURE_KEY_KRAWCZYK, 0.3f, 9.0f, 0.01f, 100.0f), gpu::krawczykAutoKey(9.0f));
    // A step of 0 (or no adapted value yet) starts adapted.
    EXPECT_EQ(gpu::adaptLuminance(0.2f, 3.0f, 0.0f, 0.4f, 0.1f), 3.0f);
    EXPECT_EQ(gpu::adaptLuminance(0.0f, 3.0f, 0.1f, 0.4f, 0.1f), 3.0f);
    // Bright (Y_a >> 0.04): the cones' constant; dark (Y_a << 0.04): the rods'.
    const double brightRods = 0.04 / 10.04, darkRods = 0.04 / 0.0401;
    EXPECT_NEAR(gpu::adaptLuminance(10.0f, 20.0f, 0.1f, 0.4f, 0.1f),
                10.0 + 10.0 * (1.0 - std::exp(-0.1 / (brightRods * 0.4 + (1.0 - brightRods) * 0.1))), 1e-4);
    EXPECT_NEAR(gpu::adaptLuminance(1e-4f, 1e-3f, 0.1f, 0.4f, 0.1f),
                1e-4 + 9e-4 * (1.0 - std::exp(-0.1 / (darkRods * 0.4 + (1.0 - darkRods) * 0.1))), 1e-8);
    // Many small steps reach the target; the dark adapts more slowly than the bright.
    float dark = 1e-3f, bright = 10.0f;
    for (int i = 0; i < 10; ++i) {
        dark = gpu::adaptLuminance(dark, 2e-3f, 0.01f, 0.4f, 0.1f);
        bright = gpu::adaptLuminance(bright, 20.0f, 0.01f, 0.4f, 0.1f);
    }
    EXPECT_LT((dark - 1e-3f) / 1e-3f, (bright - 10.0f) / 10.0f);
    for (int i = 0; i < 2000; ++i) bright = gpu::adaptLuminance(bright, 20.0f, 0.01f, 0.4f, 0.1f);
    EXPECT_NEAR(bright, 20.0f, 1e-4f);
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
    EXPECT_EQ(lpv::tonemapOperatorId("logarithmic"), TONEMAP_LOGARITHMIC);
    EXPECT_EQ(lpv::tonemapOperatorId("drago"), TONEMAP_DRAGO);
    EXPECT_EQ(lpv::tonemapOperatorId("reinhard_devlin"), TONEMAP_REINHARD_DEVLIN);
    EXPECT_EQ(lpv::tonemapOperatorId("duiker"), TONEMAP_DUIKER);
    EXPECT_EQ(lpv::tonemapOperatorNames().size(), size_t(TONEMAP_OPERATOR_COUNT));
    for (uint32_t id = 0; id < TONEMAP_OPERATOR_COUNT; ++id) {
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
