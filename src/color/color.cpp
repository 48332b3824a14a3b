#include "color/color.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "config/config.h"
#include "core/input_error.h"

namespace lpv {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& name : names) {
        joined += joined.empty() ? name : ", " + name;
    }
    return joined;
}

}  // namespace

LuminanceSummary computeLuminanceStats(const float* pixels, size_t pixelCount, uint32_t channels) {
    assert(channels == 3 || channels == 4);
    LuminanceSummary summary;
    if (pixelCount == 0) {
        return summary;
    }
    std::vector<float> lums(pixelCount);
    // Accumulate in double: a 16-megapixel image would lose digits in a float sum.
    double logSum = 0.0;
    for (size_t i = 0; i < pixelCount; ++i) {
        const float* p = pixels + i * channels;
        float y = gpu::luminance(gpu::vec3(p[0], p[1], p[2]));
        if (!std::isfinite(y) || y < 0.0f) {
            y = 0.0f;
        }
        lums[i] = y;
        logSum += std::log(double(gpu::LOG_AVERAGE_DELTA) + double(y));
    }
    summary.logAverage = float(std::exp(logSum / double(pixelCount)));

    // Trimmed extremes: the values at rank `trim` from each end of the sorted luminances.
    const size_t trim = size_t(std::floor(kLuminanceTrimFraction * double(pixelCount)));
    auto lowIt = lums.begin() + std::ptrdiff_t(trim);
    std::nth_element(lums.begin(), lowIt, lums.end());
    summary.minLum = *lowIt;
    auto highIt = lums.begin() + std::ptrdiff_t(pixelCount - 1 - trim);
    std::nth_element(lowIt, highIt, lums.end());
    summary.maxLum = *highIt;
    return summary;
}

const std::vector<std::string>& tonemapOperatorNames() {
    // Index = TONEMAP_* id.
    static const std::vector<std::string> names = {"linear",      "reinhard",    "reinhard_extended", "filmic_hejl",
                                                   "uncharted2", "exponential", "logarithmic",       "drago",
                                                   "reinhard_devlin"};
    static_assert(TONEMAP_LINEAR == 0u && TONEMAP_REINHARD == 1u && TONEMAP_REINHARD_EXTENDED == 2u &&
                  TONEMAP_FILMIC_HEJL == 3u && TONEMAP_UNCHARTED2 == 4u && TONEMAP_EXPONENTIAL == 5u &&
                  TONEMAP_LOGARITHMIC == 6u && TONEMAP_DRAGO == 7u && TONEMAP_REINHARD_DEVLIN == 8u);
    return names;
}

uint32_t tonemapOperatorId(std::string_view name) {
    const auto& names = tonemapOperatorNames();
    for (size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) {
            return uint32_t(i);
        }
    }
    throw InputError("tonemap.operator: unknown operator '" + std::string(name) +
                     "' (allowed: " + joinNames(names) + ")");
}

std::string_view tonemapOperatorName(uint32_t id) {
    const auto& names = tonemapOperatorNames();
    assert(id < names.size());
    return names[id];
}

uint32_t exposureModeId(std::string_view name) {
    if (name == "manual") {
        return EXPOSURE_MANUAL;
    }
    if (name == "auto") {
        return EXPOSURE_AUTO;
    }
    throw InputError("tonemap.exposure_mode: unknown mode '" + std::string(name) +
                     "' (allowed: auto, manual)");
}

uint32_t exposureKeyModeId(std::string_view name) {
    if (name == "fixed") return EXPOSURE_KEY_FIXED;
    if (name == "reinhard") return EXPOSURE_KEY_REINHARD;
    if (name == "krawczyk") return EXPOSURE_KEY_KRAWCZYK;
    throw InputError("tonemap.key_mode: unknown mode '" + std::string(name) + "' (allowed: fixed, reinhard, krawczyk)");
}

float exposureScaleFor(const Config& config, const LuminanceSummary& stats) {
    const float key = gpu::exposureKeyFor(exposureKeyModeId(config.keyMode), config.exposureKey, stats.logAverage,
                                          stats.minLum, stats.maxLum);
    return gpu::exposureScaleFromStats(exposureModeId(config.exposureMode), config.exposureEv, key, stats.logAverage);
}

}  // namespace lpv
