#include "color/hdr_encoding.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace lpv {

namespace {

uint8_t toByte(double unit) { return uint8_t(std::clamp(std::lround(unit * 255.0), 0L, 255L)); }

// Linear sRGB (Rec. 709 primaries, D65) <-> CIE XYZ.
glm::dvec3 xyzFromRgb(glm::dvec3 c) {
    return {0.4124564 * c.x + 0.3575761 * c.y + 0.1804375 * c.z, 0.2126729 * c.x + 0.7151522 * c.y + 0.0721750 * c.z,
            0.0193339 * c.x + 0.1191920 * c.y + 0.9503041 * c.z};
}
glm::dvec3 rgbFromXyz(glm::dvec3 c) {
    return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z, -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
            0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

constexpr double kLogLuvStepsPerStop = 256.0;
constexpr double kLogLuvStopOffset = 64.0;
constexpr int kLogLuvMaxCode = 32767;  // 15 bits, as Ward's format (whose 16th bit is a sign)
constexpr double kLogLuvChromaScale = 410.0;

}  // namespace

double cieLuminance(glm::dvec3 rgb) { return xyzFromRgb(rgb).y; }

HdrEncoding parseHdrEncoding(std::string_view name, const std::string& key) {
    if (name == "rgbm") return HdrEncoding::Rgbm;
    if (name == "rgbd") return HdrEncoding::Rgbd;
    if (name == "rgbe") return HdrEncoding::Rgbe;
    if (name == "logluv") return HdrEncoding::LogLuv;
    throw InputError(key + ": unknown encoding '" + std::string(name) + "' (allowed: rgbm, rgbd, rgbe, logluv)");
}

const char* hdrEncodingName(HdrEncoding encoding) {
    switch (encoding) {
        case HdrEncoding::Rgbm: return "rgbm";
        case HdrEncoding::Rgbd: return "rgbd";
        case HdrEncoding::Rgbe: return "rgbe";
        case HdrEncoding::LogLuv: return "logluv";
    }
    return "?";
}

std::array<uint8_t, 4> encodeHdr(HdrEncoding encoding, glm::vec3 rgbIn, float range) {
    glm::dvec3 rgb(rgbIn);
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(rgb[c]) || rgb[c] < 0.0) rgb[c] = 0.0;
    const double largest = std::max({rgb.x, rgb.y, rgb.z});
    switch (encoding) {
        case HdrEncoding::Rgbm: {
            // M rounded up to the next 1/255, so that RGB / (M range) stays within 1.
            const double m = std::ceil(std::min(largest / range, 1.0) * 255.0) / 255.0;
            if (m <= 0.0) return {0, 0, 0, 0};
            const glm::dvec3 unit = rgb / (m * range);
            return {toByte(unit.x), toByte(unit.y), toByte(unit.z), toByte(m)};
        }
        case HdrEncoding::Rgbd: {
            // D = floor(range / max) / 255, clamped to [1/255, 1]; black gets D = 1.
            const double d = largest > 0.0 ? std::clamp(std::floor(range / largest), 1.0, 255.0) / 255.0 : 1.0;
            const glm::dvec3 unit = rgb * (d * 255.0 / range);
            return {toByte(unit.x), toByte(unit.y), toByte(unit.z), toByte(d)};
        }
        case HdrEncoding::Rgbe: {
            if (largest < std::ldexp(1.0, -128)) return {0, 0, 0, 0};
            int exponent = 0;
            std::frexp(largest, &exponent);  // largest = mantissa 2^exponent, mantissa in [0.5, 1)
            if (exponent > 127) return {255, 255, 255, 255};
            if (exponent < -127) return {0, 0, 0, 0};
            const double scale = std::ldexp(256.0, -exponent);  // the largest channel's mantissa x 256
            auto mantissa = [&](double v) { return uint8_t(std::clamp(std::floor(v * scale), 0.0, 255.0)); };
            return {mantissa(rgb.x), mantissa(rgb.y), mantissa(rgb.z), uint8_t(exponent + 128)};
        }
        case HdrEncoding::LogLuv: {
            const glm::dvec3 xyz = xyzFromRgb(rgb);
            if (!(xyz.y > 0.0)) return {0, 0, 0, 0};
            const int code = int(std::clamp(std::floor(kLogLuvStepsPerStop * (std::log2(xyz.y) + kLogLuvStopOffset)), 1.0,
                                            double(kLogLuvMaxCode)));
            const double denominator = xyz.x + 15.0 * xyz.y + 3.0 * xyz.z;
            const double u = 4.0 * xyz.x / denominator, v = 9.0 * xyz.y / denominator;
            auto chroma = [](double t) { return uint8_t(std::clamp(std::floor(kLogLuvChromaScale * t), 0.0, 255.0)); };
            return {uint8_t(code >> 8), uint8_t(code & 255), chroma(u), chroma(v)};
        }
    }
    return {0, 0, 0, 0};
}

glm::vec3 decodeHdr(HdrEncoding encoding, std::array<uint8_t, 4> b, float range) {
    const glm::dvec3 bytes(b[0], b[1], b[2]);
    switch (encoding) {
        case HdrEncoding::Rgbm: return glm::vec3(bytes / 255.0 * (double(b[3]) / 255.0) * double(range));
        case HdrEncoding::Rgbd:
            if (b[3] == 0) return glm::vec3(0.0f);
            return glm::vec3(bytes / 255.0 * (double(range) / 255.0) / (double(b[3]) / 255.0));
        case HdrEncoding::Rgbe: {
            if (b[3] == 0) return glm::vec3(0.0f);
            const double scale = std::ldexp(1.0, int(b[3]) - (128 + 8));
            return glm::vec3((bytes + 0.5) * scale);  // Ward's decoder: each mantissa bucket's centre
        }
        case HdrEncoding::LogLuv: {
            const int code = int(b[0]) << 8 | int(b[1]);
            if (code == 0) return glm::vec3(0.0f);
            const double y = std::exp2((code + 0.5) / kLogLuvStepsPerStop - kLogLuvStopOffset);
            const double u = (b[2] + 0.5) / kLogLuvChromaScale, v = (b[3] + 0.5) / kLogLuvChromaScale;
            const double denominator = 6.0 * u - 16.0 * v + 12.0;
            const double x = 9.0 * u / denominator, yc = 4.0 * v / denominator;
            const glm::dvec3 xyz(x / yc * y, y, (1.0 - x - yc) / yc * y);
            // Chromaticity steps can leave the sRGB gamut by a little near its edges.
            return glm::vec3(glm::max(rgbFromXyz(xyz), glm::dvec3(0.0)));
        }
    }
    return glm::vec3(0.0f);
}

HdrEncodingLimits hdrEncodingLimits(HdrEncoding encoding, float range) {
    const double r = range;
    switch (encoding) {
        // From range / 255 up, the largest channel's unit value is at least 1/2 (rgbm: M = j / 255
        // rounded up from max 255 / range in (j - 1, j], j >= 2; rgbd: k = floor(range / max)
        // gives max k / range above both 1 - max / range and max / range), so rounding it to
        // 1/255 costs at most (0.5 / 255) / (1/2) = 1/255 of it. Below, M or D is at its limit
        // and the bytes are linear in steps of range / 255^2.
        case HdrEncoding::Rgbm:
        case HdrEncoding::Rgbd:
            return {.smallest = r / 255.0, .largest = r, .relativeError = 1.0 / 255.0, .absoluteErrorBelow = 0.5 * r / (255.0 * 255.0)};
        // Mantissa bytes 128..255 for the largest channel, each channel decoded at its bucket's
        // centre: half a bucket, 1/256 of the power of two, at most 0.5 / 128 of the largest.
        case HdrEncoding::Rgbe:
            // (From 2^-126 up: below, the decoded floats are denormal.)
            return {.smallest = std::ldexp(1.0, -126), .largest = std::ldexp(1.0, 127), .relativeError = 0.5 / 128.0,
                    .absoluteErrorBelow = std::ldexp(1.0, -126)};
        // Half a 1/256-stop step of luminance; half a 1/410 step of u' and v'.
        case HdrEncoding::LogLuv:
            return {.smallest = std::exp2(1.0 / kLogLuvStepsPerStop - kLogLuvStopOffset),
                    .largest = std::exp2(kLogLuvMaxCode / kLogLuvStepsPerStop - kLogLuvStopOffset),
                    .relativeError = std::exp2(0.5 / kLogLuvStepsPerStop) - 1.0,
                    .absoluteErrorBelow = std::exp2(1.0 / kLogLuvStepsPerStop - kLogLuvStopOffset),
                    .chromaticityError = 0.5 / kLogLuvChromaScale};
    }
    return {};
}

}  // namespace lpv
