#include "app/encode_hdr.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "color/hdr_encoding.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "io/image_io.h"

namespace lpv {

int runEncodeHdr(const std::vector<std::string>& args) {
    std::vector<std::string> paths;
    std::string encodingName;
    float range = 6.0f;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw InputError("encode-hdr: " + a + " needs a value");
            return args[++i];
        };
        if (a == "--encoding") {
            encodingName = value();
        } else if (a == "--range") {
            const std::string& text = value();
            const std::optional<double> parsed = parseFiniteNumber(text);
            if (!parsed || !(*parsed >= 1.0 && *parsed <= 65536.0))
                throw InputError("encode-hdr: --range must be a number from 1 to 65536, got '" + text + "'");
            range = float(*parsed);
        } else if (!a.empty() && a[0] == '-') {
            throw InputError("encode-hdr: unknown option '" + a + "' (usage: lpv encode-hdr IN.exr OUT.png --encoding E [--range R])");
        } else {
            paths.push_back(a);
        }
    }
    if (paths.size() != 2 || encodingName.empty())
        throw InputError("encode-hdr: usage: lpv encode-hdr IN.exr OUT.png --encoding rgbm|rgbd|rgbe|logluv [--range R]");
    const HdrEncoding encoding = parseHdrEncoding(encodingName, "encode-hdr --encoding");
    if (std::filesystem::path(paths[1]).extension() != ".png") throw InputError("encode-hdr: the output must be a .png, got '" + paths[1] + "'");
    const FloatRgbImage image = readExr(paths[0]);
    const HdrEncodingLimits limits = hdrEncodingLimits(encoding, range);
    Rgba8Image encoded{image.width, image.height, std::vector<uint8_t>(size_t(image.width) * image.height * 4)};
    double worstRelative = 0.0;
    size_t above = 0, below = 0;
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
        const glm::vec3 rgb(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
        const std::array<uint8_t, 4> bytes = encodeHdr(encoding, rgb, range);
        for (int c = 0; c < 4; ++c) encoded.rgba[4 * i + size_t(c)] = bytes[size_t(c)];
        const glm::vec3 back = decodeHdr(encoding, bytes, range);
        const double largest = encoding == HdrEncoding::LogLuv ? cieLuminance(rgb) : double(std::max({rgb.x, rgb.y, rgb.z}));
        if (largest > limits.largest) {
            ++above;
        } else if (largest < limits.smallest) {
            ++below;
        } else {
            if (encoding == HdrEncoding::LogLuv) {  // its bound is on luminance (chromaticity has its own)
                worstRelative = std::max(worstRelative, std::fabs(cieLuminance(back) - largest) / largest);
            } else {
                for (int c = 0; c < 3; ++c) worstRelative = std::max(worstRelative, std::fabs(double(back[c]) - rgb[c]) / largest);
            }
        }
    }
    writePng(paths[1], encoded.width, encoded.height, encoded.rgba.data());
    std::printf("wrote %s (%s%s): %ux%u; within [%.3g, %.3g]: largest error %.3g of the texel's %s (bound %.3g); %zu above "
                "(clipped), %zu below (error at most %.3g)\n",
                paths[1].c_str(), hdrEncodingName(encoding),
                encoding == HdrEncoding::Rgbm || encoding == HdrEncoding::Rgbd ? (", range " + std::to_string(int(range))).c_str() : "",
                image.width, image.height, limits.smallest, limits.largest, worstRelative,
                encoding == HdrEncoding::LogLuv ? "luminance" : "largest channel", limits.relativeError, above, below,
                limits.absoluteErrorBelow);
    return 0;
}

}  // namespace lpv
