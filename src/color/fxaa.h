// FXAA's CPU reference: the shared per-pixel code (shaders/shared/fxaa.h) over a whole image,
// as the GPU pass runs it.
#pragma once

#include <cstdint>
#include <vector>

#include "../../shaders/shared/fxaa.h"

namespace lpv {

// `rgba`: width x height RGBA floats (display values in [0, 1]), row 0 first. Returns the
// anti-aliased image in the same layout (alpha 1).
std::vector<float> fxaaImage(const std::vector<float>& rgba, uint32_t width, uint32_t height, const gpu::FxaaParams& params);

}  // namespace lpv
