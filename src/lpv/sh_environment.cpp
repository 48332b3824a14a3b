#include "lpv/sh_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "color/hdr_encoding.h"
#include "core/input_error.h"
#include "io/image_io.h"

namespace lpv {

glm::vec3 directionFromLatLong(glm::vec2 uv) {
    double theta = std::numbers::pi * double(uv.y);
    double phi = 2.0 * std::numbers::pi * double(uv.x);
    double sinTheta = std::sin(theta);
    return glm::vec3(float(sinTheta * std::sin(phi)), float(std::cos(theta)), float(sinTheta * std::cos(phi)));
}

glm::vec2 latLongFromDirection(glm::vec3 direction) {
    double theta = std::acos(std::clamp(double(direction.y), -1.0, 1.0));
    double phi = std::atan2(double(direction.x), double(direction.z));  // (-pi, pi], 0 at +Z
    if (phi < 0.0) {
        phi += 2.0 * std::numbers::pi;
    }
    double u = phi / (2.0 * std::numbers::pi);
    return glm::vec2(float(u >= 1.0 ? 0.0 : u), float(theta / std::numbers::pi));
}

double latLongTexelSolidAngle(uint32_t y, uint32_t width, uint32_t height) {
    double thetaTop = std::numbers::pi * double(y) / double(height);
    double thetaBottom = std::numbers::pi * double(y + 1) / double(height);
    return 2.0 * std::numbers::pi / double(width) * (std::cos(thetaTop) - std::cos(thetaBottom));
}

gpu::SH9Color projectLatLong(const LatLongImage& image, const std::string& sourceName) {
    if (image.width == 0 || image.height == 0) {
        throw InputError(sourceName + ": environment map has zero size");
    }
    size_t expected = size_t(image.width) * size_t(image.height) * 3;
    if (image.rgb.size() != expected) {
        throw InputError(sourceName + ": environment map has " + std::to_string(image.rgb.size()) +
                         " floats, expected " + std::to_string(expected) + " for " +
                         std::to_string(image.width) + "x" + std::to_string(image.height) + " RGB");
    }

    // Accumulate in double: a 4k map has millions of texels of very different sizes.
    glm::dvec3 sums[9] = {};
    for (uint32_t y = 0; y < image.height; ++y) {
        double solidAngle = latLongTexelSolidAngle(y, image.width, image.height);
        for (uint32_t x = 0; x < image.width; ++x) {
            size_t index = (size_t(y) * image.width + x) * 3;
            glm::dvec3 radiance(image.rgb[index], image.rgb[index + 1], image.rgb[index + 2]);
            if (!std::isfinite(radiance.x) || !std::isfinite(radiance.y) || !std::isfinite(radiance.z)) {
                throw InputError(sourceName + ": environment map texel (" + std::to_string(x) + ", " +
                                 std::to_string(y) + ") is not finite");
            }
            glm::vec2 uv((float(x) + 0.5f) / float(image.width), (float(y) + 0.5f) / float(image.height));
            gpu::SH9 basis = gpu::shBasis3(directionFromLatLong(uv));
            for (int i = 0; i < 9; ++i) {
                sums[i] += radiance * (double(basis.c[i]) * solidAngle);
            }
        }
    }

    gpu::SH9Color result;
    for (int i = 0; i < 9; ++i) {
        result.c[i] = glm::vec3(sums[i]);
    }
    return result;
}

gpu::SH9Color loadEnvironmentSh(const std::string& path) {
    FloatRgbImage file = readLatLongExr(path);
    LatLongImage image{file.width, file.height, std::move(file.rgb)};
    return projectLatLong(image, path);
}

FloatRgbImage readEnvironmentMap(const std::string& path, const std::string& encoding, float range) {
    if (encoding == "float") return readLatLongExr(path);
    const HdrEncoding hdr = parseHdrEncoding(encoding, "ambient.environment_encoding");
    const Rgba8Image encoded = readPng(path);
    if (encoded.width != 2 * encoded.height || encoded.height == 0)
        throw InputError("'" + path + "' is " + std::to_string(encoded.width) + "x" + std::to_string(encoded.height) +
                         "; a lat-long environment map is twice as wide as high");
    FloatRgbImage image{encoded.width, encoded.height, std::vector<float>(size_t(encoded.width) * encoded.height * 3)};
    for (size_t i = 0; i < size_t(encoded.width) * encoded.height; ++i) {
        const glm::vec3 rgb = decodeHdr(hdr, {encoded.rgba[4 * i], encoded.rgba[4 * i + 1], encoded.rgba[4 * i + 2], encoded.rgba[4 * i + 3]}, range);
        for (int c = 0; c < 3; ++c) image.rgb[3 * i + size_t(c)] = rgb[c];
    }
    return image;
}

gpu::SH9Color loadEnvironmentSh(const std::string& path, const std::string& encoding, float range) {
    FloatRgbImage file = readEnvironmentMap(path, encoding, range);
    LatLongImage image{file.width, file.height, std::move(file.rgb)};
    return projectLatLong(image, path);
}

glm::vec3 environmentIrradiance(const gpu::SH9Color& radiance, glm::vec3 normal) {
    return gpu::shIrradiance3(radiance, normal);
}

}  // namespace lpv
