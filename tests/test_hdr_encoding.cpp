// HDR encodings (color/hdr_encoding.h): round trips over each encoding's range within the error
// it states (and near it: a loose bound would hide a broken encoder), its behaviour outside the
// range, and environment maps stored encoded: their SH ambient against the float map's.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "color/hdr_encoding.h"
#include "core/input_error.h"
#include "io/image_io.h"
#include "lpv/sh_environment.h"
#include "test_support.h"

namespace lpv {
namespace {

const HdrEncoding kAll[] = {HdrEncoding::Rgbm, HdrEncoding::Rgbd, HdrEncoding::Rgbe, HdrEncoding::LogLuv};

// CIE Y of linear sRGB: the row of the RGB -> XYZ matrix logluv encodes with.
double luminance(glm::dvec3 c) { return 0.2126729 * c.x + 0.7151522 * c.y + 0.0721750 * c.z; }

glm::dvec2 chromaticity(glm::dvec3 rgb) {  // CIE u'v'
    const double x = 0.4124564 * rgb.x + 0.3575761 * rgb.y + 0.1804375 * rgb.z;
    const double y = 0.2126729 * rgb.x + 0.7151522 * rgb.y + 0.0721750 * rgb.z;
    const double z = 0.0193339 * rgb.x + 0.1191920 * rgb.y + 0.9503041 * rgb.z;
    const double d = x + 15.0 * y + 3.0 * z;
    return {4.0 * x / d, 9.0 * y / d};
}

// Colours with their largest channel (logluv: luminance) spread evenly in log over
// [smallest, largest] and random hue; the smaller channels at least 5 % of the largest, inside
// the sRGB gamut where logluv's chromaticity steps stay in it too.
std::vector<glm::vec3> sweep(const HdrEncodingLimits& limits, bool byLuminance, size_t count) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.05, 1.0);
    std::vector<glm::vec3> colours;
    const double logLow = std::log(limits.smallest) + 1e-3, logHigh = std::log(limits.largest) - 1e-3;
    for (size_t i = 0; i < count; ++i) {
        const double level = std::exp(logLow + (logHigh - logLow) * double(i) / double(count - 1));
        glm::dvec3 c(unit(random), unit(random), unit(random));
        c[i % 3] = 1.0;
        c *= level / (byLuminance ? luminance(c) : 1.0);
        colours.push_back(glm::vec3(c));
    }
    return colours;
}

TEST(HdrEncoding, RoundTripsStayWithinTheStatedErrorAcrossTheRange) {
    for (HdrEncoding encoding : kAll) {
        for (float range : {6.0f, 64.0f}) {
            SCOPED_TRACE(std::string(hdrEncodingName(encoding)) + " range " + std::to_string(range));
            const HdrEncodingLimits limits = hdrEncodingLimits(encoding, range);
            const bool logLuv = encoding == HdrEncoding::LogLuv;
            double worst = 0.0, worstChroma = 0.0;
            for (const glm::vec3& c : sweep(limits, logLuv, 20000)) {
                const glm::dvec3 in(c), out(decodeHdr(encoding, encodeHdr(encoding, c, range), range));
                if (logLuv) {
                    worst = std::max(worst, std::fabs(luminance(out) / luminance(in) - 1.0));
                    worstChroma = std::max(worstChroma, glm::length(chromaticity(out) - chromaticity(in)) / std::sqrt(2.0));
                } else {
                    const double largest = std::max({in.x, in.y, in.z});
                    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(out[i] - in[i]) / largest);
                }
            }
            // Within the bound, and near it: the bound is the encoding's real precision.
            EXPECT_LE(worst, limits.relativeError * (1.0 + 1e-4)) << "measured " << worst << ", stated " << limits.relativeError;
            EXPECT_GT(worst, 0.5 * limits.relativeError) << "measured " << worst << ", stated " << limits.relativeError;
            if (logLuv) {
                EXPECT_LE(worstChroma, limits.chromaticityError * 1.01) << worstChroma;
                // Over 38 decades, as the format promises.
                EXPECT_GT(std::log10(limits.largest / limits.smallest), 38.0);
            }
        }
    }
}

TEST(HdrEncoding, BelowTheRangeTheErrorIsAbsoluteAndAboveItClips) {
    for (HdrEncoding encoding : {HdrEncoding::Rgbm, HdrEncoding::Rgbd}) {
        SCOPED_TRACE(hdrEncodingName(encoding));
        const float range = 6.0f;
        const HdrEncodingLimits limits = hdrEncodingLimits(encoding, range);
        double worst = 0.0;
        for (double v = 1e-5; v < limits.smallest; v *= 1.01) {
            const glm::vec3 c(float(v), float(0.5 * v), float(0.25 * v));
            const glm::vec3 out = decodeHdr(encoding, encodeHdr(encoding, c, range), range);
            for (int i = 0; i < 3; ++i) worst = std::max(worst, std::fabs(double(out[i]) - c[i]));
        }
        EXPECT_LE(worst, limits.absoluteErrorBelow * (1.0 + 1e-4)) << worst;
        // Past the range, the largest channel clips to it.
        const glm::vec3 clipped = decodeHdr(encoding, encodeHdr(encoding, glm::vec3(50.0f, 3.0f, 1.0f), range), range);
        EXPECT_NEAR(clipped.x, range, 1e-4f);
        EXPECT_NEAR(clipped.y, 3.0f, 3.0f * limits.relativeError * 2.0f);
    }
    // rgbd's dark end is plain linear RGB: D = 1 (alpha 255) and bytes = value x 255^2 / range.
    const std::array<uint8_t, 4> dark = encodeHdr(HdrEncoding::Rgbd, glm::vec3(0.01f, 0.005f, 0.0f), 6.0f);
    EXPECT_EQ(dark[3], 255);
    EXPECT_EQ(dark[0], uint8_t(std::lround(0.01 * 255.0 * 255.0 / 6.0)));
}

TEST(HdrEncoding, BlackNegativeAndNonFiniteEncodeAsBlack) {
    for (HdrEncoding encoding : kAll) {
        SCOPED_TRACE(hdrEncodingName(encoding));
        for (const glm::vec3& c : {glm::vec3(0.0f), glm::vec3(-1.0f), glm::vec3(std::nanf(""), -INFINITY, 0.0f)}) {
            const glm::vec3 out = decodeHdr(encoding, encodeHdr(encoding, c, 6.0f), 6.0f);
            for (int i = 0; i < 3; ++i) {
                EXPECT_TRUE(std::isfinite(out[i]));
                EXPECT_LT(out[i], 1e-30f);
            }
        }
        const glm::vec3 inf = decodeHdr(encoding, encodeHdr(encoding, glm::vec3(INFINITY, 1.0f, 1.0f), 6.0f), 6.0f);
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(inf[i]));
    }
    EXPECT_THROW(parseHdrEncoding("rgbk", "ambient.environment_encoding"), InputError);
    EXPECT_EQ(parseHdrEncoding("logluv", "x"), HdrEncoding::LogLuv);
}

// The committed sky, stored in each encoding as `lpv encode-hdr` would, gives the SH ambient of
// the float map within the encoding's error; rgbm and rgbd clip the sun at their range, so they
// are held to the map clipped the same way.
TEST(HdrEncoding, EncodedEnvironmentMapsGiveTheFloatMapsAmbient) {
    const std::string sky = std::string(LPV_SCENES_DIR) + "/environments/sky.exr";
    const FloatRgbImage map = readLatLongExr(sky);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lpv_hdr_encoding_test";
    std::filesystem::create_directories(dir);
    for (HdrEncoding encoding : kAll) {
        SCOPED_TRACE(hdrEncodingName(encoding));
        const float range = 6.0f;
        Rgba8Image encoded{map.width, map.height, std::vector<uint8_t>(size_t(map.width) * map.height * 4)};
        LatLongImage expected{map.width, map.height, map.rgb};
        for (size_t i = 0; i < size_t(map.width) * map.height; ++i) {
            const glm::vec3 c(map.rgb[3 * i], map.rgb[3 * i + 1], map.rgb[3 * i + 2]);
            const std::array<uint8_t, 4> bytes = encodeHdr(encoding, c, range);
            std::copy(bytes.begin(), bytes.end(), encoded.rgba.begin() + std::ptrdiff_t(4 * i));
            if (encoding == HdrEncoding::Rgbm || encoding == HdrEncoding::Rgbd)
                for (int k = 0; k < 3; ++k) expected.rgb[3 * i + size_t(k)] = std::min(expected.rgb[3 * i + size_t(k)], range);
        }
        const std::string path = (dir / (std::string(hdrEncodingName(encoding)) + ".png")).string();
        writePng(path, encoded.width, encoded.height, encoded.rgba.data());
        const gpu::SH9Color got = loadEnvironmentSh(path, hdrEncodingName(encoding), range);
        const gpu::SH9Color want = projectLatLong(expected, sky);
        const double dc = glm::length(glm::dvec3(want.c[0]));
        for (int k = 0; k < 9; ++k)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got.c[k][c], want.c[k][c], 0.005 * dc) << "coefficient " << k << " channel " << c;
    }
    // A map in the wrong container or shape: one clear error naming the file.
    EXPECT_THROW(loadEnvironmentSh(sky, "rgbm", 6.0f), InputError);
    const std::string square = (dir / "square.png").string();
    const std::vector<uint8_t> pixels(4 * 4 * 4, 128);
    writePng(square, 4, 4, pixels.data());
    const std::string message = test::errorOf([&] { loadEnvironmentSh(square, "rgbe", 6.0f); });
    EXPECT_NE(message.find("twice as wide"), std::string::npos) << message;
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lpv
