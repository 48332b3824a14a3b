#include "color/color.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <fstream>
#include <sstream>

#include "config/config.h"
#include "core/input_error.h"
#include "core/number_text.h"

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
                                                   "reinhard_devlin", "duiker"};
    static_assert(TONEMAP_LINEAR == 0u && TONEMAP_REINHARD == 1u && TONEMAP_REINHARD_EXTENDED == 2u &&
                  TONEMAP_FILMIC_HEJL == 3u && TONEMAP_UNCHARTED2 == 4u && TONEMAP_EXPONENTIAL == 5u &&
                  TONEMAP_LOGARITHMIC == 6u && TONEMAP_DRAGO == 7u && TONEMAP_REINHARD_DEVLIN == 8u &&
                  TONEMAP_DUIKER == 9u && TONEMAP_OPERATOR_COUNT == 10u);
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

std::vector<float> builtinFilmCurve() {
    std::vector<float> table(FILM_CURVE_BUILTIN_SIZE);
    for (size_t i = 0; i < table.size(); ++i) {
        const float position = float(i) / float(table.size() - 1);
        table[i] = std::clamp(gpu::hejlChannel(gpu::duikerLinearFromLogCode(position)), 0.0f, 1.0f);
    }
    return table;
}

std::vector<float> loadFilmCurve(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("tonemap.film_curve: cannot open '" + path + "'");
    std::vector<float> table;
    std::string line;
    size_t lineNumber = 0;
    // Bounded reads: a line longer than any number list a person writes is refused, not buffered.
    constexpr size_t kMaxLineLength = 1 << 16;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.size() > kMaxLineLength)
            throw InputError("tonemap.film_curve: '" + path + "' line " + std::to_string(lineNumber) + " is too long");
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            const std::optional<double> parsed = parseFiniteNumber(word);
            const double value = parsed.value_or(-1.0);
            if (!parsed || value < 0.0 || value > 1.0)
                throw InputError("tonemap.film_curve: '" + path + "' line " + std::to_string(lineNumber) + ": '" + word +
                                 "' is not a display value in [0, 1]");
            if (table.size() == kMaxFilmCurveEntries)
                throw InputError("tonemap.film_curve: '" + path + "' holds more than " +
                                 std::to_string(kMaxFilmCurveEntries) + " values");
            table.push_back(float(value));
        }
    }
    if (table.size() < 2)
        throw InputError("tonemap.film_curve: '" + path + "' holds " + std::to_string(table.size()) +
                         " values (a curve needs at least 2)");
    return table;
}

float sampleFilmCurve(const std::vector<float>& table, float position) {
    assert(table.size() >= 2);
    const uint32_t count = uint32_t(table.size());
    const uint32_t below = gpu::filmCurveEntryBelow(position, count);
    const float weight = gpu::filmCurveWeightAbove(position, count);
    return gpu::filmCurveInterpolate(table[below], table[below + 1], weight);
}

gpu::vec3 tonemapPixel(gpu::vec3 hdrRgb, float exposureScale, const gpu::ToneCurve& curve,
                       const std::vector<float>& filmCurve) {
    if (curve.op != TONEMAP_DUIKER) return gpu::tonemapWithCurve(hdrRgb, exposureScale, curve);
    const gpu::vec3 scaled = gpu::max(hdrRgb, gpu::vec3(0.0f)) * exposureScale;
    return gpu::vec3(sampleFilmCurve(filmCurve, gpu::duikerLogCode(scaled.x)),
                     sampleFilmCurve(filmCurve, gpu::duikerLogCode(scaled.y)),
                     sampleFilmCurve(filmCurve, gpu::duikerLogCode(scaled.z)));
}

float exposureScaleFor(const Config& config, const LuminanceSummary& stats) {
    const float key = gpu::exposureKeyFor(exposureKeyModeId(config.keyMode), config.exposureKey, stats.logAverage,
                                          stats.minLum, stats.maxLum);
    return gpu::exposureScaleFromStats(exposureModeId(config.exposureMode), config.exposureEv, key, stats.logAverage);
}

}  // namespace lpv
