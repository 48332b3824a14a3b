#include "view/reference_comparison.h"

#include <algorithm>
#include <cmath>

#include "color/color.h"
#include "core/input_error.h"

namespace lpv {

namespace {

uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

bool sameSize(const HostImage& hdr, const FloatRgbImage& reference) {
    return hdr.width == reference.width && hdr.height == reference.height && hdr.channels >= 3;
}

// Black -> red -> yellow -> white over [0, 1].
glm::vec3 heat(float t) {
    t = std::clamp(t, 0.0f, 1.0f) * 3.0f;
    return {std::min(t, 1.0f), std::clamp(t - 1.0f, 0.0f, 1.0f), std::clamp(t - 2.0f, 0.0f, 1.0f)};
}

}  // namespace

CompareMode parseCompareMode(const std::string& name) {
    if (name == "off") return CompareMode::Off;
    if (name == "split") return CompareMode::Split;
    if (name == "difference") return CompareMode::Difference;
    if (name == "heatmap") return CompareMode::Heatmap;
    throw InputError("comparison '" + name + "' is not one of off, split, difference, heatmap");
}

const char* compareModeName(CompareMode mode) {
    switch (mode) {
        case CompareMode::Split: return "split";
        case CompareMode::Difference: return "difference";
        case CompareMode::Heatmap: return "heatmap";
        default: return "off";
    }
}

void ReferenceComparison::load(const std::string& path) {
    FloatRgbImage image = readExr(path);
    double sum = 0.0;
    for (float v : image.rgb) {
        if (!std::isfinite(v) || v < 0.0f) throw InputError(path + ": the reference holds negative or non-finite values");
        sum += v;
    }
    reference_ = std::move(image);
    referenceMean_ = reference_.rgb.empty() ? 0.0 : sum / double(reference_.rgb.size());
    path_ = path;
}

std::optional<ReferenceError> ReferenceComparison::score(const HostImage& hdr, std::string& why) const {
    if (!loaded()) {
        why = "no reference loaded";
        return std::nullopt;
    }
    if (!sameSize(hdr, reference_)) {
        why = "the reference is " + std::to_string(reference_.width) + "x" + std::to_string(reference_.height) +
              ", the frame " + std::to_string(hdr.width) + "x" + std::to_string(hdr.height);
        return std::nullopt;
    }
    if (!(referenceMean_ > 0.0)) {
        why = "the reference is black";
        return std::nullopt;
    }
    double sum = 0.0, squared = 0.0;
    const size_t pixels = size_t(hdr.width) * hdr.height;
    for (size_t i = 0; i < pixels; ++i)
        for (size_t c = 0; c < 3; ++c) {
            const double x = hdr.pixels[i * hdr.channels + c], y = reference_.rgb[i * 3 + c];
            sum += x;
            squared += (x - y) * (x - y);
        }
    const double n = double(pixels) * 3.0;
    return ReferenceError{.energyRatio = sum / n / referenceMean_, .nrmse = std::sqrt(squared / n) / referenceMean_};
}

std::vector<uint8_t> ReferenceComparison::overlay(CompareMode mode, const HostImage& hdr, const DisplayMapping& mapping) const {
    if (mode == CompareMode::Off || !loaded() || !sameSize(hdr, reference_)) return {};
    const size_t pixels = size_t(hdr.width) * hdr.height;
    std::vector<uint8_t> rgba(pixels * 4, 255);
    const float inverseMean = referenceMean_ > 0.0 ? float(1.0 / referenceMean_) : 0.0f;
    for (size_t i = 0; i < pixels; ++i) {
        const glm::vec3 y(reference_.rgb[i * 3], reference_.rgb[i * 3 + 1], reference_.rgb[i * 3 + 2]);
        const glm::vec3 x(hdr.pixels[i * hdr.channels], hdr.pixels[i * hdr.channels + 1], hdr.pixels[i * hdr.channels + 2]);
        glm::vec3 shown;
        if (mode == CompareMode::Split) {
            shown = tonemapPixel(y, mapping.exposureScale, mapping.curve, mapping.filmCurve);
        } else if (mode == CompareMode::Difference) {
            shown = tonemapPixel(glm::abs(x - y), mapping.exposureScale, mapping.curve, mapping.filmCurve);
        } else {
            shown = heat(gpu::luminance(glm::abs(x - y)) * inverseMean);
        }
        for (int c = 0; c < 3; ++c) rgba[i * 4 + size_t(c)] = toByte(shown[c]);
    }
    return rgba;
}

}  // namespace lpv
