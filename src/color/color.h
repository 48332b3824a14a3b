// CPU-side colour helpers that are not per-pixel shader code: image luminance statistics,
// operator name <-> id mapping, and the exposure scale the renderer applies. The per-pixel
// formulas live in shaders/shared/color.h and are shared with the GPU; the GPU reduction
// (exposure pass) must compute the same statistics as computeLuminanceStats() below.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "../../shaders/shared/color.h"  // the gpu:: per-pixel formulas

namespace lpv {

struct Config;

struct LuminanceSummary {
    float logAverage = 0.0f;  // exp(mean(log(delta + Y))), delta = gpu::LOG_AVERAGE_DELTA
    float minLum = 0.0f;      // Y at the 1 % quantile (darkest 1 % of pixels ignored)
    float maxLum = 0.0f;      // Y at the 99 % quantile (brightest 1 % ignored)
};

// Fraction of pixels ignored at each end of the luminance range for min/max, so that a few
// fireflies or black pixels do not dominate the automatic key.
inline constexpr double kLuminanceTrimFraction = 0.01;

// Statistics of a linear RGB(A) image with `channels` (3 or 4) floats per pixel. Negative or
// non-finite luminance counts as 0. An empty image gives all zeros.
LuminanceSummary computeLuminanceStats(const float* pixels, size_t pixelCount, uint32_t channels);

// Operator names as in Config::tonemapOperator, in TONEMAP_* id order.
const std::vector<std::string>& tonemapOperatorNames();
// Throws InputError naming tonemap.operator for an unknown name.
uint32_t tonemapOperatorId(std::string_view name);
// Asserts on an unknown id (ids come from code, not from users).
std::string_view tonemapOperatorName(uint32_t id);

// "manual" -> EXPOSURE_MANUAL, "auto" -> EXPOSURE_AUTO; throws InputError otherwise.
uint32_t exposureModeId(std::string_view name);
// "fixed", "reinhard", "krawczyk" -> EXPOSURE_KEY_*; throws InputError otherwise.
uint32_t exposureKeyModeId(std::string_view name);

// ---- Duiker's film curve (TONEMAP_DUIKER) ----
// A film curve is a table of display-encoded values in [0, 1] over the log axis of
// gpu::duikerLogCode, entry i at position i / (size - 1), read with linear interpolation.

// The curve without tonemap.film_curve: FILM_CURVE_BUILTIN_SIZE entries of Hejl and
// Burgess-Dawson's fit of Duiker's print curve (gpu::hejlChannel, display gamma included) at the
// linear value each position stands for. Its own fit is the oracle for the table machinery.
std::vector<float> builtinFilmCurve();

// Reads a film curve from a text file: whitespace-separated numbers, '#' starts a comment to the
// end of the line; 2 to kMaxFilmCurveEntries values, each finite and in [0, 1]. Throws InputError
// naming the file and what is wrong.
inline constexpr size_t kMaxFilmCurveEntries = 4096;
std::vector<float> loadFilmCurve(const std::string& path);

// The table's value at a log-axis position in [0, 1], the GPU's arithmetic.
float sampleFilmCurve(const std::vector<float>& table, float position);

// Linear HDR RGB -> display RGB for any operator, Duiker's through `filmCurve`, the others through
// gpu::tonemapWithCurve: what the tone map shader computes for the final view.
gpu::vec3 tonemapPixel(gpu::vec3 hdrRgb, float exposureScale, const gpu::ToneCurve& curve,
                       const std::vector<float>& filmCurve);

// The multiplier the renderer applies to radiance before the operator, for this config and
// image statistics, without temporal adaptation (same formulas as the GPU exposure pass:
// gpu::exposureKeyFor, gpu::exposureScaleFromStats).
float exposureScaleFor(const Config& config, const LuminanceSummary& stats);

}  // namespace lpv
