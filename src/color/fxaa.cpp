#include "color/fxaa.h"

#include <cassert>

namespace lpv {

std::vector<float> fxaaImage(const std::vector<float>& rgba, uint32_t width, uint32_t height, const gpu::FxaaParams& params) {
    assert(rgba.size() == size_t(width) * height * 4);
    const gpu::FxaaSource source{rgba.data(), int(width), int(height)};
    std::vector<float> result(rgba.size());
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const gpu::vec3 c = gpu::fxaaPixel(source, gpu::ivec2(int(x), int(y)), params.edgeThreshold,
                                               params.edgeThresholdMin, params.subpixel);
            float* out = &result[(size_t(y) * width + x) * 4];
            out[0] = c.x;
            out[1] = c.y;
            out[2] = c.z;
            out[3] = 1.0f;
        }
    }
    return result;
}

}  // namespace lpv
