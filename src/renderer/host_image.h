// An image read back into host memory: floats, row 0 at the top.
#pragma once

#include <cstdint>
#include <vector>

namespace lpv {

struct HostImage {
    uint32_t width = 0, height = 0, channels = 0;
    std::vector<float> pixels;  // row 0 = top
};

}  // namespace lpv
