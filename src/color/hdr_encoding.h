// HDR colour in four bytes, for environment maps stored as 8-bit RGBA PNGs
// (ambient.environment_encoding; `lpv encode-hdr` writes them). Schneider 2013, section 5.3:
//   rgbm   RGB / (M range), M = max channel / range rounded up to 1/255 (alpha M);
//   rgbd   RGB D 255 / range, D = floor(range / max channel) / 255, at most 1 (alpha D): its
//          dark end (D = 1) is plain 8-bit linear RGB times range / 255;
//   rgbe   Ward's shared exponent (Radiance .hdr): three 8-bit mantissas of the largest
//          channel's power of two, exponent + 128 in alpha;
//   logluv Ward 1998, "The LogLuv Encoding for Full Gamut, High Dynamic Range Images", 32-bit
//          form: 15-bit log2 luminance (256 steps per stop, 2^-64 .. 2^64) in the first two
//          bytes, CIE u'v' chromaticity times 410 in the last two.
// Range and precision, derived here and measured in tests/test_hdr_encoding.cpp
// (docs/CONVENTIONS.md has the table): hdrEncodingLimits().
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace lpv {

enum class HdrEncoding { Rgbm, Rgbd, Rgbe, LogLuv };

// "rgbm", "rgbd", "rgbe", "logluv"; anything else throws InputError naming `key`.
HdrEncoding parseHdrEncoding(std::string_view name, const std::string& key);
const char* hdrEncodingName(HdrEncoding encoding);

// `range`: the largest channel value rgbm and rgbd hold (ignored by rgbe and logluv). Negative
// or non-finite channels encode as 0; channels past the encoding's largest value clip to it.
std::array<uint8_t, 4> encodeHdr(HdrEncoding encoding, glm::vec3 rgb, float range);
glm::vec3 decodeHdr(HdrEncoding encoding, std::array<uint8_t, 4> bytes, float range);

// What an encoding keeps: colours whose largest channel (logluv: luminance) lies in
// [smallest, largest] come back with every channel within relativeError of that largest channel
// (logluv: luminance within relativeError of itself, u' and v' within chromaticityError); below
// `smallest` the error is at most absoluteErrorBelow.
struct HdrEncodingLimits {
    double smallest = 0.0;
    double largest = 0.0;
    double relativeError = 0.0;
    double absoluteErrorBelow = 0.0;
    double chromaticityError = 0.0;  // logluv only
};
HdrEncodingLimits hdrEncodingLimits(HdrEncoding encoding, float range);

// CIE Y of linear sRGB, the luminance logluv encodes (the Y row of its RGB -> XYZ matrix).
double cieLuminance(glm::dvec3 rgb);

}  // namespace lpv
