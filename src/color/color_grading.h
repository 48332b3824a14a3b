// Colour grading's CPU side: 3-D lookup tables read from .cube files, and the grading of one
// display colour with the formulas the GPU pass runs (shaders/shared/color.h), as its reference.
#pragma once

#include <string>
#include <vector>

#include "color/color.h"

namespace lpv {

struct Config;

// A 3-D table of RGB values, `size` entries per axis, stored red-fastest (as .cube files list
// them), over the input domain [domainMin, domainMax].
struct GradingLut {
    uint32_t size = 0;
    std::vector<gpu::vec3> entries;  // size^3
    gpu::vec3 domainMin{0.0f};
    gpu::vec3 domainMax{1.0f};
};

inline constexpr uint32_t kMaxGradingLutSize = 128;

// The table that changes nothing: 2 entries per axis at the corners of the unit cube
// (trilinear interpolation of it returns its input).
GradingLut identityGradingLut();

// Reads an Adobe / Resolve .cube file: TITLE, LUT_3D_SIZE N (2..kMaxGradingLutSize),
// DOMAIN_MIN / DOMAIN_MAX, then N^3 lines of three numbers, red fastest; '#' comments. A 1-D
// table (LUT_1D_SIZE), a missing size, a wrong number of entries or a non-finite value throws
// InputError naming `key` (the config key that named the file), the file and the reason.
GradingLut loadCubeLut(const std::string& path, const std::string& key);

// The tables a config names (post.grading_lut, post.grading_lut_b; empty: identity and none).
struct GradingLuts {
    GradingLut a = identityGradingLut();
    GradingLut b;  // size 0: no second table
};
GradingLuts loadGradingLuts(const Config& config);

// The grading pass's push constants for this config and these tables.
gpu::ColorGradingParams gradingParamsFor(const Config& config, const GradingLuts& luts, uint32_t width, uint32_t height);

// One table's value at a display colour: the GPU's trilinear lookup.
gpu::vec3 sampleGradingLut(const GradingLut& lut, gpu::vec3 display);

// One display colour through the whole pass: table A, blended with table B, then levels, clamped.
gpu::vec3 gradeColor(gpu::vec3 display, const GradingLuts& luts, const gpu::ColorGradingParams& params);

}  // namespace lpv
